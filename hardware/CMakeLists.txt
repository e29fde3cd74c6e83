# The real hardware backend. link/: the board link layer (the Board interface, the authenticated
# udp/serial protocol of PROTOCOL.md, comedi DAQ cards).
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
