#pragma once
// MP4 files from frames: ffmpeg (found on PATH) reads raw RGBA frames on its stdin and encodes
// H.264 in yuv420p (the pixel format every player takes). The file is written as
// "<file>.partial" and renamed when ffmpeg has finished; a failed or abandoned video leaves
// nothing behind. Both a `render:` block's sequences and `blaberus render RUN --video` use it.
#include <signal.h>
#include <sys/types.h>

#include <filesystem>

#include "render/image.h"

namespace blaberus::render {

// The ffmpeg executable on PATH, or empty.
std::filesystem::path find_ffmpeg();

class VideoEncoder {
 public:
  // Starts ffmpeg for frames of width x height at `fps` frames per second. RunError when
  // ffmpeg is not on PATH or cannot be started. An odd width or height is cut to even (yuv420p).
  VideoEncoder(std::filesystem::path file, int width, int height, double fps);
  ~VideoEncoder();  // without finish(): stops ffmpeg and removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, of the size given to the constructor. RunError when ffmpeg has stopped.
  void add(const Image& frame);
  // Ends the stream, waits for ffmpeg and renames the partial file into place. RunError
  // (and no file) when ffmpeg failed.
  void finish();

  std::size_t frames() const { return frames_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  void abandon();
  int wait_ffmpeg();

  std::filesystem::path file_, partial_;
  int width_, height_;
  int fd_ = -1;      // write end of ffmpeg's stdin
  pid_t pid_ = -1;
  std::size_t frames_ = 0;
  struct sigaction old_sigpipe_{};  // restored when ffmpeg is gone (SIGPIPE is ignored while it runs)
  bool sigpipe_saved_ = false;
};

}  // namespace blaberus::render
