#include "puppet/puppet_playback.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::puppet {

PuppetPlayback::PuppetPlayback(std::shared_ptr<const PuppetFile> file) : file_(std::move(file)) {
  if (!file_ || file_->rows() < 2 || !(file_->rate > 0)) throw InputError("a puppet playback needs a file of at least two rows at a positive rate");
}

std::size_t PuppetPlayback::row_at(double t) const {
  const double x = t * file_->rate;
  if (!(x > 0)) return 0;
  // A tick that lands on a row within rounding is that row, not the one before.
  const auto r = static_cast<std::size_t>(std::floor(x + 1e-9));
  return std::min(r, file_->rows() - 1);
}

void PuppetPlayback::targets(double t, std::span<double> q) const {
  const PuppetFile& f = *file_;
  const std::size_t r = row_at(t);
  const auto a = f.row(r);
  if (r + 1 >= f.rows()) {
    std::copy(a.begin(), a.end(), q.begin());
    return;
  }
  const auto b = f.row(r + 1);
  const double u = std::clamp(t * f.rate - static_cast<double>(r), 0.0, 1.0);
  for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + u * (b[j] - a[j]);
}

bool PuppetPlayback::stance(double t, std::size_t leg) const { return file_->row_stance(row_at(t), leg); }

}  // namespace blaberus::puppet
