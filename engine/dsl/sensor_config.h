#pragma once
// Scenario keys of what the robot's sensors do to a reading (`dynamics.sensors`): Robot V reads
// joint angles through potentiometers and pressures through transducers into ADCs, so a plant
// that reports exact values would let a controller rely on precision the robot does not have.
// sim/sensor_model.h applies these; the hardware emulator shares them. The angle channels use the
// robot's calibration (robot.sensors.calibration: Robot V's table 11) when it has one.
//
// On by default in the walking task (its Bullet plant reads like Robot V's 8-bit A/D), off
// elsewhere: `enabled` left unset means "the task's default" (sensors_enabled() in scenario.h).
#include <optional>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

struct SensorModelConfig {
  std::optional<bool> enabled;  // unset: on for the walking task, off otherwise
  int bits = 8;
  Angle angle_noise = degrees(0);
  Pressure pressure_noise{0};
  Time lag = seconds(0);
  Angle calibration_margin = degrees(5);
  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "apply the sensor model (false: readings are exact); default: on for the walking task, off otherwise");
    a.field("bits", bits, "ADC resolution: each reading is one of 2^bits counts over its calibrated range", {.min = "1", .max = "24"});
    a.field("angle_noise", angle_noise, "standard deviation of Gaussian noise on joint angles, before quantisation", {.min = "0 deg", .max = "45 deg"});
    a.field("pressure_noise", pressure_noise, "standard deviation of Gaussian noise on pressures, before quantisation", {.min = "0 Pa", .max = "1 MPa"});
    a.field("lag", lag, "time constant of a first-order low pass on every reading (0: none)", {.min = "0 s", .max = "10 s"});
    a.field("calibration_margin", calibration_margin, "robots without a calibration file (robot.sensors.calibration): the ADC spans each joint's range of motion widened by this much on both sides; angles beyond it read as its ends", {.min = "0 deg", .max = "90 deg"});
  }
};

}  // namespace blaberus::dsl
