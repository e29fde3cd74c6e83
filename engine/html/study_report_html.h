#pragma once
// report.html of a study folder: the study's report.md and its variants' replays side by side.
// Each variant's own report.html (written by its run, html/run_report_html.h) is shown in a
// frame in replay-only mode, all frames driven by one play / pause / speed / time control on
// this page; the viewer picks which variants are shown (the first four at first). One copy of
// blaberus-replay.js in the study folder serves this page and every variant's page.
#include <filesystem>
#include <string>
#include <vector>

namespace blaberus::html {

struct StudyVariantPage {
  std::string name;   // "3 (a1b2...)": what the picker and the caption call it
  std::string label;  // the swept keys' values: "gait.type=tripod, dynamics.terrain.kind=step"
  std::string href;   // the variant's report.html, relative to the study folder
};

// Writes study/report.html (atomically) and copies the script into the study folder; returns
// false when there is no script to copy (the page says how to get it).
bool write_study_report_html(const std::filesystem::path& study, const std::string& markdown,
                             const std::vector<StudyVariantPage>& variants);

// Where a variant's report.html finds the study's script, relative to the variant's folder
// (study/variants/<id>/).
inline constexpr const char* kVariantScript = "../../blaberus-replay.js";

}  // namespace blaberus::html
