#include "assemble/hardware_rig.h"

#include <fmt/format.h>

#include <cmath>

#include "assemble/air_ramps.h"
#include "assemble/scenario_pneumatics.h"
#include "assemble/scenario_sensors.h"
#include "assemble/start_precharge.h"
#include "common/errors.h"
#include "link/board_factory.h"
#include "link/link_config.h"
#include "link/link_key.h"
#include "link/serial_rate.h"
#include "record/signal_scheme.h"
#include "sim/robot_dynamics.h"

namespace blaberus::assemble {
namespace {


std::filesystem::path required_file(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& value) {
  if (value.empty())
    throw InputError(dsl::source_of(loaded, "hardware"), key, "backend hardware needs this file", key + ": ../hardware/robot5/" +
                     (key.ends_with("channel_map") ? "channel_map.csv" : "pressure_calibration.csv"));
  return dsl::path_from_key(loaded, key, value);
}

seam::SafeStateMode safe_mode(dsl::SafeStateKind k) { return k == dsl::SafeStateKind::Vent ? seam::SafeStateMode::Vent : seam::SafeStateMode::HoldAir; }

}  // namespace

HardwareSetup hardware_setup(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel& pm) {
  const auto& s = loaded.scenario;
  const auto& h = s.hardware;
  const seam::PlantLayout layout = seam::layout_of(model);
  HardwareSetup out;
  out.map = hardware::load_channel_map(required_file(loaded, "hardware.channel_map", h.channel_map), layout);
  auto pressure = hardware::load_pressure_calibration(required_file(loaded, "hardware.pressure_calibration", h.pressure_calibration), layout);
  out.input_bits = s.dynamics.sensors.bits;
  out.calibration = std::make_unique<hardware::ChannelCalibration>(
      scenario_angle_maps(loaded, model, out.input_bits, false, s.dynamics.sensors.calibration_margin.si), std::move(pressure), out.input_bits, pm.atmosphere);
  auto& o = out.options;
  o.period = 1.0 / s.gait.control_rate.si;
  o.watchdog = h.safety.watchdog.si;
  o.connect_timeout = std::chrono::milliseconds(static_cast<long>(std::lround(h.transport.connect_timeout.si * 1e3)));
  o.dry_run = h.dry_run;
  o.fifo = h.realtime.fifo;
  o.priority = h.realtime.priority;
  o.lock_memory = h.realtime.lock_memory;
  o.safe_mode = safe_mode(h.safe_state);
  o.expected_cycles = static_cast<std::size_t>(std::max(1.0, s.walking.duration.si * s.gait.control_rate.si) + 16);
  o.guard.max_line_pressure = pm.atmosphere + h.safety.max_line_pressure.si;
  o.guard.max_step = h.safety.max_duty_rate.si / s.gait.control_rate.si;
  for (const auto& j : pm.joints)
    o.guard.joints.push_back({j.rom_min - h.safety.soft_limit_margin.si, j.rom_max + h.safety.soft_limit_margin.si, j.flexion});
  o.plausibility = {h.safety.saturated_for.si, h.safety.stuck_for.si, h.safety.stuck_partner_counts, h.fusion.disagreement.si};
  if (o.watchdog < 2 * o.period)
    throw InputError(dsl::source_of(loaded, "hardware.safety.watchdog"), "hardware.safety.watchdog",
                     fmt::format("the watchdog ({:.1f} ms) is shorter than two control periods ({:.1f} ms)", o.watchdog * 1e3, 2e3 * o.period),
                     "a watchdog of 20 to 50 control periods rides out isolated lost frames");
  if (h.transport.kind == dsl::TransportKind::Serial) {
    const double need = static_cast<double>(
        hardware::serial_bits_per_second_needed(out.map.outputs, out.map.inputs, static_cast<int>(std::lround(s.gait.control_rate.si))));
    if (h.transport.serial.baud < need)
      throw InputError(dsl::source_of(loaded, "hardware.transport.serial.baud"), "hardware.transport.serial.baud",
                       fmt::format("{} baud cannot carry a command and a sensor frame of {} and {} channels every {:.3g} ms: that needs {:.0f} bits/s",
                                   h.transport.serial.baud, out.map.outputs, out.map.inputs, 1e3 * o.period, need),
                       fmt::format("a faster line (e.g. baud: 4000000) or a lower gait.control_rate (at most {:.0f} Hz at this baud rate)",
                                   s.gait.control_rate.si * h.transport.serial.baud / need));
  }
  if (h.transport.kind != dsl::TransportKind::Comedi && h.transport.key_file.empty())
    throw InputError(dsl::source_of(loaded, "hardware.transport"), "hardware.transport.key_file",
                     "the udp and serial links are authenticated: name the shared key file", "key_file: ~/.config/blaberus/board.key (blaberus hw keygen writes one)");
  return out;
}

std::unique_ptr<hardware::Board> hardware_board(const dsl::LoadedScenario& loaded, const HardwareSetup& setup) {
  const auto& t = loaded.scenario.hardware.transport;
  if (t.kind == dsl::TransportKind::Comedi) {
    hardware::ComediConfig c;
    c.device = t.comedi.device;
    c.ai_subdevice = t.comedi.ai_subdevice;
    c.ao_subdevice = t.comedi.ao_subdevice;
    c.ai_range = t.comedi.ai_range;
    c.ao_range = t.comedi.ao_range;
    c.inputs = setup.map.inputs;
    c.outputs = setup.map.outputs;
    return hardware::make_comedi_board(c);
  }
  const auto key = hardware::LinkKey::from_file(dsl::path_from_key(loaded, "hardware.transport.key_file", t.key_file).string());
  if (t.kind == dsl::TransportKind::Udp) {
    hardware::UdpConfig u;
    u.local_address = t.udp.bind;
    u.local_port = t.udp.local_port;
    u.peer_address = t.udp.peer;
    u.peer_port = t.udp.port;
    return hardware::make_udp_board(u, key, setup.map.outputs, setup.map.inputs, setup.input_bits);
  }
  hardware::SerialConfig sc;
  sc.device = t.serial.device;
  sc.baud = t.serial.baud;
  return hardware::make_serial_board(sc, key, setup.map.outputs, setup.map.inputs, setup.input_bits);
}

namespace {

class HardwareRig final : public PlantRig {
 public:
  explicit HardwareRig(std::unique_ptr<hardware::HardwarePlant> p) : plant_(std::move(p)) {}
  seam::Plant& plant() override { return *plant_; }
  const char* label() const override { return "Robot V hardware"; }
  bool body_in_world() const override { return false; }
  bool feet_meet_ground() const override { return false; }
  void set_realtime_warning(std::string w) { realtime_warning_ = std::move(w); }
  void set_air_ramps(AirRamps r) { ramps_ = std::move(r); }
  AirRamps* air_ramps() override { return ramps_ ? &*ramps_ : nullptr; }

  void add_signals(record::SignalRegistry& registry, int d) override {
    const auto& map = plant_->channel_map();
    for (const auto& in : map.input)
      if (in.joint >= 0) counts_.push_back(registry.add("hw.in." + in.name + ".count", "1", d, "raw A/D count of the input channel"));
      else counts_.push_back({});
    const auto& lay = plant_->layout();
    for (int v = 0; v < lay.valve_count(); ++v)
      sent_.push_back(registry.add("valve." + lay.valve_name(v) + ".duty_sent", "1", d, "duty sent to the board after the safety layer"));
    for (int j = 0; j < lay.joint_count(); ++j) {
      disagree_.push_back(registry.add(record::joint_signal(lay.joint_name(j), "sensors_disagree"), "1", d, "the joint's two angle channels differ beyond hardware.fusion.disagreement"));
      limited_.push_back(registry.add(record::joint_signal(lay.joint_name(j), "guard_limited"), "1", d, "the safety layer held an inlet of the joint closed"));
      for (int m = 0; m < 2; ++m) lines_.push_back(registry.add(record::line_signal(lay.joint_name(j) + (m ? ".extensor" : ".flexor"), "p_gauge"), "Pa", d));
    }
    since_scan_ = registry.add("hw.since_scan", "s", d, "wall time since the newest valid sensor frame");
    dropped_ = registry.add("hw.link.dropped", "1", d, "frames dropped so far (bad CRC or MAC, replayed, stale, another peer, malformed)");
  }

  void set_signals(record::SignalRegistry& registry) const override {
    const auto counts = plant_->counts();
    for (std::size_t c = 0; c < counts_.size() && c < counts.size(); ++c)
      if (counts_[c].valid()) registry.set(counts_[c], counts[c]);
    const auto sent = plant_->sent_duties();
    for (std::size_t v = 0; v < sent_.size(); ++v) registry.set(sent_[v], sent[v]);
    const auto& dis = plant_->monitor().disagree();
    const auto& lim = plant_->guard().limited();
    for (std::size_t j = 0; j < disagree_.size(); ++j) {
      registry.set(disagree_[j], dis[j]);
      registry.set(limited_[j], lim[j]);
      for (std::size_t m = 0; m < 2; ++m) registry.set(lines_[2 * j + m], plant_->line_pressures()[2 * j + m] - plant_->calibration().atmosphere());
    }
    registry.set(since_scan_, plant_->seconds_since_scan());
    registry.set(dropped_, static_cast<double>(plant_->link().dropped()));
  }

  void add_metrics(nlohmann::json& metrics) const override {
    const auto l = plant_->link();
    const auto& g = plant_->guard().counts();
    metrics["hardware"] = {
        {"board", plant_->board().describe()},
        {"dry_run", plant_->options().dry_run},
        {"realtime", realtime_warning_.empty() ? "SCHED_FIFO and mlockall" : realtime_warning_},
        {"loop", plant_->timing().json(plant_->options().period)},
        {"scans", plant_->scans()},
        // Board frame numbers skipped between the scans the loop took: frames lost or corrupted on
        // the way, heartbeats, and frames overtaken by a newer one before the loop read them.
        {"sequence_gaps", plant_->sequence_gaps()},
        {"link", {{"sent", l.sent}, {"received", l.received}, {"accepted", l.accepted}, {"dropped", l.dropped()}, {"wrong_peer", l.wrong_peer},
                  {"malformed", l.malformed}, {"bad_version", l.bad_version}, {"bad_crc", l.bad_crc}, {"bad_mac", l.bad_mac},
                  {"stale_session", l.stale_session}, {"replayed", l.replayed}, {"superseded", l.superseded}, {"heartbeats", l.heartbeats}}},
        {"safety", {{"rate_limited", g.rate_limited}, {"soft_limited", g.soft_limited}, {"pressure_limited", g.pressure_limited},
                    {"sensor_disagreements", plant_->monitor().disagreements()}}}};
    if (ramps_) metrics["hardware"]["pressurisation"] = ramps_->results;
  }

 private:
  std::unique_ptr<hardware::HardwarePlant> plant_;
  std::string realtime_warning_;
  std::optional<AirRamps> ramps_;
  std::vector<record::SignalId> counts_, sent_, disagree_, limited_, lines_;
  record::SignalId since_scan_, dropped_;
};

void validate_hardware(const dsl::LoadedScenario& loaded, const model::Model& model) {
  if (!loaded.scenario.robot.pneumatics)
    throw InputError(dsl::source_of(loaded, "backend"), "backend", "backend hardware drives valves: the robot needs a pneumatics block", "robot: robots/robot5.yaml");
  const auto pm = scenario_pneumatics(loaded, model, false);
  const auto setup = hardware_setup(loaded, model, pm);
  // The key is a secret that may live only on the robot's computer: a scenario validates without
  // it, but a key file that is there must be one the start would accept (format, permissions).
  if (loaded.scenario.hardware.transport.kind != dsl::TransportKind::Comedi) {
    const auto key = dsl::path_from_key(loaded, "hardware.transport.key_file", loaded.scenario.hardware.transport.key_file);
    if (std::filesystem::exists(key)) (void)hardware::LinkKey::from_file(key.string());
  }
}

PlantDeclaration declare_hardware(const dsl::LoadedScenario& loaded, const model::Model& model) {
  // The robot stands on a real floor (has_ground) but feels no contact (feet_meet_ground is false).
  PlantDeclaration d{hardware::HardwarePlant::declaration(seam::layout_of(model)), seam::Clock::from_hz(loaded.scenario.gait.control_rate.si), 1, true, true};
  d.real_time = true;
  return d;
}

// The air ramps' plan: the start pose's precharge (inverse statics by default) on every line.
AirRamps air_ramps_for(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel& pm, const std::vector<double>& q0) {
  const auto& p = loaded.scenario.hardware.pressurisation;
  AirRamps r;
  r.atmosphere = pm.atmosphere;
  const auto start = start_precharge(loaded, model, sim::robot_dynamics(model, &loaded.sources), pm, q0);
  r.target.assign(static_cast<std::size_t>(pm.line_count()), pm.atmosphere);
  for (std::size_t l = 0; l < start.gauge.size() && l < r.target.size(); ++l) r.target[l] += start.gauge[l];
  const double dt = 1.0 / loaded.scenario.gait.control_rate.si;
  r.up = {p.up.si, p.max_rate.si, p.band.si, dt};
  r.down = {p.down.si, p.max_rate.si, p.band.si, dt};
  r.tolerance = p.tolerance.si;
  return r;
}

std::unique_ptr<PlantRig> open_hardware(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel* pm,
                                        const std::vector<double>& q0) {
  if (!pm) throw RunError("backend hardware opened without the robot's pneumatics");
  auto setup = hardware_setup(loaded, model, *pm);
  auto plant = std::make_unique<hardware::HardwarePlant>(seam::layout_of(model), std::move(setup.map), std::move(*setup.calibration),
                                                         hardware_board(loaded, setup), setup.options);
  const std::string warning = plant->open();
  if (!warning.empty()) fmt::print(stderr, "warning: {}\n", warning);
  auto rig = std::make_unique<HardwareRig>(std::move(plant));
  rig->set_realtime_warning(warning);
  if (loaded.scenario.hardware.pressurisation.ramp) {
    auto ramps = air_ramps_for(loaded, model, *pm, q0);
    ramps.soft_limits = [p = &static_cast<hardware::HardwarePlant&>(rig->plant())](bool on) { p->set_soft_limits(on); };
    rig->set_air_ramps(std::move(ramps));
  }
  return rig;
}

}  // namespace

Backend hardware_backend() { return {dsl::BackendKind::Hardware, validate_hardware, declare_hardware, open_hardware}; }

}  // namespace blaberus::assemble
