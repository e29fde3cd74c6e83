// The workspace task: sweep each chosen leg over its range of motion and write the foot point
// cloud, its extents, a reachable-cell count, slice stance lengths and the seed's projection
// figures (figures 10-20).
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "common/atomic_file.h"
#include "kinematics/workspace.h"
#include "plot/figure.h"
#include "tasks/figure_formats.h"
#include "tasks/snapshots.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kIn = 0.0254;

// The seed's stated extents (chapter 3.1.1) for the right front leg, inches.
struct SeedExtent {
  const char* leg;
  double x0, x1, y0, y1, z0, z1;
};
constexpr SeedExtent kSeedExtents[] = {{"RF", -8, 10, -14, -6, -11.5, -2}};

const SeedExtent* seed_extent(const std::string& leg) {
  for (const auto& s : kSeedExtents)
    if (leg == s.leg) return &s;
  return nullptr;
}

struct LegResult {
  std::string leg;
  kinematics::Extents extents;
  std::size_t points = 0;
  std::size_t reachable_cells = 0;
  std::vector<kinematics::SliceExtent> slices;
  double side = 1.0;  // -1 for a left leg: stance slices are mirrored
};

void write_cloud_csv(const std::filesystem::path& path, const model::LegModel& leg,
                     const std::vector<double>& qs, const std::vector<model::Vector3d>& cloud) {
  AtomicOutput out(path);
  auto& os = out.stream();
  for (const auto& j : leg.joints) os << j << " [rad],";
  os << "x [m],y [m],z [m]\n";
  const auto dof = static_cast<std::size_t>(leg.dof());
  std::string line;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    line.clear();
    for (std::size_t j = 0; j < dof; ++j) fmt::format_to(std::back_inserter(line), "{},", qs[i * dof + j]);
    fmt::format_to(std::back_inserter(line), "{},{},{}\n", cloud[i].x(), cloud[i].y(), cloud[i].z());
    os << line;
  }
  out.commit();
}

std::vector<std::filesystem::path> write_projections(TaskContext& ctx, const std::string& leg,
                                                     const std::vector<model::Vector3d>& cloud) {
  struct Proj {
    const char* name;
    int a, b;
    const char* la;
    const char* lb;
  };
  const Proj projs[] = {{"xy", 0, 1, "x [in]", "y [in]"}, {"xz", 0, 2, "x [in]", "z [in]"}, {"yz", 1, 2, "y [in]", "z [in]"}};
  std::vector<std::filesystem::path> written;
  const auto formats = figure_formats(ctx.loaded.scenario.output);
  for (const auto& p : projs) {
    plot::Figure f;
    f.title = fmt::format("Workspace of leg {} ({} ROM): {} projection", leg, ctx.model.rom_set,
                          std::string(1, static_cast<char>(std::toupper(p.name[0]))) + "-" +
                              std::string(1, static_cast<char>(std::toupper(p.name[1]))));
    f.xlabel = p.la;
    f.ylabel = p.lb;
    f.equal_aspect = true;
    f.legend = false;
    plot::Series s;
    s.label = "foot positions";
    // Many poses land on the same spot of a projection; one point per 0.1 in cell draws the
    // same picture and keeps the SVG/PDF a size a paper can take (160k points made 66 MB).
    constexpr double kCell = 0.1;
    std::unordered_set<std::uint64_t> seen;
    s.style = plot::Series::Style::Points;
    s.width = 0.6;  // tens of thousands of points: small markers show the shape
    s.x.reserve(cloud.size());
    s.y.reserve(cloud.size());
    for (const auto& c : cloud) {
      const double u = c(p.a) / kIn, v = c(p.b) / kIn;
      const auto key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(u / kCell)))) << 32) |
                       static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(v / kCell)));
      if (!seen.insert(key).second) continue;
      s.x.push_back(u);
      s.y.push_back(v);
    }
    f.series.push_back(std::move(s));
    const std::string stem = fmt::format("workspace_{}_{}", leg, p.name);
    plot::save_figure(f, ctx.run.figures_dir() / stem, formats);
    written.push_back(std::filesystem::path("figures") / (stem + ".png"));
  }
  return written;
}

// The workspace task's motion for snapshots: over one second every joint of the swept legs
// moves from its ROM minimum to its maximum together; the other legs hold their ROM middle.
constexpr double kSweepDuration = 1.0;

render::Timeline sweep_timeline(const model::Model& m, const std::vector<std::string>& swept) {
  render::Timeline tl;
  tl.start = 0.0;
  tl.end = kSweepDuration;
  const model::Model* mp = &m;
  tl.pose = [mp, swept](double t) {
    render::RobotPose p = render::rom_mid_pose(*mp);
    const double a = std::clamp(t / kSweepDuration, 0.0, 1.0);
    for (std::size_t l = 0; l < mp->legs.size(); ++l) {
      if (std::find(swept.begin(), swept.end(), mp->legs[l].name) == swept.end()) continue;
      for (std::size_t j = 0; j < p.q[l].size(); ++j) {
        const auto& r = mp->legs[l].rom[j];
        p.q[l][j] = r.min + a * (r.max - r.min);
      }
    }
    return p;
  };
  return tl;
}

}  // namespace

void validate_workspace(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& w = loaded.scenario.workspace;
  std::vector<Diagnostic> diags;
  auto loc = [&](const std::string& path) {
    auto it = loaded.sources.find(path);
    return it != loaded.sources.end() ? it->second : SourceLoc{loaded.file.string(), 0, 0};
  };
  if (w.legs.empty()) diags.push_back({loc("workspace.legs"), "workspace.legs", "no legs to sweep", ""});
  for (std::size_t i = 0; i < w.legs.size(); ++i) {
    if (!model.find_leg(w.legs[i]))
      diags.push_back({loc(fmt::format("workspace.legs[{}]", i)), "workspace.legs", "unknown leg '" + w.legs[i] + "'",
                       "legs are RF, RM, RR, LF, LM, LR"});
  }
  for (const auto& [joint, n] : w.samples) {
    bool any = false;
    for (const auto& l : w.legs)
      if (const auto* leg = model.find_leg(l)) any = any || leg->joint_index(joint) >= 0;
    if (!any) diags.push_back({loc("workspace.samples." + joint), "workspace.samples." + joint, "no swept leg has a joint '" + joint + "'", ""});
  }
  // A sweep is a full grid: keep it to what a workstation can plot (about 5 million points per leg).
  for (const auto& l : w.legs) {
    const auto* leg = model.find_leg(l);
    if (!leg) continue;
    const auto n = kinematics::sweep_size(*leg, {w.samples_per_joint, w.samples});
    if (n > 5'000'000)
      diags.push_back({loc("workspace.samples_per_joint"), "workspace.samples_per_joint",
                       fmt::format("leg {} would sweep {} points, more than 5,000,000", l, n), "use fewer samples per joint"});
  }
  if (!diags.empty()) throw InputError(std::move(diags));
  validate_snapshots(loaded, model, 0.0, kSweepDuration);
}

bool run_workspace(TaskContext& ctx) {
  const auto& w = ctx.loaded.scenario.workspace;
  const kinematics::SweepOptions opt{w.samples_per_joint, w.samples};
  std::vector<LegResult> results;
  std::vector<std::filesystem::path> figures;
  nlohmann::ordered_json extents_json = nlohmann::ordered_json::object();
  for (const auto& name : w.legs) {
    const auto& leg = ctx.model.leg(name);
    LegResult r;
    r.leg = name;
    std::vector<model::Vector3d> cloud;
    std::vector<double> qs;  // joint angles of pose i at [i * dof, (i + 1) * dof)
    kinematics::ReachableGrid grid(w.grid_cell.si);
    const std::size_t total = kinematics::sweep_size(leg, opt);
    cloud.reserve(total);
    qs.reserve(total * static_cast<std::size_t>(leg.dof()));
    kinematics::sweep(
        leg, opt,
        [&](const kinematics::WorkspaceSample& s) {
          cloud.push_back(s.foot);
          qs.insert(qs.end(), s.q.begin(), s.q.end());
          r.extents.add(s.foot);
          grid.add(s.foot);
        },
        [&](std::size_t done, std::size_t all) { ctx.progress.update("sweep " + name, done, all); });
    ctx.progress.finish();
    if (ctx.stop) return false;
    r.points = cloud.size();
    r.reachable_cells = grid.size();
    // A slice's y is written for the right-side legs (like the foot paths); a left leg's cloud is
    // the mirror image, so its slice is at -y.
    const double side = leg.side == model::Side::Left ? -1.0 : 1.0;
    r.side = side;
    for (const auto& sl : w.stance_slices) {
      std::optional<double> y;
      if (sl.y) y = side * sl.y->si;
      r.slices.push_back(kinematics::slice_x_extent(cloud, sl.z.si, y, sl.tolerance.si));
    }
    write_cloud_csv(ctx.run.file("workspace_" + name + ".csv"), leg, qs, cloud);
    const auto f = write_projections(ctx, name, cloud);
    figures.insert(figures.end(), f.begin(), f.end());

    auto range = [](double a, double b) { return nlohmann::ordered_json::array({a, b}); };
    nlohmann::ordered_json j;
    j["points"] = r.points;
    j["rom_set"] = ctx.model.rom_set;
    for (int a = 0; a < 3; ++a) {
      const char* ax[] = {"x", "y", "z"};
      j[std::string(ax[a]) + "_m"] = range(r.extents.min(a), r.extents.max(a));
      j[std::string(ax[a]) + "_in"] = range(r.extents.min(a) / kIn, r.extents.max(a) / kIn);
    }
    j["reachable_cells"] = r.reachable_cells;
    j["grid_cell_m"] = w.grid_cell.si;
    auto slices = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < r.slices.size(); ++i) {
      const auto& sc = w.stance_slices[i];
      const auto& s = r.slices[i];
      nlohmann::ordered_json sj{{"z_in", sc.z.si / kIn}, {"points", s.points}};
      if (sc.y) sj["y_in"] = r.side * sc.y->si / kIn;
      if (s.points) {
        sj["x_in"] = range(s.x_min / kIn, s.x_max / kIn);
        sj["stance_length_in"] = (s.x_max - s.x_min) / kIn;
      }
      slices.push_back(sj);
    }
    j["slices"] = slices;
    extents_json[name] = j;
    results.push_back(std::move(r));
  }
  write_file_atomic(ctx.run.file("workspace_extents.json"), extents_json.dump(2) + "\n");

  std::vector<record::Metric> metrics;
  for (const auto& r : results) {
    const auto* seed = seed_extent(r.leg);
    const char* ax[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const double s0[] = {seed ? seed->x0 : 0, seed ? seed->y0 : 0, seed ? seed->z0 : 0};
      const double s1[] = {seed ? seed->x1 : 0, seed ? seed->y1 : 0, seed ? seed->z1 : 0};
      metrics.push_back({fmt::format("{} foot {} min", r.leg, ax[a]), r.extents.min(a) / kIn, "in",
                         seed ? fmt::format("{} (ch. 3.1.1, approx.)", s0[a]) : ""});
      metrics.push_back({fmt::format("{} foot {} max", r.leg, ax[a]), r.extents.max(a) / kIn, "in",
                         seed ? fmt::format("{} (ch. 3.1.1, approx.)", s1[a]) : ""});
    }
    for (std::size_t i = 0; i < r.slices.size(); ++i) {
      const auto& sc = w.stance_slices[i];
      const auto& s = r.slices[i];
      const std::string where = sc.y ? fmt::format("z = {:g} in, y = {:g} in", sc.z.si / kIn, r.side * sc.y->si / kIn)
                                     : fmt::format("z = {:g} in", sc.z.si / kIn);
      const bool seed_rear = r.leg == "RR" && std::abs(sc.z.si / kIn + 8) < 1e-9;
      record::Metric m{fmt::format("{} stance length at {}", r.leg, where), s.points ? (s.x_max - s.x_min) / kIn : std::nan(""), "in",
                       seed_rear ? "4 (between x = -14 and -10, ch. 3.1.3)" : ""};
      if (!s.points)
        m.why = fmt::format("no foot position of the sweep lies within {:g} in of the slice", sc.tolerance.si / kIn);
      metrics.push_back(std::move(m));
    }
    metrics.push_back({fmt::format("{} reachable cells", r.leg), static_cast<double>(r.reachable_cells),
                       fmt::format("cells of {:g} in", w.grid_cell.si / kIn), ""});
  }
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "Workspace: " + ctx.loaded.scenario.name;
  rep.summary = fmt::format(
      "Robot {}, ROM set '{}', {} samples per joint (model {}). Foot positions in each leg's BC-joint frame "
      "(body-aligned axes). Point clouds: workspace_<leg>.csv; extents: workspace_extents.json.",
      ctx.model.name, ctx.model.rom_set, w.samples_per_joint, ctx.model.fingerprint);
  const auto snapshots = write_snapshots(ctx, sweep_timeline(ctx.model, w.legs));
  figures.insert(figures.end(), snapshots.shown.begin(), snapshots.shown.end());
  rep.metrics = metrics;
  rep.figures = figures;
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
