verge_add_test(test_vision SOURCES test_fovea.cpp test_fixed_fovea.cpp test_stereo_match.cpp test_image_io.cpp test_cmd_match.cpp LIBS verge_vision verge_sim)
