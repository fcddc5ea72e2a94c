# verge_can: CAN bus interface and transports (SocketCAN, CAN over UDP,
# in-memory, fault injection), CANopen (NMT, SDO, PDO, SYNC, heartbeat,
# EMCY) and the CiA 402 axis client. Depends on verge_common and verge_head's
# header only (no OpenCV, no DDS, no drive model: the emulator is
# src/emulator), so that the real-kernel test (tests/kernel) can build the
# same sources statically.
file(GLOB VERGE_CAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(VERGE_CAN_SOURCES ${VERGE_CAN_SOURCES} CACHE INTERNAL "sources of verge_can")
add_library(verge_can ${VERGE_CAN_SOURCES})
target_include_directories(verge_can PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_can PUBLIC verge_common)
verge_register_library(verge_can)
