#include "html/report_page.h"

#include <fmt/format.h>

#include "common/version.h"
#include "common/xml_escape.h"
#include "html/markdown_html.h"
#include "html/replay_script.h"

namespace blaberus::html {
namespace {

// Plain, print-friendly styling; the replay takes the page's width, 16:9 at most 70 % of the height.
constexpr const char* kStyle = R"(
:root { color-scheme: light; --ink: #22262c; --muted: #5b636e; --rule: #d9dde3; --accent: #1f77b4; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 system-ui, -apple-system, "Segoe UI", sans-serif; color: var(--ink); background: #fafbfc; }
main { max-width: 1180px; margin: 0 auto; padding: 16px 24px 48px; }
h1 { font-size: 1.6em; margin: 0.4em 0 0.6em; }
h2 { font-size: 1.25em; margin: 1.4em 0 0.5em; border-bottom: 1px solid var(--rule); padding-bottom: 0.2em; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
table { border-collapse: collapse; margin: 0.6em 0 1em; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid var(--rule); padding: 3px 9px; }
th { background: #f0f2f5; }
code { font: 0.92em ui-monospace, "DejaVu Sans Mono", monospace; background: #f0f2f5; padding: 0 3px; border-radius: 3px; }
img { max-width: 100%; height: auto; border: 1px solid var(--rule); background: #fff; }
.replay { margin: 0 0 1.5em; }
.replay-viewport { width: 100%; aspect-ratio: 16 / 9; max-height: 70vh; background: #eef1f5; border: 1px solid var(--rule); }
.replay-viewport canvas { display: block; }
.replay-controls { display: flex; gap: 10px; align-items: center; flex-wrap: wrap; margin: 8px 0; }
.replay-controls button { min-width: 5.5em; }
.replay-controls input[type=range] { flex: 1 1 300px; }
.replay-time { font-variant-numeric: tabular-nums; min-width: 12em; color: var(--muted); }
.replay-plots { display: grid; grid-template-columns: repeat(auto-fit, minmax(380px, 1fr)); gap: 10px; }
.signal-plot { width: 100%; height: 170px; border: 1px solid var(--rule); cursor: crosshair; display: block; }
.replay-missing { color: var(--muted); font-style: italic; }
.replay-picker { display: flex; flex-wrap: wrap; gap: 4px 14px; margin: 4px 0; }
.replay-grid { display: grid; grid-template-columns: repeat(auto-fit, minmax(360px, 1fr)); gap: 10px; }
.replay-cell { margin: 0; }
.replay-cell iframe { width: 100%; aspect-ratio: 4 / 3; border: 1px solid var(--rule); background: #eef1f5; }
.replay-cell figcaption { font-size: 0.9em; color: var(--muted); }
html.embed body { background: #eef1f5; }
html.embed main { max-width: none; padding: 0; }
html.embed header, html.embed article, html.embed .replay > h2 { display: none; }
html.embed .replay { margin: 0; }
html.embed .replay-viewport { height: 100vh; max-height: none; aspect-ratio: auto; border: 0; }
)";

}  // namespace

std::string script_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + 64);
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string report_page(const PageParts& p) {
  std::string title = "Run report";
  std::string body = p.markdown;
  if (body.rfind("# ", 0) == 0) {
    const auto eol = body.find('\n');
    title = body.substr(2, eol == std::string::npos ? std::string::npos : eol - 2);
    body = eol == std::string::npos ? "" : body.substr(eol + 1);
  }
  std::string page;
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += fmt::format("<meta name=\"generator\" content=\"blaberus {} ({})\">\n", xml_escape(kEngineVersion), xml_escape(kGitHash));
  page += "<title>" + xml_escape(title) + "</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n<main>\n";
  page += "<header><h1>" + xml_escape(title) + "</h1></header>\n";
  page += "<section id=\"replay\" class=\"replay\">\n<h2>Replay</h2>\n";
  page += p.study ? "<div class=\"replay-grid\"></div>\n" : "<div class=\"replay-viewport\"></div>\n";
  // Shown until the script replaces it: what is wrong when the script is missing or fails to load.
  page += fmt::format("<p class=\"replay-missing\" id=\"replay-missing\">{}</p>\n",
                      xml_escape(p.script_present ? "The replay needs JavaScript and WebGL." : missing_script_hint()));
  page += "</section>\n<article class=\"report\">\n" + markdown_to_html(body) + "</article>\n</main>\n";
  page += "<script type=\"application/json\" id=\"blaberus-replay-data\">" + script_json(p.data) + "</script>\n";
  page += "<script src=\"" + xml_escape(p.script) + "\"></script>\n</body>\n</html>\n";
  return page;
}

}  // namespace blaberus::html
