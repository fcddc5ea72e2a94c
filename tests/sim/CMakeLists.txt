verge_add_test(test_sim
  SOURCES test_renderer.cpp test_scene.cpp test_timing.cpp test_sim_camera.cpp test_drive_model.cpp test_depth_scene.cpp
  LIBS verge_sim verge_head verge_drive verge_common)
# The matcher on rendered scenes needs the vision library.
if(TARGET verge_vision AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_matcher_on_renders.cpp)
  verge_add_test(test_sim_matcher SOURCES test_matcher_on_renders.cpp LIBS verge_sim verge_vision TIMEOUT 1200)
endif()
# Not a test: the study of the reliability bit against the true offset
# (docs/REPRODUCTION.md); prints a table.
if(TARGET verge_vision)
  add_executable(verge_reliability_study reliability_study.cpp)
  target_link_libraries(verge_reliability_study PRIVATE verge_sim verge_vision verge_test_support CLI11::CLI11)
  set_target_properties(verge_reliability_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
