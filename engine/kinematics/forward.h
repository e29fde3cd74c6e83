#pragma once
// Forward kinematics of one leg: free functions over the immutable LegModel.
#include <span>

#include "model/model.h"

namespace blaberus::kinematics {

using model::LegModel;
using model::Vector3d;

// Points of a leg, proximal to distal: BC joint, end of coxa I (the alpha joint on front and
// middle legs), CF joint, FT joint, foot.
struct LegPose {
  static constexpr int kPoints = 5;
  static constexpr const char* kPointNames[kPoints] = {"bc", "coxa_I_end", "cf", "ft", "foot"};
  std::array<Vector3d, kPoints> bc_frame;    // relative to the BC joint, body-aligned axes
  std::array<Vector3d, kPoints> body_frame;  // relative to the body origin
  const Vector3d& foot() const { return bc_frame[4]; }
};

// q: the leg's joint angles [rad], engine convention, canonical order (size leg.dof()).
LegPose forward_kinematics(const LegModel& leg, std::span<const double> q);

// Foot only, in the BC frame: the hot path for workspace sweeps and IK.
Vector3d foot_position(const LegModel& leg, std::span<const double> q);

}  // namespace blaberus::kinematics
