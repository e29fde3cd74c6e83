#pragma once
// What each transport needs to know to reach its board: plain values, so the plant's
// configuration can hold them without pulling in sockets, serial ports or comedilib.
#include <string>

namespace blaberus::hardware {

struct UdpConfig {
  std::string local_address = "0.0.0.0";  // IPv4 dotted quad to bind
  int local_port = 0;                     // 0 = an ephemeral port
  std::string peer_address;               // the only address datagrams are taken from
  int peer_port = 0;
};

struct SerialConfig {
  std::string device;  // /dev/ttyUSB0, /dev/ttyACM0; a pseudo-terminal (/dev/pts/N) also works
  int baud = 0;        // 8N1, no flow control
};

struct ComediConfig {
  std::string device = "/dev/comedi0";
  int ai_subdevice = 0;
  int ao_subdevice = 1;
  int ai_range = 0;
  int ao_range = 0;
  int inputs = 96;
  int outputs = 96;
};

}  // namespace blaberus::hardware
