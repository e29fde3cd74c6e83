#pragma once
// Which I/O board channel is which joint's valve, angle sensor or pressure line. Robot V has 96
// outputs (24 joints x flexor/extensor x inlet/outlet, PWM duties through the D/A board) and 96
// inputs (two flexible angle sensors per joint, one on each side (seed figure 70), and one
// pressure line per muscle of the pair, through the 8-bit A/D board) (seed 8.2).
//
// File format (CSV, '#' starts a comment line, one header line `channel,direction,joint,signal`):
//   channel:   the board's channel number, 0-based, unique per direction
//   direction: output | input
//   joint:     the engine joint, leg.joint (RF.gamma)
//   signal:    output: flexor.inlet | flexor.outlet | extensor.inlet | extensor.outlet
//              input:  angle.a | angle.b | pressure.flexor | pressure.extensor
// Every joint of the layout needs each of the four outputs and four inputs exactly once.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "seam/plant_layout.h"

namespace blaberus::hardware {

enum class InputSignal { AngleA = 0, AngleB = 1, FlexorPressure = 2, ExtensorPressure = 3 };

struct JointChannels {
  std::array<int, 2> angle{-1, -1};     // sides a, b
  std::array<int, 2> pressure{-1, -1};  // flexor, extensor line
};

struct InputChannel {
  int joint = -1;
  InputSignal signal = InputSignal::AngleA;
  std::string name;  // "RF.gamma.angle.a"
};

struct ChannelMap {
  std::filesystem::path file;
  int outputs = 0, inputs = 0;       // board channels: the highest used + 1
  std::vector<int> output_of_valve;  // engine valve index (seam::valve_index) -> board output channel
  std::vector<int> valve_of_output;  // board output channel -> engine valve index, -1 unused
  std::vector<JointChannels> joints;  // layout joint order
  std::vector<InputChannel> input;    // per board input channel (joint -1: unused)

  // The input channel called `name` ("RF.gamma.angle.a") or its number ("17"); -1 when none.
  int find_input(const std::string& name) const;
};

// InputError naming file:line:col of a bad row (unknown joint or signal, a channel used twice,
// a joint's signal given twice, a channel beyond `max_channels`) or the file and the first joint
// signal without a channel.
ChannelMap load_channel_map(const std::filesystem::path& file, const seam::PlantLayout& layout, int max_channels = 4096);

// The map this project ships for Robot V (hardware/robot5/channel_map.csv), written out: outputs
// 4 * i + (flexor inlet, flexor outlet, extensor inlet, extensor outlet) and inputs angle a at i,
// angle b at 24 + i, pressures at 48 + 2 i (+1), for joint i in table 11's A/D order `order`.
std::string default_channel_map_csv(const seam::PlantLayout& layout, const std::vector<int>& order);

}  // namespace blaberus::hardware
