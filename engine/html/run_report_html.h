#pragma once
// report.html of a run folder: report.md's content, and for a run that records joint angles a
// 3-D replay of the run (its animated glTF, gltf/run_export.h, at the scenario's
// output.replay_rate, with the ground and the foot paths) and plots of output.replay_signals
// whose cursor follows the replay. The page embeds all its data and loads one script beside it
// (html/replay_script.h), so it opens from disk, moves with the run folder and needs no server.
#include <filesystem>
#include <string>
#include <vector>

namespace blaberus::html {

struct RunPageOptions {
  // The page loads the script from here, relative to the run folder, and nothing is copied (a
  // study's variants share the study folder's copy); empty: a copy in the run folder.
  std::string shared_script;
};

struct RunPageSummary {
  bool replay = false;             // the page has a 3-D replay
  std::string why_no_replay;       // when it has none
  std::vector<std::string> notes;  // e.g. a replay signal the run did not record
  std::size_t bytes = 0;
  bool script_present = true;
};

// Writes run/report.html (atomically) from run/report.md, run/manifest.json and the run's
// signals. InputError when report.md is missing; a run without joint angles or with a scenario
// that no longer loads gets a page without the replay that says why.
RunPageSummary write_run_report_html(const std::filesystem::path& run, const RunPageOptions& options = {});

}  // namespace blaberus::html
