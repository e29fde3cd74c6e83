#pragma once
// What a puppet file commands at any time t: linear interpolation between the two rows around t
// (the control rate is usually higher than the file's), the first row before t = 0 and the last
// row from the file's end on (the robot holds the file's last pose). Stance is not interpolated:
// a leg is in the stance of the row at or before t.
#include <cstddef>
#include <memory>
#include <span>

#include "puppet/puppet_file.h"

namespace blaberus::puppet {

class PuppetPlayback {
 public:
  explicit PuppetPlayback(std::shared_ptr<const PuppetFile> file);

  // The joint targets at t [s] into `q` (size: the file's joints), allocation-free.
  void targets(double t, std::span<double> q) const;
  bool stance(double t, std::size_t leg) const;
  bool past_end(double t) const { return t > file_->duration(); }
  const PuppetFile& file() const { return *file_; }

 private:
  std::size_t row_at(double t) const;  // the row at or before t, clamped to the file

  std::shared_ptr<const PuppetFile> file_;
};

}  // namespace blaberus::puppet
