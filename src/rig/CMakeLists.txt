# verge_rig: the in-process simulated rig (world + CAN + executor on one
# virtual clock) and the runs made on it: training, evaluation, calibration.
file(GLOB _rig_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verge_rig ${_rig_srcs})
target_link_libraries(verge_rig PUBLIC verge_sim verge_can verge_emulator verge_vision verge_vergence verge_learning verge_profiles verge_common)
verge_register_library(verge_rig)
