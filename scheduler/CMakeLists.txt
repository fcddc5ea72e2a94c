# verge_scheduler: allocation policies, utility, calibration, the DDS-free
# scheduler core, synthetic anytime tasks and policy experiments.
# The scheduler knows performance profiles (verge_profiles), never Q-tables.
file(GLOB _sched_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(_sched_srcs)
  add_library(verge_scheduler ${_sched_srcs})
  target_include_directories(verge_scheduler PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(verge_scheduler PUBLIC verge_common verge_profiles)
  verge_register_library(verge_scheduler)
endif()
