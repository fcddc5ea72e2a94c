# verge_vergence: the perception-action cycle, the interruptible executor and
# the vergence policies (learned, iterated, short-cut, hand-calibrated, PD).
file(GLOB _verg_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(verge_vergence ${_verg_srcs})
target_link_libraries(verge_vergence PUBLIC verge_head verge_common ${OpenCV_LIBS})
verge_register_library(verge_vergence)
