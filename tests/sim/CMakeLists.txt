verge_add_test(test_sim
  SOURCES test_renderer.cpp test_scene.cpp test_timing.cpp test_sim_camera.cpp test_drive_model.cpp test_depth_scene.cpp
  LIBS verge_sim verge_head verge_drive verge_common)
# The matcher on rendered scenes needs the vision library.
if(TARGET verge_vision AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_matcher_on_renders.cpp)
  verge_add_test(test_sim_matcher SOURCES test_matcher_on_renders.cpp LIBS verge_sim verge_vision TIMEOUT 1200)
endif()
# The study of the reliability bit against the true offset on the same
# rendered pairs (tests/support/photo_pose_set.h) is a command: tools/studies.
