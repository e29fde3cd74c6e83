#pragma once
// The scenario's sensor model as a simulated plant applies it: on when sensors_enabled() says so,
// its angle channels from the robot's calibration file (robot.sensors.calibration, Robot V's
// table 11) when the robot names one, else the generic ROM span of dynamics.sensors.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "model/joint_calibration.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/sensor_model.h"

namespace blaberus::assemble {

// The robot's calibration, read and checked: a row per joint, and every joint's range in
// robot.sensors.check_rom (default: the robot's default_rom) reading inside 0..255 within
// robot.sensors.rom_tolerance. std::nullopt when the robot names no file. InputError naming the
// file and line (or the key) of what is wrong.
std::optional<model::JointCalibrationTable> robot_calibration(const dsl::LoadedScenario& loaded, const model::Model& model);

// Per joint, the map from engine angle to A/D counts of `bits`: table 11 (robot.sensors.calibration,
// re-zeroed as robot.sensors.rezero says; `announce` prints the shifts) or, for a robot without a
// file, its ROM widened by `generic_margin` spread over the counts. The simulated sensor model and
// the hardware backend (and its board emulator) read angles through the same maps.
std::vector<model::AdcMap> scenario_angle_maps(const dsl::LoadedScenario& loaded, const model::Model& model, int bits, bool announce,
                                               double generic_margin);

// The run's sensor model, or null when it is off. `pm` (may be null) sets the pressure channels'
// full scale: 1.25 times the regulator's absolute pressure. `announce` prints, as one warning on
// stderr, the joints whose active ROM (the one the gait and the joint limits use) reaches beyond
// what their sensor reads: there the controller sees a saturated reading.
std::unique_ptr<sim::SensorModel> scenario_sensor_model(const dsl::LoadedScenario& loaded, const model::Model& model,
                                                        const pneumatics::PneumaticModel* pm, bool announce = false);

// Those joints, "LF.alpha (ROM -65.0..-45.0 deg, reads -44.0..7.0 deg)", in joint order.
std::vector<std::string> joints_beyond_sensor_span(const sim::SensorModel& sensors, const model::Model& model);

}  // namespace blaberus::assemble
