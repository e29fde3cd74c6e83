#pragma once
// Foot paths against the workspace of the active ROM set: a point is inside when some pose
// within the ROM reaches it, in the margin when a pose reaches it with no joint further than
// `margin` outside its range, beyond the margin otherwise. Found with MMP (exact, offline).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gait/foot_path.h"

namespace blaberus::gait {

enum class Reach { Inside, InMargin, Beyond };

struct ReachResult {
  Reach reach = Reach::Beyond;
  double excess = 0.0;  // [rad] worst joint outside the ROM (0 inside)
  int joint = -1;       // that joint, index into the leg's joints
};

class WorkspaceCheck {
 public:
  WorkspaceCheck(const model::LegModel& leg, double margin_rad);
  ReachResult check(const Eigen::Vector3d& p) const;
  const model::LegModel& leg() const { return *leg_; }
  double margin() const { return margin_; }

 private:
  const model::LegModel* leg_;
  model::LegModel widened_;  // the same leg with every range widened by the margin
  double margin_;
};

struct PathIssue {
  std::string leg;
  int index = 0;            // point index along the checked sequence
  Eigen::Vector3d point;    // [m], leg BC frame
  ReachResult result;
  std::string joint;        // "RF.cf", empty when no pose reaches the point
  std::string what;         // "nominal cycle", "swing from the lowest PEP target", ...
  std::string str() const;  // "leg RF: point 12 (x, y, z) in, nominal cycle, needs RF.cf 3.2 deg outside its ROM"
};

struct PathReport {
  std::vector<PathIssue> warnings;            // inside the margin, one per leg and sequence (the worst)
  std::optional<PathIssue> error;             // the first point beyond the margin
};

// Checks the points in order; stops at the first point beyond the margin.
void check_points(const WorkspaceCheck& ws, const std::vector<Eigen::Vector3d>& points, const std::string& what,
                  PathReport& report);

// The range of PEP targets a leg can use: from the lowest x whose stance point and swing from it
// stay within the margin (searched back from the PEP in `step`, at most `reach_back`) up to
// AEP - min_stroke (likewise checked).
struct PepRange {
  double lo = 0, hi = 0;
};
PepRange pep_range(const WorkspaceCheck& ws, const FootPath& path, double min_stroke, double step = 0.1 * 0.0254,
                   double reach_back = 3.0 * 0.0254);

}  // namespace blaberus::gait
