#pragma once
// A puppet file: the joint targets of a whole run against time at one uniform rate, made before
// the robot moves and read before it starts (the seed's 8.4.1: "The joint position commands are
// saved in a formatted file. This puppet file is read before Robot V starts to move."). CSV text:
//
//   # blaberus puppet 1
//   # rate: 100
//   # robot: robot5
//   # source: recorded from output/air_walking_tripod-20261213T080102Z-3fa2c1
//   # angles: degrees, engine convention
//   t,RF.gamma,RF.beta,RF.alpha,RF.cf,RF.ft,...,LR.ft,stance.RF,...,stance.LR
//   0.000000,-32.1623,-50.0000,...,1,0,...
//
// The first line names the format and its version. Before the header row, `rate` (rows per
// second, Hz) and `angles` (only "degrees, engine convention" is read) are required; `robot` and
// `source` are for the reader; any other '#' line is a comment, here or between rows. The header
// row is `t`, then every joint of the robot exactly once (<LEG>.<joint>; written in the model's
// order, read in any order), then optionally `stance.<LEG>` columns: 1 stance, 0 swing (for the
// footfall figures and gait metrics of a playback; a leg without one counts as in stance). Row r
// is at t = r / rate from t = 0, within 1 % of a period; at least two rows. Every problem is an
// InputError at the file's line and column.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "model/model.h"

namespace blaberus::puppet {

inline constexpr const char* kMagic = "blaberus puppet 1";
inline constexpr const char* kAngles = "degrees, engine convention";

struct PuppetFile {
  double rate = 0;                  // [Hz] rows per second
  std::string robot, source;        // as the header says; may be empty
  std::vector<std::string> joints;  // "RF.gamma", model order
  std::vector<std::string> legs;    // "RF", model order
  std::vector<double> q;            // [rad] engine convention, row-major: rows() x joints
  std::vector<bool> has_stance;     // per leg: the file has its stance column
  std::vector<char> stance;         // row-major rows() x legs: 1 stance, 0 swing (1 without a column)
  // Where it was read from, for messages (empty when made in memory): per row its line, and per
  // row and joint the column its cell starts at.
  std::filesystem::path file;
  std::vector<int> lines, columns;

  std::size_t rows() const { return joints.empty() ? 0 : q.size() / joints.size(); }
  double time(std::size_t row) const { return static_cast<double>(row) / rate; }
  double duration() const { return rows() < 2 ? 0.0 : time(rows() - 1); }  // [s] of the last row
  std::span<const double> row(std::size_t r) const { return std::span<const double>(q).subspan(r * joints.size(), joints.size()); }
  bool row_stance(std::size_t r, std::size_t leg) const { return stance[r * legs.size() + leg] != 0; }
  int line(std::size_t r) const { return r < lines.size() ? lines[r] : 0; }
  int column(std::size_t r, std::size_t joint) const { return r * joints.size() + joint < columns.size() ? columns[r * joints.size() + joint] : 0; }
};

// The model's joint names in model order ("RF.gamma", ...) and its leg names.
std::vector<std::string> joint_names(const model::Model& model);
std::vector<std::string> leg_names(const model::Model& model);

// An empty file for `model`'s joints and legs (stance columns for every leg when `with_stance`).
PuppetFile empty_puppet(const model::Model& model, double rate, bool with_stance);

// Reads `file` for `model`: its joints are the columns a file must have; every problem (no file,
// no or wrong first line, a missing rate or angles line, an unknown, repeated or missing column,
// a cell that is not a number, a time off the rate, fewer than two rows) is an InputError at
// file:line:col.
PuppetFile load_puppet(const std::filesystem::path& file, const model::Model& model);

// The text of `p` in the format above, and written atomically to `file`.
std::string format_puppet(const PuppetFile& p);
void write_puppet(const std::filesystem::path& file, const PuppetFile& p);

}  // namespace blaberus::puppet
