verge_add_test(test_head SOURCES test_stereo_geometry.cpp LIBS verge_head ${OpenCV_LIBS})
