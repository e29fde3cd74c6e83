#pragma once
// Text for an XML or HTML element or a double-quoted attribute: & < > " escaped. One helper for
// the URDF export, the SVG figures' titles and report.html.
#include <string>
#include <string_view>

namespace blaberus {

std::string xml_escape(std::string_view text);

}  // namespace blaberus
