// report.html: report.md's content through cmark-gfm, the page's data JSON safe inside a
// <script> element, and a run's page holding the run's animated glTF (decoded back from the
// page) at output.replay_rate with the chosen signals in plot units, checked against the run's
// own signals.csv. The browser side (the replay drawn, seeking, no console error) is the
// cli.report_html test in headless chromium.
#include <sodium.h>
#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "html/markdown_html.h"
#include "html/report_page.h"
#include "html/run_report_html.h"
#include "record/signal_table.h"
#include "test_support.h"

namespace blaberus {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON of the page's <script type="application/json" id="blaberus-replay-data"> element.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"blaberus-replay-data\">";
  const auto a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

std::string unbase64(const std::string& text) {
  std::string out(text.size(), '\0');
  std::size_t n = 0;
  EXPECT_EQ(sodium_base642bin(reinterpret_cast<unsigned char*>(out.data()), out.size(), text.data(), text.size(), nullptr, &n, nullptr,
                              sodium_base64_VARIANT_ORIGINAL),
            0);
  out.resize(n);
  return out;
}

TEST(ReportHtml, MarkdownTablesBecomeHtmlTablesAndRawHtmlIsDropped) {
  const std::string html = html::markdown_to_html("| Metric | Value |\n|:--|--:|\n| speed `v` | 3.5 |\n\n<script>alert(1)</script>\n\n![q](figures/q.png)\n");
  EXPECT_NE(html.find("<table>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td align=\"left\">speed <code>v</code></td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td align=\"right\">3.5</td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<script>"), std::string::npos) << html;
  EXPECT_NE(html.find("<img src=\"figures/q.png\" alt=\"q\""), std::string::npos) << html;
}

TEST(ReportHtml, DataJsonCannotCloseItsScriptElement) {
  const nlohmann::json data = {{"note", "a </script><script>alert(1)</script> b"}, {"x", 1.5}};
  const std::string text = html::script_json(data);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), data);
}

TEST(ReportHtml, PageTakesItsTitleFromTheReportAndLoadsTheScriptBesideIt) {
  html::PageParts p;
  p.markdown = "# Walking: <tripod> & co\n\nA summary.\n";
  p.data = {{"kind", "run"}};
  p.script = "../../blaberus-replay.js";
  const std::string page = html::report_page(p);
  EXPECT_NE(page.find("<title>Walking: &lt;tripod&gt; &amp; co</title>"), std::string::npos);
  EXPECT_NE(page.find("<p>A summary.</p>"), std::string::npos);
  EXPECT_NE(page.find("<script src=\"../../blaberus-replay.js\"></script>"), std::string::npos);
  EXPECT_EQ(page_data(page), p.data);
  EXPECT_EQ(page.find("<h1>Walking"), page.rfind("<h1>Walking")) << "the title is shown once";
}

class RunReportHtml : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_GE(sodium_init(), 0);
    dir_ = test::fresh_temp_dir("report-html");
    const auto r = test::run_cli("run scenarios/ground_walking_tripod.yaml --out '" + (dir_ / "walk").string() +
                                 "' --set walking.duration=1.5s --set walking.settle=0.5s --set render=null --set output.replay_rate=20Hz "
                                 "--set 'output.replay_signals=[body.pitch, joint.LM.beta.q, no.such.signal]' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    output_ = r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static inline std::filesystem::path dir_;
  static inline std::string output_;
};

TEST_F(RunReportHtml, ThePageHoldsTheReportTheRunsGlbAtTheReplayRateAndThePlottedSignals) {
  const auto run = dir_ / "walk";
  const std::string page = read(run / "report.html");
  // report.md's content: its title and its metric rows.
  const std::string md = read(run / "report.md");
  ASSERT_EQ(md.rfind("# ", 0), 0u);
  EXPECT_NE(page.find("<h1>" + md.substr(2, md.find('\n') - 2) + "</h1>"), std::string::npos);
  EXPECT_NE(page.find("<td align=\"left\">forward velocity</td>"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(run / "blaberus-replay.js") == std::filesystem::exists(BLABERUS_SOURCE_DIR "/engine/web/dist/blaberus-replay.js"));

  const auto data = page_data(page);
  ASSERT_EQ(data["kind"], "run");
  ASSERT_TRUE(data["glb"].is_string()) << data.dump().substr(0, 400);
  const std::string glb = unbase64(data["glb"].get<std::string>());
  tinygltf::TinyGLTF loader;
  tinygltf::Model doc;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&doc, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
  ASSERT_EQ(doc.animations.size(), 1u);
  const auto& input = doc.accessors[static_cast<std::size_t>(doc.animations[0].samplers[0].input)];
  // 1.5 s at 20 Hz: the window's two ends and the rows at least 50 ms apart between them.
  EXPECT_GE(input.count, 30u);
  EXPECT_LE(input.count, 32u);
  EXPECT_NEAR(input.maxValues.at(0), data["end"].get<double>() - data["start"].get<double>(), 1e-6);
  bool ground = false, feet = false;
  for (const auto& n : doc.nodes) {
    ground = ground || n.name == "ground";
    feet = feet || n.name == "foot_paths";
  }
  EXPECT_TRUE(ground);
  EXPECT_TRUE(feet);

  // The scenario's signals, the unknown one left out and said so (in the page and on stderr).
  const auto& sig = data["signals"];
  ASSERT_EQ(sig.size(), 2u);
  EXPECT_EQ(sig[0]["name"], "body.pitch");
  EXPECT_EQ(sig[0]["unit"], "deg");
  EXPECT_EQ(sig[1]["name"], "joint.LM.beta.q");
  ASSERT_TRUE(data["notes"].is_array());
  EXPECT_NE(data["notes"][0].get<std::string>().find("no.such.signal"), std::string::npos);
  EXPECT_NE(output_.find("no.such.signal"), std::string::npos) << output_;
  const auto table = record::SignalTable::read(run);
  const auto s = table.series(table.column("joint.LM.beta.q"));
  ASSERT_EQ(sig[1]["t"].size(), s.time.size());
  for (std::size_t i = 0; i < s.time.size(); i += 17) {
    EXPECT_NEAR(sig[1]["t"][i].get<double>(), s.time[i], 1e-9);
    EXPECT_NEAR(sig[1]["v"][i].get<double>(), s.value[i] * 180 / std::numbers::pi, 1e-9);
  }
}

TEST_F(RunReportHtml, ByDefaultTheBodyHeightIsPlottedUnlessTheBodyIsHeld) {
  const auto run = dir_ / "air";
  const auto r = test::run_cli("run scenarios/air_walking_tripod.yaml --out '" + run.string() +
                               "' --set walking.duration=1s --set walking.settle=0.5s --set render=null --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto data = page_data(read(run / "report.html"));
  ASSERT_EQ(data["signals"].size(), 2u);
  EXPECT_EQ(data["signals"][0]["name"], "joint.RF.beta.q");  // air walking holds the body: its height is flat
  EXPECT_EQ(data["signals"][1]["name"], "joint.RF.ft.q");
  EXPECT_EQ(data["signals"][1]["unit"], "deg");
}

TEST_F(RunReportHtml, ARunWithoutJointAnglesGetsThePageWithoutAReplayAndSaysWhy) {
  const auto run = dir_ / "workspace";
  const auto r = test::run_cli("run scenarios/workspace_front.yaml --out '" + run.string() + "' --set workspace.samples_per_joint=3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto data = page_data(read(run / "report.html"));
  EXPECT_FALSE(data.contains("glb"));
  EXPECT_NE(data.value("why", "").find("no replay"), std::string::npos) << data.dump();
}

TEST_F(RunReportHtml, HtmlReportFalseWritesNoPage) {
  const auto run = dir_ / "no_html";
  const auto r = test::run_cli("run scenarios/workspace_front.yaml --out '" + run.string() +
                               "' --set workspace.samples_per_joint=3 --set output.html_report=false --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(run / "report.md"));
  EXPECT_FALSE(std::filesystem::exists(run / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(run / "blaberus-replay.js"));
}

}  // namespace
}  // namespace blaberus
