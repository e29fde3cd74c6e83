#pragma once
// Scenario keys of gait generation (`gait:`): foot paths per leg type, the pre-planned tripod,
// the Cruse network, the kinematic plant it runs on and a timeline of speed changes. Defaults
// are the seed's values for Robot V (chapter 4, section 3.5.1, table 7).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

enum class GaitGenerator { Tripod, Cruse };
template <>
struct EnumNames<GaitGenerator> {
  static constexpr std::array names{std::pair{GaitGenerator::Tripod, "tripod"}, std::pair{GaitGenerator::Cruse, "cruse"}};
};

// How legs with different strokes share one commanded speed (the seed leaves it open).
enum class StrokePolicy { EqualStanceDuration, EqualGroundSpeed };
template <>
struct EnumNames<StrokePolicy> {
  static constexpr std::array names{std::pair{StrokePolicy::EqualStanceDuration, "equal_stance_duration"},
                                    std::pair{StrokePolicy::EqualGroundSpeed, "equal_ground_speed"}};
};

// When mechanisms 1 and 2 act: the chapter-4 text or the appendix's cruseControl().
enum class CruseTiming { Text, Appendix };
template <>
struct EnumNames<CruseTiming> {
  static constexpr std::array names{std::pair{CruseTiming::Text, "text"}, std::pair{CruseTiming::Appendix, "appendix"}};
};

// One leg type's path in the right-side leg's BC frame (left legs mirror y): stance is the
// straight line z = ground from AEP back to PEP, swing the parabola of equation 31.
struct FootPathConfig {
  Length aep, pep, ground, zmax, y;
  Length bulge = inches(0);
  template <class A>
  void visit(A& a) {
    a.field("aep", aep, "anterior extreme position: x where stance starts", {.min = "-1 m", .max = "1 m"});
    a.field("pep", pep, "posterior extreme position: x where stance nominally ends", {.min = "-1 m", .max = "1 m"});
    a.field("ground", ground, "z of the foot in stance", {.min = "-1 m", .max = "1 m"});
    a.field("zmax", zmax, "highest z of the swing, reached midway (equation 31's Z_max)", {.min = "-1 m", .max = "1 m"});
    a.field("y", y, "the path plane y = const (right-side leg)", {.min = "-1 m", .max = "1 m"});
    a.field("bulge", bulge, "outward swing bulge in y at mid-swing (0: the seed's planar path)", {.min = "0 in", .max = "4 in"});
  }
};

struct MechanismSet {
  double m1 = 0, m2 = 0, m5 = 0;
  template <class A>
  void visit(A& a) {
    a.field("m1", m1, "mechanism 1");
    a.field("m2", m2, "mechanism 2");
    a.field("m5", m5, "mechanism 5");
  }
};

struct MechanismMagnitudes {
  // Chosen by the convergence sweep in the README (the seed gives no magnitudes).
  Length m1 = inches(-2.0), m2 = inches(2.0), m5 = inches(0.5);
  template <class A>
  void visit(A& a) {
    a.field("m1", m1, "PEP shift mechanism 1 sends while active (negative: backward, inhibits swing)", {.min = "-1 m", .max = "1 m"});
    a.field("m2", m2, "PEP shift mechanism 2 sends while active (positive: forward, excites swing)", {.min = "-1 m", .max = "1 m"});
    a.field("m5", m5, "PEP shift mechanism 5 sends at the PEP, before the 0.5 of the appendix code", {.min = "-1 m", .max = "1 m"});
  }
};

struct CruseConfig {
  CruseTiming timing = CruseTiming::Text;
  Time window = seconds(0.060);
  double appendix_stroke_fraction = 0.1;
  MechanismSet ipsilateral{1.0325, 2.0, 7.25};
  MechanismSet contralateral{0.3, 0.1, 3.08};
  MechanismMagnitudes magnitudes;
  Length min_stroke = inches(1.0);
  std::vector<double> initial_phases;
  template <class A>
  void visit(A& a) {
    a.field("timing", timing, "when mechanisms 1 and 2 act: text (m1 swing..60 ms into stance, m2 60..120 ms) | appendix (m1 in swing, m2 over the first tenth of stance)");
    a.field("window", window, "the text timing's 60 ms", {.min = "1 ms", .max = "1 s"});
    a.field("appendix_stroke_fraction", appendix_stroke_fraction, "appendix timing: share of the stroke after the AEP with mechanism 2 on", {.min = "0", .max = "1"});
    a.field("ipsilateral", ipsilateral, "scaling factors of same-side connections (table 7)");
    a.field("contralateral", contralateral, "scaling factors of cross connections (table 7)");
    a.field("magnitudes", magnitudes, "PEP shift each mechanism sends before scaling (the seed gives none)");
    a.field("min_stroke", min_stroke, "a PEP target is clamped at least this far behind the AEP", {.min = "0.05 in", .max = "1 m"});
    a.field("initial_phases", initial_phases, "start phase of each leg RF, RM, RR, LF, LM, LR in cycles [0, 1); empty: random from the scenario seed", {.min = "0", .max = "1"});
  }
};

struct TripodConfig {
  Time period = seconds(1.2);
  double stance_fraction = 0.5;
  template <class A>
  void visit(A& a) {
    a.field("period", period, "cycle period of every leg", {.min = "10 ms", .max = "100 s"});
    a.field("stance_fraction", stance_fraction, "share of the cycle in stance (duty factor)", {.min = "0.05", .max = "0.95"});
  }
};

struct KinematicPlantConfig {
  Time lag = seconds(0);
  Time delay = seconds(0);
  template <class A>
  void visit(A& a) {
    a.field("lag", lag, "first-order time constant of every joint (0: ideal tracking)", {.min = "0 s", .max = "10 s"});
    a.field("delay", delay, "dead time before a position target takes effect (a whole number of control periods)", {.min = "0 s", .max = "10 s"});
  }
};

struct TimelineEvent {
  Time at;
  std::optional<Velocity> speed;
  template <class A>
  void visit(A& a) {
    a.field("at", at, "when the event happens", {.required = true, .min = "0 s", .max = "100000 s"});
    a.field("speed", speed, "new commanded stance speed", {.min = "0.01 in/s", .max = "200 in/s"});
  }
};

struct GaitConfig {
  GaitGenerator generator = GaitGenerator::Tripod;
  Time duration = seconds(10);
  Frequency control_rate{1000};
  Frequency log_rate{100};
  Velocity speed{12 * 0.0254};
  Velocity swing_speed{16 * 0.0254};
  Frequency speed_ramp{2};
  StrokePolicy policy = StrokePolicy::EqualStanceDuration;
  // The seed's section-3.5.1 paths: front x 0..8 in, middle -9..-1, rear -14..-10.
  FootPathConfig front{inches(8), inches(0), inches(-8.8125), inches(-4.8125), inches(-10)};
  FootPathConfig middle{inches(-1), inches(-9), inches(-8), inches(-6), inches(-12)};
  FootPathConfig rear{inches(-10), inches(-14), inches(-8), inches(-6), inches(-10)};
  Angle workspace_margin = degrees(5);
  std::string rom;
  TripodConfig tripod;
  CruseConfig cruse;
  KinematicPlantConfig plant;
  std::vector<TimelineEvent> timeline;
  double settle_threshold = 0.1;
  template <class A>
  void visit(A& a) {
    a.field("generator", generator, "who decides stance and swing: tripod (pre-planned) | cruse (the network)");
    a.field("duration", duration, "simulated time", {.min = "1 ms", .max = "100000 s"});
    a.field("control_rate", control_rate, "gait + IK + command rate", {.min = "1 Hz", .max = "100 kHz"});
    a.field("log_rate", log_rate, "rate of signals.csv rows (divides the control rate)", {.min = "1 Hz", .max = "100 kHz"});
    a.field("speed", speed, "commanded stance speed of the front legs (cruse)", {.min = "0.01 in/s", .max = "200 in/s"});
    a.field("swing_speed", swing_speed, "constant swing speed of the front legs (cruse)", {.min = "0.01 in/s", .max = "500 in/s"});
    a.field("speed_ramp", speed_ramp, "relative change of the stance speed per second towards the command (the appendix's gaitramp)", {.min = "0.01 Hz", .max = "1 kHz"});
    a.field("policy", policy, "legs of different stroke: equal_stance_duration (speeds scale with stroke; air walking) | equal_ground_speed (one speed for all, the appendix)");
    a.field("front", front, "foot path of the front legs");
    a.field("middle", middle, "foot path of the middle legs");
    a.field("rear", rear, "foot path of the rear legs");
    a.field("workspace_margin", workspace_margin, "path points may leave the ROM by this much per joint (warning); beyond it is an error", {.min = "0 deg", .max = "45 deg"});
    a.field("rom", rom, "named ROM set; default: the robot's default_rom");
    a.field("tripod", tripod, "the pre-planned tripod");
    a.field("cruse", cruse, "the Cruse network");
    a.field("plant", plant, "the kinematic plant the gait runs on");
    a.field("timeline", timeline, "events during the run, e.g. [{at: 3 s, speed: 5 in/s}]");
    a.field("settle_threshold", settle_threshold, "largest phase error (cycles) of a settled tripod", {.min = "0.001", .max = "0.5"});
  }
};

}  // namespace blaberus::dsl
