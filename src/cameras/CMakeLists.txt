# verge_cameras: the StereoCamera implementations for real hardware and
# recordings: pairs pushed from another thread (the DDS camera), two
# cv::VideoCapture streams, OpenCV's chessboard calibration and undistortion.
add_library(verge_cameras video_camera.cpp)
target_include_directories(verge_cameras PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_cameras PUBLIC verge_head verge_common ${OpenCV_LIBS})
verge_register_library(verge_cameras)
