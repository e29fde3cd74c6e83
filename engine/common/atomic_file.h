#pragma once
// Output files are written atomically: the content goes to "<path>.partial" and is renamed
// into place only when complete, so a reader never sees half a file and a crash leaves
// an obviously unfinished ".partial" behind instead of a plausible-looking truncated file.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace blaberus {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// A stream to "<path>.partial"; commit() closes it and renames it to `path`.
// Destroyed without commit(), the partial file stays (so an interrupted run is visible).
class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path path);
  std::ofstream& stream() { return out_; }
  const std::filesystem::path& partial_path() const { return partial_; }
  void commit();

 private:
  std::filesystem::path path_, partial_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace blaberus
