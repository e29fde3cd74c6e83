#include "html/study_report_html.h"

#include "common/atomic_file.h"
#include "html/replay_script.h"
#include "html/report_page.h"

namespace blaberus::html {

bool write_study_report_html(const std::filesystem::path& study, const std::string& markdown,
                             const std::vector<StudyVariantPage>& variants) {
  PageParts page;
  page.markdown = markdown;
  page.study = true;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : variants) list.push_back({{"name", v.name}, {"label", v.label}, {"href", v.href}, {"replay", true}});
  page.data = {{"kind", "study"}, {"variants", std::move(list)}, {"shown", 4}};
  page.script_present = copy_replay_script(study);
  write_file_atomic(study / "report.html", report_page(page));
  return page.script_present;
}

}  // namespace blaberus::html
