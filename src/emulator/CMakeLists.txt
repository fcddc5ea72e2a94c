# verge_emulator: the CiA 402 drive emulator (a CANopen slave node on any
# CanBus) and the emulated drive's configuration. The simulator, sim_head,
# `verge can emulate` and the tests link it; the real axis client (verge_can)
# does not. No OpenCV and no DDS, so the real-kernel test links it statically.
add_library(verge_emulator drive_emulator.cpp emulated_drive.cpp)
target_include_directories(verge_emulator PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_emulator PUBLIC verge_can verge_drive verge_common)
verge_register_library(verge_emulator)
