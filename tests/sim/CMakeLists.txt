verge_add_test(test_sim
  SOURCES test_renderer.cpp test_scene.cpp test_timing.cpp test_sim_camera.cpp test_drive_model.cpp
  LIBS verge_sim verge_head verge_drive verge_common)
# The matcher on rendered scenes needs the vision library (issue 2).
if(TARGET verge_vision AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_matcher_on_renders.cpp)
  verge_add_test(test_sim_matcher SOURCES test_matcher_on_renders.cpp LIBS verge_sim verge_vision TIMEOUT 1200)
endif()
