#pragma once
// Markdown to HTML with cmark-gfm (Debian's libcmark-gfm-dev, GitHub's CommonMark with the
// table extension), so report.html shows exactly what report.md says. Raw HTML in the input is
// not passed through (cmark's safe default): the page's markup is the engine's alone.
#include <string>

namespace blaberus::html {

std::string markdown_to_html(const std::string& markdown);

}  // namespace blaberus::html
