#pragma once
// The one HTML page shape of report.html, for a run and for a study: the report's title, the
// replay section, the report itself (report.md through cmark-gfm) and the replay's data as JSON
// in a <script type="application/json"> element, then the classic <script> of
// blaberus-replay.js. Everything the page shows is in the page or beside it: it opens from
// disk with no server and no network.
#include <string>

#include <nlohmann/json.hpp>

namespace blaberus::html {

struct PageParts {
  std::string markdown;       // report.md as written; its first "# " line becomes the page title
  nlohmann::json data;        // the replay's data (html/run_report_html.h, html/study_report_html.h)
  bool study = false;         // the replay section holds a grid of the variants' frames
  std::string script = "blaberus-replay.js";  // the script's path relative to the page
  bool script_present = true;  // false: the page says how to get it (replay_script.h)
};

std::string report_page(const PageParts& parts);

// JSON inside a <script> element: '<' written as \u003c so no "</script>" can end it early.
std::string script_json(const nlohmann::json& data);

}  // namespace blaberus::html
