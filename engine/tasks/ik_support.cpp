#include "tasks/ik_support.h"

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "plot/figure.h"
#include "tasks/figure_formats.h"

namespace blaberus::tasks {
namespace {
constexpr double kIn = 0.0254;
using dsl::Length;
}

dsl::GridBoxConfig default_grid_box(const std::string& type) {
  using dsl::inches;
  dsl::GridBoxConfig b;  // the seed's front/middle box
  if (type == "front") {
    b.x = {inches(-2), inches(10)};
    b.z = {inches(-12), inches(-3)};
  } else if (type == "rear") {
    b.x = {inches(-15), inches(-4)};
    b.y = {inches(-13), inches(-4)};
    b.z = {inches(-10), inches(-4)};
  }
  return b;
}

void write_grid_csv(const std::filesystem::path& path, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid) {
  AtomicOutput out(path);
  auto& os = out.stream();
  os << "x [in],y [in],z [in],status,error [in],rom_excess [deg],worst_joint";
  for (const auto& j : leg.joints) os << "," << j << " [deg]";
  os << "\n";
  std::string line;
  for (const auto& g : grid) {
    line.clear();
    const auto& r = g.result;
    fmt::format_to(std::back_inserter(line), "{:.6g},{:.6g},{:.6g},{},{:.3e},{:.4f},{}", g.target.x() / kIn, g.target.y() / kIn,
                   g.target.z() / kIn, ik::status_name(r.status), r.error / kIn, r.rom_excess * 180 / M_PI,
                   r.worst_joint >= 0 ? leg.joints[static_cast<std::size_t>(r.worst_joint)] : "");
    for (Eigen::Index i = 0; i < r.q.size(); ++i) fmt::format_to(std::back_inserter(line), ",{:.8f}", r.q(i) * 180 / M_PI);
    os << line << "\n";
  }
  out.commit();
}

std::filesystem::path write_grid_figure(TaskContext& ctx, const model::LegModel& leg, const std::vector<ik::GridPoint>& grid,
                                        const std::string& stem) {
  plot::MultiFigure mf;
  mf.title = fmt::format("Reachable points of leg {} (MMP, {} ROM)", leg.name, ctx.model.rom_set);
  const int views[2][2] = {{0, 2}, {0, 1}};
  const char* names[2] = {"side view", "top view"};
  const char* ylabels[2] = {"z [in]", "y [in]"};
  for (int v = 0; v < 2; ++v) {
    plot::Figure f;
    f.title = names[v];
    f.xlabel = "x [in]";
    f.ylabel = ylabels[v];
    f.equal_aspect = true;
    plot::Series in, outside, out;
    in.label = "on target, inside the ROM";
    outside.label = "on target, outside the ROM";
    out.label = "singular or unreachable";
    in.style = outside.style = out.style = plot::Series::Style::Points;
    in.colour = 0;
    outside.colour = 5;
    out.colour = 1;
    in.width = 1.2;
    outside.width = out.width = 0.8;
    for (const auto& g : grid) {
      auto& s = g.result.status == ik::IkStatus::Ok ? in : g.result.on_target() ? outside : out;
      s.x.push_back(g.target(views[v][0]) / kIn);
      s.y.push_back(g.target(views[v][1]) / kIn);
    }
    f.series = {outside, in, out};
    mf.panels.push_back(std::move(f));
  }
  mf.height_px = 1100;
  plot::save_figure(mf, ctx.run.figures_dir() / stem, figure_formats(ctx.loaded.scenario.output));
  return std::filesystem::path("figures") / (stem + ".png");
}

}  // namespace blaberus::tasks
