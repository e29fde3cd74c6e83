// The seed's chapter 7 figures from a walking trace. Colours follow the seed: desired in red
// (palette vermillion), actual in blue.
#include <algorithm>
#include <numbers>

#include "common/errors.h"
#include "tasks/footfall_figure.h"
#include "tasks/walking_figures.h"

namespace blaberus::tasks {
namespace {

using analysis::WalkingTrace;

constexpr double kIn = 0.0254;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr int kBlue = 0, kRed = 1;

plot::Series line(std::string label, std::vector<double> x, std::vector<double> y, int colour) {
  plot::Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.colour = colour;
  return s;
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [k](double a) { return a * k; });
  return out;
}

std::vector<double> component(const std::vector<Eigen::Vector3d>& v, int axis, double k) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [axis, k](const Eigen::Vector3d& p) { return p(axis) * k; });
  return out;
}

int leg_index(const WalkingTrace& tr, const std::string& leg) {
  const auto it = std::find(tr.leg_names.begin(), tr.leg_names.end(), leg);
  return it == tr.leg_names.end() ? -1 : static_cast<int>(it - tr.leg_names.begin());
}

// One panel per joint of the leg (figures 62/63/66/67); empty when the leg has no recorded joints.
plot::MultiFigure joint_angles(const WalkingTrace& tr, const std::string& leg, int l) {
  plot::MultiFigure m;
  m.title = leg + " joint angles: desired and actual";
  m.share_x = true;
  for (std::size_t j = 0; j < tr.joint_leg.size(); ++j) {
    if (tr.joint_leg[j] != l || j >= tr.q.size() || j >= tr.q_des.size()) continue;
    if (tr.q[j].size() != tr.t.size() || tr.q_des[j].size() != tr.t.size()) continue;
    const std::string& name = j < tr.joint_names.size() ? tr.joint_names[j] : leg;
    plot::Figure f;
    f.xlabel = "time [s]";
    f.ylabel = name.substr(name.find('.') + 1) + " [deg]";
    f.series.push_back(line("desired", tr.t, scaled(tr.q_des[j], kDeg), kRed));
    f.series.push_back(line("actual", tr.t, scaled(tr.q[j], kDeg), kBlue));
    m.panels.push_back(std::move(f));
  }
  return m;
}

// The right legs' foot paths in the BC frame, side view (figures 64/68).
plot::MultiFigure foot_paths(const WalkingTrace& tr) {
  plot::MultiFigure m;
  m.title = "Foot paths relative to the BC joints (side view): desired and actual";
  for (std::size_t l = 0; l < tr.leg_names.size(); ++l) {
    if (tr.leg_names[l].empty() || tr.leg_names[l][0] != 'R' || l >= tr.foot.size() || l >= tr.foot_des.size()) continue;
    if (tr.foot[l].empty() && tr.foot_des[l].empty()) continue;
    plot::Figure f;
    f.xlabel = "x [in]";
    f.ylabel = tr.leg_names[l] + " z [in]";
    f.equal_aspect = true;
    f.series.push_back(line("desired", component(tr.foot_des[l], 0, 1 / kIn), component(tr.foot_des[l], 2, 1 / kIn), kRed));
    f.series.push_back(line("actual", component(tr.foot[l], 0, 1 / kIn), component(tr.foot[l], 2, 1 / kIn), kBlue));
    m.panels.push_back(std::move(f));
  }
  m.height_px = 100 + 400 * static_cast<int>(m.panels.size());
  return m;
}

// Body COM height (figures 65/69), then roll, pitch and yaw.
plot::MultiFigure body_bounce(const WalkingTrace& tr) {
  plot::MultiFigure m;
  m.title = "Body motion: centre-of-mass height and rotation";
  m.share_x = true;
  plot::Figure z;
  z.xlabel = "t [s]";
  z.ylabel = "body COM z [in]";
  z.legend = false;
  z.series.push_back(line("z", tr.t, component(tr.body_pos, 2, 1 / kIn), kBlue));
  m.panels.push_back(std::move(z));
  if (tr.body_rpy.size() == tr.t.size()) {
    plot::Figure r;
    r.xlabel = "t [s]";
    r.ylabel = "rotation [deg]";
    const char* names[3] = {"roll", "pitch", "yaw"};
    for (int a = 0; a < 3; ++a) r.series.push_back(line(names[a], tr.t, component(tr.body_rpy, a, kDeg), a));
    m.panels.push_back(std::move(r));
  }
  return m;
}

}  // namespace

void write_walking_figures(const WalkingTrace& tr, const std::filesystem::path& dir, const plot::Formats& formats,
                           const std::string& leg) {
  const int l = leg_index(tr, leg);
  if (l < 0) throw InputError("the walking trace has no leg '" + leg + "' to plot the joint angles of");
  std::filesystem::create_directories(dir);
  if (tr.t.empty()) return;
  if (auto m = joint_angles(tr, leg, l); !m.panels.empty()) plot::save_figure(m, dir / ("joint_angles_" + leg), formats);
  bool feet = true;
  for (std::size_t i = 0; i < tr.foot.size() && i < tr.foot_des.size(); ++i)
    feet = feet && tr.foot[i].size() == tr.t.size() && tr.foot_des[i].size() == tr.t.size();
  if (auto m = foot_paths(tr); feet && !m.panels.empty()) plot::save_figure(m, dir / "foot_paths", formats);
  if (tr.body_pos.size() == tr.t.size()) plot::save_figure(body_bounce(tr), dir / "body_bounce", formats);
  if (tr.stance.size() == tr.leg_names.size()) {
    std::vector<TimeSpans> swing, off;
    for (const auto& s : tr.stance) swing.push_back(spans_where_zero(tr.t, s));
    if (tr.foot_contact.size() == tr.leg_names.size())
      for (const auto& c : tr.foot_contact) off.push_back(spans_where_zero(tr.t, c));
    plot::save_figure(footfall_figure(tr.leg_names, swing, off), dir / "footfall", formats);
  }
}

}  // namespace blaberus::tasks
