# verge_learning: state quantisation, Q-table, Q-learning with shaping, persistence.
file(GLOB _learn_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verge_learning ${_learn_srcs})
target_link_libraries(verge_learning PUBLIC verge_vergence verge_vision verge_common)
verge_register_library(verge_learning)
