#include "pneumatics/force_map.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "common/errors.h"
#include "common/text.h"

namespace blaberus::pneumatics {

std::vector<double> ForceMap::pressures() const {
  std::set<double> s;
  for (const auto& p : points) s.insert(p.p_gauge);
  return {s.begin(), s.end()};
}

namespace {

bool parse_number(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc{} && p == t.data() + t.size() && std::isfinite(out);
}

}  // namespace

ForceMap read_force_map(const std::filesystem::path& file, double nominal_length) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file.string(), 0, 0}, "", "cannot read the force map file", "check the path");
  ForceMap map;
  map.file = file;
  map.nominal_length = nominal_length;
  std::string raw;
  int line_no = 0;
  bool header = false;
  auto fail = [&](int col, const std::string& msg, const std::string& hint = {}) {
    throw InputError(SourceLoc{file.string(), line_no, col}, "", msg, hint);
  };
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find('\0') != std::string::npos) fail(1, "the force map holds NUL bytes: not a CSV text file");
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      map.comments.push_back(trim(line.substr(1)));
      continue;
    }
    const auto cells = split(line, ',');
    if (!header) {
      if (cells.size() != 3 || trim(cells[0]) != "pressure_kPa" || trim(cells[1]) != "length_mm" || trim(cells[2]) != "force_N")
        fail(1, "expected the header 'pressure_kPa,length_mm,force_N', got '" + line + "'",
             "columns: gauge pressure in kPa, muscle length in mm, force in N");
      header = true;
      continue;
    }
    if (cells.size() != 3) fail(1, fmt::format("expected 3 values (pressure_kPa, length_mm, force_N), got {}", cells.size()));
    double v[3];
    int col = 1;
    for (int k = 0; k < 3; ++k) {
      if (!parse_number(cells[static_cast<std::size_t>(k)], v[k]))
        fail(col, fmt::format("'{}' is not a number", trim(cells[static_cast<std::size_t>(k)])));
      col += static_cast<int>(cells[static_cast<std::size_t>(k)].size()) + 1;
    }
    if (v[0] < 0) fail(1, "negative pressure; the column is gauge pressure (kPa above ambient)");
    if (v[1] <= 0 || v[1] * 1e-3 >= 2.0 * nominal_length)
      fail(1, fmt::format("length {} mm is not a length of a muscle of nominal length {:g} mm", v[1], nominal_length * 1e3));
    if (v[2] < 0) fail(1, "negative force; a muscle only pulls (use 0 for no tension)");
    ForceMapPoint p;
    p.p_gauge = v[0] * 1e3;
    p.length = v[1] * 1e-3;
    p.h = (nominal_length - p.length) / nominal_length;
    p.force = v[2];
    p.line = line_no;
    map.points.push_back(p);
  }
  if (!header) throw InputError(SourceLoc{file.string(), line_no, 0}, "", "no header 'pressure_kPa,length_mm,force_N' found");
  if (map.points.empty()) throw InputError(SourceLoc{file.string(), line_no, 0}, "", "the force map has a header but no data rows");
  return map;
}

double force_rmse(const MuscleType& m, ForceModelKind kind, const std::vector<ForceMapPoint>& points) {
  double s = 0;
  for (const auto& p : points) {
    const double e = std::max(0.0, muscle_force(m, kind, p.p_gauge, p.h)) - p.force;
    s += e * e;
  }
  return points.empty() ? 0.0 : std::sqrt(s / static_cast<double>(points.size()));
}

namespace {

// Parameters are scaled to order one for the solver: areas in cm^2, forces in 100 N.
constexpr double kA = 1e-4;

void unpack(ForceModelKind kind, const Eigen::VectorXd& x, MuscleType& m) {
  if (kind == ForceModelKind::TonduLopez) {
    m.a = x[0];
    m.b = x[1];
  } else {
    m.has_sarosi = true;
    m.sarosi = {x[0] * kA, x[1] * 100.0, x[2], x[3] * kA, x[4] * kA, x[5] * 100.0, m.sarosi.h_min};
  }
}

Eigen::VectorXd pack(ForceModelKind kind, const MuscleType& m) {
  Eigen::VectorXd x;
  if (kind == ForceModelKind::TonduLopez) {
    x.resize(2);
    x << m.a, m.b;
  } else if (m.has_sarosi) {
    x.resize(6);
    const auto& s = m.sarosi;
    x << s.a / kA, s.b / 100.0, s.c, s.d / kA, s.e / kA, s.f / 100.0;
  } else {
    x.resize(6);
    x << 30.0, 0.0, -5.0, 0.0, 0.0, -1.0;  // F ~ 3e-3 m^2 * p * exp(-5 h) - 100 N
  }
  return x;
}

struct Residuals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  const std::vector<ForceMapPoint>* points;
  MuscleType base;
  ForceModelKind kind;
  int n_in;
  int inputs() const { return n_in; }
  int values() const { return static_cast<int>(points->size()); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    MuscleType m = base;
    unpack(kind, x, m);
    for (std::size_t i = 0; i < points->size(); ++i) {
      const auto& p = (*points)[i];
      r[static_cast<Eigen::Index>(i)] = std::max(0.0, muscle_force(m, kind, p.p_gauge, p.h)) - p.force;
    }
    return 0;
  }
};

const char* status_name(int s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "converged (relative reduction)";
    case RelativeErrorTooSmall: return "converged (relative error)";
    case RelativeErrorAndReductionTooSmall: return "converged (error and reduction)";
    case CosinusTooSmall: return "converged (gradient)";
    case TooManyFunctionEvaluation: return "stopped: too many evaluations";
    case FtolTooSmall: case XtolTooSmall: case GtolTooSmall: return "stopped: tolerance too small";
    default: return "stopped";
  }
}

MuscleType fit_points(const std::vector<ForceMapPoint>& pts, const MuscleType& start, ForceModelKind kind, std::string* status) {
  Eigen::VectorXd x = pack(kind, start);
  Residuals f{&pts, start, kind, static_cast<int>(x.size())};
  Eigen::NumericalDiff<Residuals> nd(f);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>> lm(nd);
  lm.parameters.maxfev = 20000;
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-12;
  const int st = lm.minimize(x);
  if (status) *status = status_name(st);
  MuscleType m = start;
  unpack(kind, x, m);
  return m;
}

}  // namespace

FitResult fit_force_model(const ForceMap& map, const MuscleType& start, ForceModelKind kind) {
  FitResult r;
  r.kind = kind;
  r.points = static_cast<int>(map.points.size());
  MuscleType first = start;
  if (kind == ForceModelKind::Sarosi) {
    // The exponential is only known where there is data: hold it below the smallest contraction.
    double h_min = map.points.front().h;
    for (const auto& p : map.points) h_min = std::min(h_min, p.h);
    first.sarosi.h_min = h_min;
  }
  r.fitted = fit_points(map.points, first, kind, &r.solver_status);
  r.rmse_in_sample = force_rmse(r.fitted, kind, map.points);
  double se = 0;
  std::size_t n = 0;
  for (const double p : map.pressures()) {
    std::vector<ForceMapPoint> train, test;
    for (const auto& pt : map.points) (pt.p_gauge == p ? test : train).push_back(pt);
    const MuscleType m = fit_points(train, first, kind, nullptr);
    const double e = force_rmse(m, kind, test);
    r.cross_by_pressure.push_back(e);
    se += e * e * static_cast<double>(test.size());
    n += test.size();
  }
  r.rmse_cross = n ? std::sqrt(se / static_cast<double>(n)) : 0.0;
  return r;
}

}  // namespace blaberus::pneumatics
