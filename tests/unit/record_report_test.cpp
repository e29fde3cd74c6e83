#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "record/report.h"

using namespace blaberus::record;

TEST(RecordReport, MetricsJsonKeepsOrderUnitsAndSeedWhereGiven) {
  const auto j = metrics_json({{"speed", 0.31, "m/s", "0.3 (Fig. 4.2)"},
                               {"cot", std::numeric_limits<double>::quiet_NaN(), "1", ""}});
  EXPECT_EQ(j.dump(), R"js({"speed":{"value":0.31,"unit":"m/s","seed":"0.3 (Fig. 4.2)"},"cot":{"value":null,"unit":"1"}})js");
  EXPECT_THROW(metrics_json({{"a", 1, "", ""}, {"a", 2, "", ""}}), std::invalid_argument);
  EXPECT_THROW(metrics_json({{"", 1, "", ""}}), std::invalid_argument);
}

TEST(RecordReport, TableWithoutSeedColumnWhenNoMetricHasOne) {
  Report r;
  r.title = "Tripod gait";
  r.summary = "Flat ground, 10 s.";
  r.metrics = {{"speed", 0.3125, "m/s", ""}, {"max pressure", 620528.0, "Pa", ""}};
  EXPECT_EQ(render_report(r),
            "# Tripod gait\n\n"
            "Flat ground, 10 s.\n\n"
            "| Metric | Value | Unit |\n|:--|--:|:--|\n"
            "| speed | 0.3125 | m/s |\n"
            "| max pressure | 620528 | Pa |\n\n");
}

TEST(RecordReport, SeedColumnEscapedCellsAndFigures) {
  Report r;
  r.title = "Cruse | compare";
  r.metrics = {{"speed", 0.31, "m/s", "0.3"}, {"stance|swing", 0.5, "1", ""},
               {"cot", std::numeric_limits<double>::quiet_NaN(), "1", ""}};
  r.figures = {"figures/leg RF q.png", "snapshots/pose.png"};
  EXPECT_EQ(render_report(r),
            "# Cruse \\| compare\n\n"
            "| Metric | Value | Unit | Seed |\n|:--|--:|:--|:--|\n"
            "| speed | 0.31 | m/s | 0.3 |\n"
            "| stance\\|swing | 0.5 | 1 |  |\n"
            "| cot | n/a | 1 |  |\n\n"
            "## Figures\n\n"
            "![leg RF q](<figures/leg RF q.png>)\n\n"
            "![pose](snapshots/pose.png)\n\n");
}

TEST(RecordReport, AbsoluteFigurePathIsRefused) {
  Report r;
  r.figures = {"/tmp/q.png"};
  EXPECT_THROW(render_report(r), std::invalid_argument);
}

TEST(RecordReport, FactsWhyNotesAndTables) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Report r;
  r.title = "Gait";
  r.facts = {{"gait", "tripod"}, {"commanded speed", "7.5 in/s"}};
  r.metrics = {{"RF period", nan, "s", "", "fewer than two lift-offs"},
               {"RM period", nan, "s", "", "fewer than two lift-offs"},
               {"settle time", nan, "s", "", "did not settle"},
               {"cot", nan, "1", ""}};
  r.tables = {{"Errors [deg]", {"joint", "RF", "RR"}, {{"gamma", "1.00 / 2.00", "-"}}, "a note"}};
  EXPECT_EQ(render_report(r),
            "# Gait\n\n"
            "## Run\n\n- gait: tripod\n- commanded speed: 7.5 in/s\n\n"
            "| Metric | Value | Unit |\n|:--|--:|:--|\n"
            "| RF period | n/a [1] | s |\n"
            "| RM period | n/a [1] | s |\n"
            "| settle time | n/a [2] | s |\n"
            "| cot | n/a | 1 |\n\n"
            "[1] n/a: fewer than two lift-offs\n"
            "[2] n/a: did not settle\n\n"
            "### Errors [deg]\n\n| joint | RF | RR |\n|:--|--:|--:|\n| gamma | 1.00 / 2.00 | - |\n\na note\n\n");
  EXPECT_EQ(metrics_json(r.metrics).dump().find(R"("RF period":{"value":null,"unit":"s","why":"fewer than two lift-offs"})") != std::string::npos, true);
  r.tables[0].rows[0].pop_back();
  EXPECT_THROW(render_report(r), std::invalid_argument);
}
