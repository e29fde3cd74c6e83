#include "html/replay_script.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"

#ifndef BLABERUS_WEB_DIST
#define BLABERUS_WEB_DIST ""
#endif

namespace blaberus::html {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::optional<std::filesystem::path> replay_script() {
  std::filesystem::path p;
  if (const char* env = std::getenv("BLABERUS_REPLAY_SCRIPT"); env && *env)
    p = env;
  else
    p = std::filesystem::path(BLABERUS_WEB_DIST) / kReplayScriptName;
  std::error_code ec;
  if (p.empty() || !std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  return p;
}

bool copy_replay_script(const std::filesystem::path& dir) {
  const auto src = replay_script();
  if (!src) return false;
  const auto dst = dir / kReplayScriptName;
  std::error_code ec;
  const std::string body = read_all(*src);
  if (std::filesystem::is_regular_file(dst, ec) && std::filesystem::file_size(dst, ec) == body.size() && read_all(dst) == body)
    return true;
  write_file_atomic(dst, body);
  return true;
}

const char* missing_script_hint() {
  return "The 3-D replay needs blaberus-replay.js beside this page, which engine/tools/install-web.sh builds "
         "(engine/tools/install-packages.sh runs it); `blaberus export html RUN` writes the page again.";
}

}  // namespace blaberus::html
