# Allocation policies and the scheduler process (issue 7).
file(GLOB _sched_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(_sched_srcs)
  add_library(verge_scheduler ${_sched_srcs})
  target_include_directories(verge_scheduler PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(verge_scheduler PUBLIC verge_common)
  verge_register_library(verge_scheduler)
endif()
