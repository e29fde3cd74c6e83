#pragma once
// Measured static force maps of a muscle (CSV: pressure_kPa (gauge), length_mm, force_N; '#'
// lines are comments and are kept as the data's source) and fitting force models to them.
#include <filesystem>
#include <string>
#include <vector>

#include "pneumatics/force_model.h"

namespace blaberus::pneumatics {

struct ForceMapPoint {
  double p_gauge = 0;  // [Pa, gauge]
  double length = 0;   // [m]
  double h = 0;        // contraction (l0 - length) / l0
  double force = 0;    // [N]
  int line = 0;        // in the CSV file
};

struct ForceMap {
  std::filesystem::path file;
  std::vector<std::string> comments;  // the file's '#' lines, without the '#'
  double nominal_length = 0.3;
  std::vector<ForceMapPoint> points;
  std::vector<double> pressures() const;  // distinct, ascending
};

// Reads a force map; every problem (a missing or different header, a short row, text where a
// number belongs, a negative pressure or force, a length at or beyond the nominal length's
// bounds, no data) is an InputError naming file and line.
ForceMap read_force_map(const std::filesystem::path& file, double nominal_length);

// Root-mean-square error of a model over the points [N] (the model's muscle_force(): tension
// only, within the stroke).
double force_rmse(const MuscleType& m, ForceModelKind kind, const std::vector<ForceMapPoint>& points);

struct FitResult {
  ForceModelKind kind{};
  MuscleType fitted;
  double rmse_in_sample = 0;   // [N]
  double rmse_cross = 0;       // leave-one-pressure-out: each pressure predicted by a fit without it [N]
  std::vector<double> cross_by_pressure;  // RMSE of each left-out pressure [N]
  int points = 0;
  std::string solver_status;   // Eigen's LevenbergMarquardt status of the full fit
};

// Least-squares fit (Eigen's Levenberg-Marquardt, numerical Jacobian) of the model's free
// parameters: tondu_lopez a, b (r0 and alpha0 kept); sarosi all six. Starts from `start`
// (sarosi: from a fixed guess when `start` has none).
FitResult fit_force_model(const ForceMap& map, const MuscleType& start, ForceModelKind kind);

}  // namespace blaberus::pneumatics
