#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/errors.h"
#include "record/signal_table.h"
#include "record_test_util.h"

using namespace blaberus;
using namespace blaberus::record;
using blaberus::record::testing::spit;
using blaberus::record::testing::TempDir;

namespace {

const char* kCsv =
    "time [s],leg.RF.alpha.q [rad],leg.RF.beta.q [rad],leg.RF.alpha.p [Pa],body.z [m]\n"
    "0,0.1,0.2,100000,0.3\n"
    "0.001,0.11,0.21,,0.31\n"
    "0.002,0.12,0.22,100500,0.32\n";

// The InputError message of reading `text` as a CSV file named `name`.
std::string csv_error(const TempDir& dir, const std::string& name, const std::string& text) {
  spit(dir / name, text);
  try {
    SignalTable::read_csv(dir / name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

}  // namespace

TEST(RecordSignalTable, ParsesHeaderUnitsValuesAndEmptyCells) {
  TempDir dir;
  spit(dir / "signals.csv", kCsv);
  const auto t = SignalTable::read_csv(dir / "signals.csv");
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.time(), (std::vector<double>{0, 0.001, 0.002}));
  ASSERT_EQ(t.columns().size(), 4u);
  EXPECT_EQ(t.columns()[0].name, "leg.RF.alpha.q");
  EXPECT_EQ(t.columns()[0].unit, "rad");
  const auto& p = t.column("leg.RF.alpha.p");
  EXPECT_EQ(p.unit, "Pa");
  EXPECT_EQ(p.present, (std::vector<bool>{true, false, true}));
  EXPECT_TRUE(std::isnan(p.values[1]));
  EXPECT_EQ(p.values[2], 100500);
  const auto s = t.series(p);
  EXPECT_EQ(s.time, (std::vector<double>{0, 0.002}));
  EXPECT_EQ(s.value, (std::vector<double>{100000, 100500}));
}

TEST(RecordSignalTable, SelectsColumnsByGlobInFileOrder) {
  TempDir dir;
  spit(dir / "signals.csv", kCsv);
  const auto t = SignalTable::read_csv(dir / "signals.csv");
  const auto q = t.select("leg.RF.*.q");
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0]->name, "leg.RF.alpha.q");
  EXPECT_EQ(q[1]->name, "leg.RF.beta.q");
  EXPECT_EQ(t.select("**").size(), 4u);
  EXPECT_EQ(t.select("**.alpha.*").size(), 2u);
  EXPECT_TRUE(t.match("leg.LF.**").empty());
  const std::string msg = input_error([&] { t.select("leg.LF.**"); });
  EXPECT_NE(msg.find("signals.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no signal matches"), std::string::npos) << msg;
  EXPECT_THROW(t.select("leg.R**"), InputError);
}

TEST(RecordSignalTable, UnknownColumnSuggestsTheClosestName) {
  TempDir dir;
  spit(dir / "signals.csv", kCsv);
  const auto t = SignalTable::read_csv(dir / "signals.csv");
  EXPECT_EQ(t.find("nope"), nullptr);
  const std::string msg = input_error([&] { t.column("body.zz"); });
  EXPECT_NE(msg.find("did you mean 'body.z'"), std::string::npos) << msg;
}

TEST(RecordSignalTable, MalformedCsvNamesFileLineAndColumn) {
  TempDir dir;
  std::string m = csv_error(dir, "a.csv", "t,x [m]\n0,1\n");
  EXPECT_NE(m.find("a.csv:1:1"), std::string::npos) << m;
  EXPECT_NE(m.find("time [s]"), std::string::npos) << m;

  m = csv_error(dir, "b.csv", "time [s],x\n");
  EXPECT_NE(m.find("b.csv:1:10"), std::string::npos) << m;
  EXPECT_NE(m.find("name [unit]"), std::string::npos) << m;

  m = csv_error(dir, "c.csv", "time [s],x [m]\n0,1\n0.1,2,3\n");
  EXPECT_NE(m.find("c.csv:3:1"), std::string::npos) << m;
  EXPECT_NE(m.find("3 cells"), std::string::npos) << m;

  m = csv_error(dir, "d.csv", "time [s],x [m]\n0,abc\n");
  EXPECT_NE(m.find("d.csv:2:3"), std::string::npos) << m;
  EXPECT_NE(m.find("'abc' of signal 'x'"), std::string::npos) << m;

  m = csv_error(dir, "e.csv", "time [s],x [m]\n0.2,1\n0.1,2\n");
  EXPECT_NE(m.find("e.csv:3:1"), std::string::npos) << m;
  EXPECT_NE(m.find("does not increase"), std::string::npos) << m;

  m = csv_error(dir, "f.csv", "");
  EXPECT_NE(m.find("f.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("empty"), std::string::npos) << m;

  m = csv_error(dir, "g.csv", "time [s],x [m],x [m]\n");
  EXPECT_NE(m.find("appears twice"), std::string::npos) << m;

  m = csv_error(dir, "h.csv", "time [s],x [m]\n0,1\n\n0.1,2\n");
  EXPECT_NE(m.find("h.csv:3:1"), std::string::npos) << m;

  m = csv_error(dir, "i.csv", "time [s],x..y [m]\n");
  EXPECT_NE(m.find("i.csv:1:10"), std::string::npos) << m;

  m = input_error([&] { SignalTable::read_csv(dir / "missing.csv"); });
  EXPECT_NE(m.find("missing.csv"), std::string::npos) << m;
}

TEST(RecordSignalTable, ToleratesCrlfAndTrailingBlankLines) {
  TempDir dir;
  spit(dir / "s.csv", "time [s],x [m]\r\n0,1\r\n0.5,2\r\n\r\n");
  const auto t = SignalTable::read_csv(dir / "s.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("x").unit, "m");
  EXPECT_EQ(t.column("x").values[1], 2);
}

TEST(RecordSignalTable, PartialFileDropsItsCutOffLastLineOnly) {
  TempDir dir;
  const std::string text = "time [s],x [m]\n0,1\n0.5,2\n1,3";  // the writer died mid-row
  spit(dir / "signals.csv.partial", text);
  EXPECT_EQ(SignalTable::read(dir / "signals.csv.partial").rows(), 2u);
  spit(dir / "whole.csv", text);  // a finished file has no excuse: its last row counts
  EXPECT_EQ(SignalTable::read_csv(dir / "whole.csv").rows(), 3u);
}

TEST(RecordSignalTable, ReadsARunFolderAndPointsAtAnUnfinishedRun) {
  TempDir dir;
  spit(dir / "signals.csv.partial", kCsv);
  const std::string msg = input_error([&] { SignalTable::read(dir.path()); });
  EXPECT_NE(msg.find("did not finish"), std::string::npos) << msg;
  spit(dir / "signals.csv", kCsv);
  EXPECT_EQ(SignalTable::read(dir.path()).rows(), 3u);
  EXPECT_THROW(SignalTable::read(dir / "notes.txt"), InputError);
}
