#pragma once
// The frame of every leg segment at a pose, for drawing meshes and exporting URDF.
//
// Each segment frame is the right-side chain's frame at the segment's proximal joint
// (the seed's appendix chain, see dsl/robot_config.h):
//   gamma_link  origin BC joint, axes after the first joint rotation of C01 (front legs: gamma);
//               only legs whose C01 holds two joints have one
//   coxa_I      origin BC joint, axes after C01; the segment runs along l1
//   coxa_II     origin end of coxa I, axes after C01 C12; runs along l2
//   femur       origin CF joint, axes after Rz(cf); runs along l3
//   tibia       origin FT joint, axes after Rz(ft); runs along l4
//   tarsus      origin the tibia's end, tibia axes; runs along l5 (only legs with a tarsus)
//   foot        origin the foot point, tibia axes
// Left legs are the mirror image in the body's x-z plane: their transforms contain the
// reflection y -> -y, so a right-side mesh drawn with them is the left leg's mirrored mesh.
#include <Eigen/Geometry>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "model/model.h"

namespace blaberus::kinematics {

enum class Segment { GammaLink, CoxaI, CoxaII, Femur, Tibia, Tarsus, Foot };
inline constexpr std::array<Segment, 7> kSegments{Segment::GammaLink, Segment::CoxaI, Segment::CoxaII, Segment::Femur,
                                                  Segment::Tibia,     Segment::Tarsus, Segment::Foot};
const char* segment_name(Segment s);                // "gamma_link", "coxa_I", ...
bool parse_segment(const std::string& name, Segment& out);
std::string segment_names();                         // "gamma_link, coxa_I, ..." for messages

// True when the leg type has this segment (only a C01 with two joints has a gamma link, only a
// leg type with a tarsus a tarsus).
bool has_segment(const model::LegModel& leg, Segment s);

struct SegmentFrame {
  Segment segment;
  Eigen::Affine3d body_from_segment;  // a rigid motion, times the mirror for left legs
};

// The leg's segments at joint angles q (engine convention, canonical order), proximal first.
std::vector<SegmentFrame> segment_frames(const model::LegModel& leg, std::span<const double> q);

// The mirror of the body's x-z plane (identity for right legs).
Eigen::Matrix3d side_mirror(const model::LegModel& leg);

}  // namespace blaberus::kinematics
