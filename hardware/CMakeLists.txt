# The real hardware backend. link/: the board link layer (the Board interface, the authenticated
# udp/serial protocol of PROTOCOL.md, comedi DAQ cards); plant/: the hardware plant (channel map,
# calibration, safety layer, real-time loop); board/: blaberus-board, the board emulator.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)          # frame MACs, session ids, nonces
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)  # serial lines
pkg_check_modules(COMEDI REQUIRED IMPORTED_TARGET comedilib)          # DAQ cards
find_package(ZLIB REQUIRED)                                           # the frames' CRC-32

file(GLOB hwlink_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp")
add_library(blaberus_hwlink STATIC ${hwlink_srcs})
target_include_directories(blaberus_hwlink PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(blaberus_hwlink
  PUBLIC blaberus_common
  PRIVATE PkgConfig::SODIUM PkgConfig::SERIALPORT PkgConfig::COMEDI ZLIB::ZLIB blaberus_warnings)

file(GLOB plant_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plant/*.cpp")
add_library(blaberus_hardware STATIC ${plant_srcs})
target_include_directories(blaberus_hardware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(blaberus_hardware PUBLIC blaberus_hwlink blaberus_seam blaberus_model PRIVATE blaberus_warnings)

# blaberus-board: the board emulator, with the scenario's Bullet plant behind it (links the engine).
file(GLOB board_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/board/*.cpp")
add_executable(blaberus-board ${board_srcs})
target_include_directories(blaberus-board PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(blaberus-board PRIVATE blaberus_engine CLI11::CLI11 blaberus_warnings)
set_target_properties(blaberus-board PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
