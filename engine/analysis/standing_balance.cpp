#include "analysis/standing_balance.h"

#include <fmt/format.h>

#include <cmath>

namespace blaberus::analysis {
namespace {

using nlohmann::json;
constexpr double kIn = 0.0254;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double get(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

json standing_balance(const WalkingTrace& tr, const std::vector<Eigen::Vector3d>& attachments, const StaticSupport& statics, double body_length) {
  const std::size_t nl = tr.leg_names.size();
  json out = {{"legs", json::array()}, {"method", "inverse statics: minimum-norm non-negative foot forces balancing the weight and both tipping moments"}};
  bool recorded = tr.foot_load.size() == nl && tr.foot.size() == nl;
  for (std::size_t l = 0; recorded && l < nl; ++l) recorded = tr.foot_load[l].size() == tr.t.size() && tr.foot[l].size() == tr.t.size();
  if (!recorded || statics.foot_force.size() != nl || statics.feet.size() != nl || attachments.size() != nl) {
    out["agree"] = false;
    out["reason"] = "the run recorded no foot loads (leg.<LEG>.load)";
    return out;
  }
  std::vector<double> mean(nl, 0.0);
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  std::size_t n = 0, cop_n = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] < tr.settle) continue;
    double total = 0;
    Eigen::Vector2d moment = Eigen::Vector2d::Zero();
    for (std::size_t l = 0; l < nl; ++l) {
      const double f = tr.foot_load[l][k];
      mean[l] += f;
      total += f;
      moment += f * (attachments[l] + tr.foot[l][k]).head<2>();
    }
    ++n;
    if (total > 0) {
      cop += moment / total;
      ++cop_n;
    }
  }
  if (n == 0 || cop_n == 0) {
    out["agree"] = false;
    out["reason"] = "no sample after settle carries load";
    return out;
  }
  double sim_total = 0, is_total = 0;
  Eigen::Vector2d is_cop = Eigen::Vector2d::Zero();
  for (std::size_t l = 0; l < nl; ++l) {
    mean[l] /= static_cast<double>(n);
    sim_total += mean[l];
    is_total += statics.foot_force[l];
    is_cop += statics.foot_force[l] * statics.feet[l].head<2>();
  }
  is_cop /= is_total;
  cop /= static_cast<double>(cop_n);
  for (std::size_t l = 0; l < nl; ++l)
    out["legs"].push_back({{"leg", tr.leg_names[l]},
                           {"inverse_statics_N", num(statics.foot_force[l])},
                           {"inverse_statics_share", num(statics.foot_force[l] / is_total)},
                           {"simulation_N", num(mean[l])},
                           {"simulation_share", num(mean[l] / sim_total)}});
  const double total_gap = std::abs(sim_total - is_total) / is_total;
  const double cop_gap = (cop - is_cop).norm() / body_length;
  out["total"] = {{"inverse_statics_N", num(is_total)}, {"simulation_N", num(sim_total)}, {"relative_gap", num(total_gap)}};
  out["centre_of_pressure"] = {{"inverse_statics_in", {num(is_cop.x() / kIn), num(is_cop.y() / kIn)}},
                               {"simulation_in", {num(cop.x() / kIn), num(cop.y() / kIn)}},
                               {"gap_in", num((cop - is_cop).norm() / kIn)},
                               {"gap_share_of_body_length", num(cop_gap)}};
  out["agree"] = total_gap <= kStandingAgreement && cop_gap <= kStandingAgreement;
  return out;
}

record::Table standing_balance_table(const json& b) {
  record::Table t;
  t.title = "Load on the feet, standing: inverse statics and simulation";
  t.header = {"foot", "inverse statics [N]", "share", "simulation (mean after settle) [N]", "share"};
  if (!b.contains("total")) {
    t.note = b.value("reason", std::string("not measured"));
    return t;
  }
  for (const auto& l : b["legs"])
    t.rows.push_back({l["leg"].get<std::string>(), fmt::format("{:.1f}", get(l["inverse_statics_N"])), fmt::format("{:.1f} %", 100 * get(l["inverse_statics_share"])),
                      fmt::format("{:.1f}", get(l["simulation_N"])), fmt::format("{:.1f} %", 100 * get(l["simulation_share"]))});
  const auto& tot = b["total"];
  t.rows.push_back({"total", fmt::format("{:.1f}", get(tot["inverse_statics_N"])), "", fmt::format("{:.1f}", get(tot["simulation_N"])),
                    fmt::format("gap {:.2f} %", 100 * get(tot["relative_gap"]))});
  const auto& c = b["centre_of_pressure"];
  t.rows.push_back({"centre of pressure x, y [in]", fmt::format("{:.2f}, {:.2f}", get(c["inverse_statics_in"][0]), get(c["inverse_statics_in"][1])), "",
                    fmt::format("{:.2f}, {:.2f}", get(c["simulation_in"][0]), get(c["simulation_in"][1])),
                    fmt::format("gap {:.2f} in ({:.2f} % of the body length)", get(c["gap_in"]), 100 * get(c["gap_share_of_body_length"]))});
  t.note = fmt::format("Six feet are statically indeterminate: {}. Agreement target: totals and centre of pressure within {:g} % ({}).",
                       b["method"].get<std::string>(), 100 * kStandingAgreement, b["agree"].get<bool>() ? "met" : "NOT met");
  return t;
}

}  // namespace blaberus::analysis
