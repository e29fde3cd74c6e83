#include "plant/channel_map.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>

#include "common/csv_cells.h"
#include "common/errors.h"

namespace blaberus::hardware {
namespace {

constexpr const char* kHeader = "channel,direction,joint,signal";
constexpr std::array<const char*, 4> kOutputSignals{"flexor.inlet", "flexor.outlet", "extensor.inlet", "extensor.outlet"};
constexpr std::array<const char*, 4> kInputSignals{"angle.a", "angle.b", "pressure.flexor", "pressure.extensor"};

int index_of(const auto& names, const std::string& s) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return static_cast<int>(i);
  return -1;
}

}  // namespace

int ChannelMap::find_input(const std::string& name) const {
  for (std::size_t c = 0; c < input.size(); ++c)
    if (input[c].name == name) return static_cast<int>(c);
  int n = -1;
  const auto r = std::from_chars(name.data(), name.data() + name.size(), n);
  if (r.ec == std::errc() && r.ptr == name.data() + name.size() && n >= 0 && n < inputs) return n;
  return -1;
}

ChannelMap load_channel_map(const std::filesystem::path& file, const seam::PlantLayout& layout, int max_channels) {
  std::ifstream in(file);
  if (!in) throw InputError(SourceLoc{file.string()}, "", "cannot read the channel map", "hardware.channel_map names a CSV file");
  ChannelMap map;
  map.file = file;
  const int n = layout.joint_count();
  map.output_of_valve.assign(static_cast<std::size_t>(layout.valve_count()), -1);
  map.joints.assign(static_cast<std::size_t>(n), {});
  std::vector<int> output_line, input_line;  // per channel: the line that used it, 0 = free
  std::vector<int> valve_line(static_cast<std::size_t>(layout.valve_count()), 0);
  std::vector<std::array<int, 4>> input_signal_line(static_cast<std::size_t>(n), {0, 0, 0, 0});
  bool header = false;
  const std::string f = file.string();
  for_each_csv_line(in, [&](int line, const std::vector<CsvCell>& cells) {
    if (!header) {
      std::string got;
      for (const auto& c : cells) got += (got.empty() ? "" : ",") + c.text;
      if (got != kHeader) throw InputError(SourceLoc{f, line, 1}, "", fmt::format("the header is '{}'", got), fmt::format("the first line that is not a comment is '{}'", kHeader));
      header = true;
      return;
    }
    if (cells.size() != 4)
      throw InputError(SourceLoc{f, line, 1}, "", fmt::format("{} fields, expected 4 ({})", cells.size(), kHeader));
    int channel = -1;
    const auto& c0 = cells[0].text;
    const auto r = std::from_chars(c0.data(), c0.data() + c0.size(), channel);
    if (r.ec != std::errc() || r.ptr != c0.data() + c0.size() || channel < 0 || channel >= max_channels)
      throw InputError(SourceLoc{f, line, cells[0].column}, "channel", fmt::format("'{}' is not a channel number 0..{}", c0, max_channels - 1));
    const bool output = cells[1].text == "output";
    if (!output && cells[1].text != "input")
      throw InputError(SourceLoc{f, line, cells[1].column}, "direction", fmt::format("'{}' is neither output nor input", cells[1].text));
    const int joint = layout.find_joint(cells[2].text);
    if (joint < 0)
      throw InputError(SourceLoc{f, line, cells[2].column}, "joint", fmt::format("'{}' is not a joint of this robot", cells[2].text),
                       fmt::format("joints are written leg.joint, e.g. {}", layout.joint_name(0)));
    const int signal = output ? index_of(kOutputSignals, cells[3].text) : index_of(kInputSignals, cells[3].text);
    if (signal < 0)
      throw InputError(SourceLoc{f, line, cells[3].column}, "signal", fmt::format("'{}' is not an {} signal", cells[3].text, output ? "output" : "input"),
                       output ? "flexor.inlet | flexor.outlet | extensor.inlet | extensor.outlet" : "angle.a | angle.b | pressure.flexor | pressure.extensor");
    auto& used = output ? output_line : input_line;
    if (static_cast<int>(used.size()) <= channel) used.resize(static_cast<std::size_t>(channel) + 1, 0);
    if (used[static_cast<std::size_t>(channel)] != 0)
      throw InputError(SourceLoc{f, line, cells[0].column}, "channel",
                       fmt::format("{} channel {} is already used on line {}", output ? "output" : "input", channel, used[static_cast<std::size_t>(channel)]));
    used[static_cast<std::size_t>(channel)] = line;
    const std::string what = layout.joint_name(joint) + "." + cells[3].text;
    if (output) {
      const int valve = joint * seam::kValvesPerJoint + signal;
      auto& first = valve_line[static_cast<std::size_t>(valve)];
      if (first != 0) throw InputError(SourceLoc{f, line, cells[3].column}, "signal", fmt::format("{} already has a channel on line {}", what, first));
      first = line;
      map.output_of_valve[static_cast<std::size_t>(valve)] = channel;
    } else {
      auto& first = input_signal_line[static_cast<std::size_t>(joint)][static_cast<std::size_t>(signal)];
      if (first != 0) throw InputError(SourceLoc{f, line, cells[3].column}, "signal", fmt::format("{} already has a channel on line {}", what, first));
      first = line;
      auto& jc = map.joints[static_cast<std::size_t>(joint)];
      (signal < 2 ? jc.angle[static_cast<std::size_t>(signal)] : jc.pressure[static_cast<std::size_t>(signal - 2)]) = channel;
      if (static_cast<int>(map.input.size()) <= channel) map.input.resize(static_cast<std::size_t>(channel) + 1);
      map.input[static_cast<std::size_t>(channel)] = {joint, static_cast<InputSignal>(signal), what};
    }
  });
  if (!header) throw InputError(SourceLoc{f}, "", "the channel map has no header and no rows", fmt::format("write the header '{}' and one row per channel", kHeader));
  for (int j = 0; j < n; ++j) {
    for (int s = 0; s < 4; ++s) {
      if (map.output_of_valve[static_cast<std::size_t>(j * 4 + s)] < 0)
        throw InputError(SourceLoc{f}, "", fmt::format("{}.{} has no output channel", layout.joint_name(j), kOutputSignals[static_cast<std::size_t>(s)]),
                         "every joint needs flexor.inlet, flexor.outlet, extensor.inlet and extensor.outlet");
      if (input_signal_line[static_cast<std::size_t>(j)][static_cast<std::size_t>(s)] == 0)
        throw InputError(SourceLoc{f}, "", fmt::format("{}.{} has no input channel", layout.joint_name(j), kInputSignals[static_cast<std::size_t>(s)]),
                         "every joint needs angle.a, angle.b, pressure.flexor and pressure.extensor");
    }
  }
  map.outputs = static_cast<int>(output_line.size());
  map.inputs = static_cast<int>(input_line.size());
  map.valve_of_output.assign(static_cast<std::size_t>(map.outputs), -1);
  for (std::size_t v = 0; v < map.output_of_valve.size(); ++v) map.valve_of_output[static_cast<std::size_t>(map.output_of_valve[v])] = static_cast<int>(v);
  for (std::size_t c = 0; c < map.input.size(); ++c)
    if (map.input[c].joint < 0) map.input[c].name = fmt::format("input {} (unused)", c);
  return map;
}

std::string default_channel_map_csv(const seam::PlantLayout& layout, const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  std::string out = std::string(kHeader) + "\n";
  for (int i = 0; i < n; ++i)
    for (int s = 0; s < 4; ++s)
      out += fmt::format("{},output,{},{}\n", 4 * i + s, layout.joint_name(order[static_cast<std::size_t>(i)]), kOutputSignals[static_cast<std::size_t>(s)]);
  for (int i = 0; i < n; ++i) out += fmt::format("{},input,{},angle.a\n", i, layout.joint_name(order[static_cast<std::size_t>(i)]));
  for (int i = 0; i < n; ++i) out += fmt::format("{},input,{},angle.b\n", n + i, layout.joint_name(order[static_cast<std::size_t>(i)]));
  for (int i = 0; i < n; ++i) {
    out += fmt::format("{},input,{},pressure.flexor\n", 2 * n + 2 * i, layout.joint_name(order[static_cast<std::size_t>(i)]));
    out += fmt::format("{},input,{},pressure.extensor\n", 2 * n + 2 * i + 1, layout.joint_name(order[static_cast<std::size_t>(i)]));
  }
  return out;
}

}  // namespace blaberus::hardware
