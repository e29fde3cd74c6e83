#pragma once
// Faults the board emulator injects on command (`blaberus-board --fault KIND@TIME[:ARG]`), at a
// time counted from the first valid command it receives (so "1.5" is 1.5 s into the
// controller's run):
//   drop@T:N        the next N sensor frames are not sent (isolated when N is small; a burst
//                   longer than the controller's watchdog when N periods exceed it)
//   corrupt@T:N     the next N sensor frames go out with a flipped byte (their CRC fails)
//   reorder@T       two consecutive sensor frames go out in swapped order
//   replay@T:N      N sensor frames sent earlier in this session are sent again
//   delay@T:D       every sensor frame from T is held back D seconds (a long delay)
//   silence@T       no frame at all from T on, the process alive (a dead board)
//   exit@T          the emulator exits at once, mid-run, as if killed
//   stuck@T:CH=V    input channel CH (a name from the channel map, RF.beta.angle.a, or a number)
//                   reads V from T on (0 or 255: a disconnected or shorted sensor)
//   estop@T         the board's emergency stop: its valves go to the safe state and its status
//                   says so
#include <string>
#include <vector>

#include "plant/channel_map.h"

namespace blaberus::hardware {

enum class FaultType { Drop, Corrupt, Reorder, Replay, Delay, Silence, Exit, Stuck, Estop };

struct PlannedFault {
  FaultType type = FaultType::Drop;
  double at = 0;      // [s] after the first valid command
  int count = 1;      // drop, corrupt, replay
  double delay = 0;   // [s], delay
  int channel = -1;   // stuck
  int value = 0;      // stuck
  bool done = false;
  std::string text;   // as written, for the log
};

// InputError (naming the option and its text) for a spec that does not parse or a channel the
// map does not have.
PlannedFault parse_fault(const std::string& spec, const ChannelMap& map);

}  // namespace blaberus::hardware
