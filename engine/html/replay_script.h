#pragma once
// blaberus-replay.js, the one script every report.html loads: three.js and the replay page's
// code (engine/web/replay/) bundled by esbuild when engine/tools/install-web.sh runs. A page
// opened from disk may load a classic script beside it but may not import ES modules or fetch
// files (the browser treats every file:// page as its own origin), hence one bundled file,
// copied once into each run folder, or once into a study folder for all its variants.
#include <filesystem>
#include <optional>

namespace blaberus::html {

inline constexpr const char* kReplayScriptName = "blaberus-replay.js";

// $BLABERUS_REPLAY_SCRIPT if set, else engine/web/dist/blaberus-replay.js of the checkout the
// engine was built from; nullopt when that file is not there (install-web.sh not run).
std::optional<std::filesystem::path> replay_script();

// Copies the script into `dir` (atomically; an up-to-date copy is left alone). False when there
// is no script to copy.
bool copy_replay_script(const std::filesystem::path& dir);

// What a page says in place of the replay when its script is missing.
const char* missing_script_hint();

}  // namespace blaberus::html
