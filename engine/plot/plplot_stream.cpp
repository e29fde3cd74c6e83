#include "plot/plplot_stream.h"

#include <plstream.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

#include "common/errors.h"

namespace blaberus::plot::detail {
namespace {

// PLplot is one process-wide state machine; every call into it happens under this lock.
std::mutex g_plplot_mutex;
thread_local bool t_rendering = false;  // to refuse re-entry instead of self-deadlocking
// Streams abandoned after a PLplot exit (see below); PLplot has 100 stream slots. They are
// kept here, never destroyed, so the retention is deliberate and visible (not a leak).
int g_abandoned_streams = 0;
std::vector<plstream*>& abandoned_streams() {
  static auto* v = new std::vector<plstream*>();  // never destroyed: ending them is unsafe
  return *v;
}
constexpr int kMaxAbandoned = 50;

// Thrown by the exit handler. PLplot calls exit() once its exit handler returns, so the
// handler must not return: the exception unwinds through PLplot's C frames (built with
// unwind tables, as Debian's amd64/arm64 toolchains do by default) back to us.
struct PlplotExit {
  std::string message;
};

int throw_on_exit(const char* message) { throw PlplotExit{message ? message : "(no message)"}; }

// The C++ binding calls plend() -- unloading every driver and dropping the library's
// global state -- whenever its last plstream is destroyed. Reloading the cairo driver
// (pango, fontconfig) for every figure is slow and not something those libraries promise
// to survive, so one never-initialised stream is kept alive for the whole process.
plstream& anchor_stream() {
  static plstream* anchor = new plstream();  // deliberately never destroyed
  return *anchor;
}

// Installs the throwing exit handler for the duration of one locked render.
struct ExitHandlerScope {
  ExitHandlerScope() { anchor_stream().sexit(&throw_on_exit); }
  ~ExitHandlerScope() { anchor_stream().sexit(nullptr); }
  ExitHandlerScope(const ExitHandlerScope&) = delete;
  ExitHandlerScope& operator=(const ExitHandlerScope&) = delete;
};

bool device_listed(const std::string& device) {
  // plgFileDevs fills caller-owned arrays and warns if they are too small; 256 is far
  // more than the ~20 file devices PLplot has.
  std::vector<const char*> menu(256), names(256);
  const char** menu_p = menu.data();
  const char** names_p = names.data();
  int n = static_cast<int>(names.size());
  anchor_stream().gFileDevs(&menu_p, &names_p, &n);
  for (int i = 0; i < n && names[static_cast<std::size_t>(i)]; ++i)
    if (device == names[static_cast<std::size_t>(i)]) return true;
  return false;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

}  // namespace

const char* device_name(FileKind kind) {
  switch (kind) {
    case FileKind::png: return "pngcairo";
    case FileKind::svg: return "svgcairo";
    case FileKind::pdf: return "pdfcairo";
  }
  return "?";
}

const char* extension(FileKind kind) {
  switch (kind) {
    case FileKind::png: return "png";
    case FileKind::svg: return "svg";
    case FileKind::pdf: return "pdf";
  }
  return "?";
}

bool looks_complete(FileKind kind, const std::string& b) {
  auto tail_has = [&](std::string_view marker, std::size_t window) {
    const std::size_t from = b.size() > window ? b.size() - window : 0;
    return b.find(marker, from) != std::string::npos;
  };
  switch (kind) {
    case FileKind::png: {
      static constexpr std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', 13, 10, 26, 10};
      static constexpr std::array<unsigned char, 12> iend = {0,   0,   0,    0,    'I',  'E',
                                                             'N', 'D', 0xAE, 0x42, 0x60, 0x82};
      return b.size() >= 8 + 25 + 12 && std::memcmp(b.data(), sig.data(), sig.size()) == 0 &&
             b.compare(12, 4, "IHDR") == 0 &&
             std::memcmp(b.data() + b.size() - 12, iend.data(), iend.size()) == 0;
    }
    case FileKind::svg:
      return (b.rfind("<?xml", 0) == 0 || b.rfind("<svg", 0) == 0) && tail_has("</svg>", 64);
    case FileKind::pdf: return b.rfind("%PDF-", 0) == 0 && tail_has("%%EOF", 64);
  }
  return false;
}

void require_device(const std::string& device) {
  // Listing devices loads PLplot's driver table, which can itself hit plexit.
  std::lock_guard lock(g_plplot_mutex);
  ExitHandlerScope handler;
  bool found = false;
  try {
    found = device_listed(device);
  } catch (const PlplotExit& e) {
    throw RunError("PLplot failed while listing devices: " + e.message);
  }
  if (!found) throw RunError("PLplot device " + device + " not found; install plplot-driver-cairo");
}

void render_to_file(FileKind kind, const std::filesystem::path& path, int width_px, int height_px,
                    const std::function<void(plstream&)>& setup,
                    const std::function<void(plstream&)>& draw,
                    const std::function<void(const std::filesystem::path&)>& finish) {
  if (t_rendering) throw RunError("render_to_file called while already rendering a figure");
  const char* device = device_name(kind);
  // Without a listed device, plinit would ask on stdin which one to use.
  require_device(device);

  std::lock_guard lock(g_plplot_mutex);
  t_rendering = true;
  struct Reset {
    ~Reset() { t_rendering = false; }
  } reset;
  if (g_abandoned_streams >= kMaxAbandoned)
    throw RunError("PLplot is unusable after " + std::to_string(g_abandoned_streams) +
                   " earlier fatal errors in this process");
  ExitHandlerScope handler;

  const std::filesystem::path partial = path.string() + ".partial";
  // We open the file and hand PLplot the FILE*: PLplot's own opening would retry, prompt
  // on stdin when it fails, and rewrite names containing "%n" or equal to "-".
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (!file) throw RunError("cannot write " + partial.string() + ": " + std::strerror(errno));

  // PLplot's non-fatal errors (plabort) land here instead of on stderr.
  PLINT abort_code = 0;
  std::array<char, 4096> abort_msg{};  // plabort messages are short; PLplot sprintf()s them

  // Closes the file PLplot was given but will not close itself: it does so only when
  // ending a stream that got past plinit.
  auto close_held_file = [](plstream& pl) {
    std::FILE* held = nullptr;
    pl.gfile(&held);
    if (held) std::fclose(held);
    pl.sfile(nullptr);
  };
  std::unique_ptr<plstream> s;
  bool initialised = false;
  try {
    s = std::make_unique<plstream>();  // plmkstrm: a new stream, nothing shared with others
    s->sError(&abort_code, abort_msg.data());
    s->sdev(device);
    s->sfile(file);  // PLplot closes it when the stream ends
    file = nullptr;
    s->spage(0.0, 0.0, width_px, height_px, 0, 0);
    s->spause(false);
    setup(*s);
    s->init();
    initialised = true;
    draw(*s);
    s.reset();  // plend1: the page is written and the file closed
  } catch (const PlplotExit& e) {
    // PLplot's state for this stream is unknown after an exit: ending it could hit plexit
    // again inside a destructor (std::terminate), so it is abandoned instead.
    if (file) std::fclose(file);
    if (s) close_held_file(*s);  // a plain getter: safe even on a broken stream
    abandoned_streams().push_back(s.release());
    ++g_abandoned_streams;
    remove_quietly(partial);
    throw RunError("PLplot error writing " + path.string() + ": " + e.message);
  } catch (...) {
    // A C++ exception from setup/draw left PLplot consistent: end the stream normally.
    if (file) std::fclose(file);
    if (s && !initialised) close_held_file(*s);
    s.reset();
    remove_quietly(partial);
    throw;
  }

  if (abort_code != 0) {
    remove_quietly(partial);
    std::string msg(abort_msg.data());  // "<what>, aborting operation\n"
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw RunError("PLplot error writing " + path.string() + ": " + msg);
  }
  if (!looks_complete(kind, read_all(partial))) {
    remove_quietly(partial);
    throw RunError("PLplot wrote an incomplete " + std::string(extension(kind)) + " for " +
                   path.string() + " (disk full?)");
  }
  try {
    if (finish) finish(partial);
  } catch (...) {
    remove_quietly(partial);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    remove_quietly(partial);
    throw RunError("cannot rename " + partial.string() + ": " + ec.message());
  }
}

}  // namespace blaberus::plot::detail
