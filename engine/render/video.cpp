#include "render/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/text.h"

extern char** environ;

namespace blaberus::render {

std::filesystem::path find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  for (const auto& dir : split(path, ':')) {
    if (dir.empty()) continue;
    const auto f = std::filesystem::path(dir) / "ffmpeg";
    std::error_code ec;
    if (std::filesystem::is_regular_file(f, ec) && ::access(f.c_str(), X_OK) == 0) return f;
  }
  return {};
}

VideoEncoder::VideoEncoder(std::filesystem::path file, int width, int height, double fps)
    : file_(std::move(file)), partial_(file_.string() + ".partial"), width_(width), height_(height) {
  const auto ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    throw RunError("ffmpeg is not on PATH, so no video can be made (Debian: apt-get install ffmpeg; "
                   "engine/tools/install-packages.sh installs it)");
  // The container is named explicitly: ffmpeg cannot tell it from a ".partial" name.
  const std::vector<std::string> args{ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",
                                      "-f", "rawvideo", "-pix_fmt", "rgba", "-video_size", fmt::format("{}x{}", width, height),
                                      "-framerate", fmt::format("{:g}", fps), "-i", "-",
                                      "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                      "-movflags", "+faststart", "-f", "mp4", partial_.string()};
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw RunError(std::string("cannot make a pipe to ffmpeg: ") + std::strerror(errno));
  // A write to an ffmpeg that has stopped must fail with EPIPE, not kill this process; ffmpeg
  // itself gets the default disposition back.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &old_sigpipe_);
  sigpipe_saved_ = true;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t def;
  sigemptyset(&def);
  sigaddset(&def, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &def);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  fd_ = fds[1];
  if (rc != 0) {
    pid_ = -1;
    abandon();
    throw RunError(fmt::format("cannot start {}: {}", ffmpeg.string(), std::strerror(rc)));
  }
}

VideoEncoder::~VideoEncoder() { abandon(); }

int VideoEncoder::wait_ffmpeg() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) return -1;
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void VideoEncoder::abandon() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait_ffmpeg();
  }
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
  if (sigpipe_saved_) sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  sigpipe_saved_ = false;
}

void VideoEncoder::add(const Image& frame) {
  if (fd_ < 0) throw RunError("video " + file_.string() + " is already finished");
  if (frame.width != width_ || frame.height != height_)
    throw RunError(fmt::format("video frame of {} x {} pixels in a {} x {} video", frame.width, frame.height, width_, height_));
  const auto* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      const int code = wait_ffmpeg();
      abandon();
      throw RunError(fmt::format("ffmpeg stopped (exit {}) while {} was being written: {}", code, file_.string(), std::strerror(err)));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (fd_ < 0) throw RunError("video " + file_.string() + " is already finished");
  ::close(fd_);
  fd_ = -1;
  const int code = wait_ffmpeg();
  std::error_code ec;
  if (code != 0 || std::filesystem::file_size(partial_, ec) == 0 || ec) {
    abandon();
    throw RunError(fmt::format("ffmpeg failed (exit {}) making {}", code, file_.string()));
  }
  std::filesystem::rename(partial_, file_, ec);
  if (ec) {
    abandon();
    throw RunError(fmt::format("cannot rename {} to {}: {}", partial_.string(), file_.string(), ec.message()));
  }
  abandon();  // restores SIGPIPE; the partial file is gone already
}

}  // namespace blaberus::render
