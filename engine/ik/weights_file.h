#pragma once
// IK network weights files (JSON): layer sizes, normalisation, units and angle convention of
// the outputs, and what the network was trained for (leg type, joint names, ROM set, model
// fingerprint). The seed's printed networks use the same format with their own units.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ik/leg_derivatives.h"
#include "ik/network.h"
#include "model/angle_convention.h"

namespace blaberus::ik {

inline constexpr const char* kWeightsFormat = "blaberus-ik-network";
inline constexpr int kWeightsVersion = 1;

struct NetworkWeights {
  std::string leg_type;                    // front | middle | rear
  std::vector<std::string> joints;         // output order (the seed's middle network: alpha, beta, cf, ft)
  std::optional<std::string> rom_set;      // the ROM set it was trained for (null: not tied to one)
  std::optional<std::string> fingerprint;  // the model it was trained for (null: not tied to one)
  // The leg type's own geometry and ROM it was trained for (model::leg_fingerprint of the type's
  // right-side leg). When given it decides the fit instead of the whole model's fingerprint, so a
  // variant that changes one leg type keeps the networks of the others.
  std::optional<std::string> leg_fingerprint;
  double input_scale_to_m = 1.0;           // input unit: m, mm or in
  std::string input_unit = "m";
  double output_scale_to_rad = 1.0;        // output unit: rad or deg
  std::string output_unit = "rad";
  model::AngleConvention convention = model::AngleConvention::Engine;
  Network network;
  nlohmann::json training = nlohmann::json::object();  // how it was made (grid, seed, errors)
  std::string source;                                  // free text: where the numbers come from
};

// Reads and checks a weights file; every problem is an InputError naming the file and the
// JSON path of the bad value.
NetworkWeights load_weights(const std::filesystem::path& file);
nlohmann::json weights_to_json(const NetworkWeights& w);
void save_weights(const NetworkWeights& w, const std::filesystem::path& file);  // atomic

// The model's right-side leg of a type (InputError if it has none).
const model::LegModel& right_leg_of_type(const model::Model& m, const std::string& type);

// True if the network's outputs are exactly this leg's joints (in any order).
bool same_joints(const NetworkWeights& w, const model::LegModel& leg);

// Refuses (InputError) a network that does not fit this leg of this model: other leg type, joint
// names or count, ROM set, or leg fingerprint (else model fingerprint) when the file names them.
void check_fits(const NetworkWeights& w, const model::LegModel& leg, const model::Model& m, const std::string& file);

// A network ready to solve one leg: targets in the leg's BC frame [m], angles in the engine
// convention [rad] (left legs use the right-side network on the mirrored target).
class NetworkIk {
 public:
  NetworkIk(const model::LegModel& leg, NetworkWeights w);
  JointVector solve(const Eigen::Vector3d& target) const;
  const NetworkWeights& weights() const { return w_; }

 private:
  const model::LegModel* leg_;
  NetworkWeights w_;
  std::vector<int> joint_of_output_;  // leg joint index of each network output
};

}  // namespace blaberus::ik
