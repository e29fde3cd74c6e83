#include "ik/network_cache.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "common/errors.h"
#include "common/hash.h"
#include "common/version.h"

namespace blaberus::ik {
namespace {

// flock on a lock file beside the entry: released by the kernel if the holder dies, so a killed
// worker never leaves the key locked.
class FileLock {
 public:
  explicit FileLock(const std::filesystem::path& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw RunError(fmt::format("cannot open the IK cache lock '{}': {}", path.string(), std::strerror(errno)));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd_);
      throw RunError(fmt::format("cannot lock '{}': {}", path.string(), std::strerror(e)));
    }
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

void add_vector(Fnv1a64& h, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) h.add(v(i));
}

}  // namespace

std::string cache_key(const model::LegModel& leg, const LegTrainingSettings& s) {
  Fnv1a64 h;
  h.add(static_cast<double>(kCacheRevision));
  h.add(model::leg_fingerprint(leg));
  add_vector(h, s.box.min);
  add_vector(h, s.box.max);
  h.add(s.box.spacing);
  for (double k : s.mmp.stiffness) h.add(k);
  h.add(static_cast<double>(s.mmp.steps));
  h.add(s.mmp.tolerance);
  h.add(static_cast<double>(s.mmp.max_newton));
  h.add(s.mmp.singular_ratio);
  const auto& t = s.training;
  for (double v : {static_cast<double>(t.hidden), static_cast<double>(t.seed), t.validation_fraction, static_cast<double>(t.max_iterations),
                   static_cast<double>(t.max_validation_fails), static_cast<double>(t.restarts), s.rom_margin})
    h.add(v);
  return h.hex();
}

std::filesystem::path default_cache_folder() {
  if (const char* e = std::getenv("BLABERUS_IK_CACHE"); e && *e) return e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "blaberus" / "ik";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "blaberus" / "ik";
  return std::filesystem::temp_directory_path() / "blaberus-ik-cache";
}

CachedNetwork cached_network(const std::filesystem::path& folder, const model::LegModel& leg, const std::string& rom_set,
                             const LegTrainingSettings& s, const std::function<void(const std::string&)>& on_training) {
  CachedNetwork c;
  c.key = cache_key(leg, s);
  c.file = folder / fmt::format("{}-{}.json", leg.type, c.key);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw RunError(fmt::format("cannot create the IK cache folder '{}': {}", folder.string(), ec.message()));
  const FileLock lock(folder / fmt::format("{}-{}.lock", leg.type, c.key));
  if (std::filesystem::is_regular_file(c.file, ec)) {
    c.weights = load_weights(c.file);
    const std::string held = c.weights.training.value("cache_key", "");
    if (held != c.key || c.weights.leg_type != leg.type || !same_joints(c.weights, leg))
      throw InputError(SourceLoc{c.file.string(), 0, 0}, "/training/cache_key",
                       fmt::format("cache entry holds key '{}' for a {} leg, not {} for a {} leg", held, c.weights.leg_type, c.key, leg.type),
                       "delete the file; the next run trains it again");
    return c;
  }
  if (on_training) on_training(c.key);
  const LegTraining t = train_leg(leg, s);
  c.weights = weights_of(leg, rom_set, s, t);
  c.weights.leg_fingerprint = model::leg_fingerprint(leg);
  c.weights.rom_set.reset();  // the key holds the ROM's values; a set of another name with the same values shares it
  c.weights.training["cache_key"] = c.key;
  c.weights.training["rom_set"] = rom_set;
  c.weights.source = fmt::format("trained for this leg geometry by blaberus {} ({}) on first use, IK network cache", kEngineVersion, kGitHash);
  save_weights(c.weights, c.file);  // atomic: another worker sees the whole file or none
  c.trained_now = true;
  return c;
}

}  // namespace blaberus::ik
