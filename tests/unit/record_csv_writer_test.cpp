#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "record/csv_writer.h"
#include "record/hdf5_writer.h"
#include "record/signal_files.h"
#include "record/signal_registry.h"
#include "record/signal_table.h"
#include "record/writer_thread.h"
#include "record_test_util.h"

using namespace blaberus::record;
using blaberus::record::testing::slurp;
using blaberus::record::testing::TempDir;

TEST(RecordCsvWriter, HeaderNamesEverySignalWithItsUnit) {
  TempDir dir;
  CsvWriter w(dir / "signals.csv");
  w.open({{"leg.RF.alpha.q", "rad", 1}, {"body.z", "m", 1}, {"leg.RF.alpha.duty", "1", 1}});
  w.close();
  EXPECT_EQ(slurp(dir / "signals.csv"), "time [s],leg.RF.alpha.q [rad],body.z [m],leg.RF.alpha.duty [1]\n");
}

TEST(RecordCsvWriter, DecimatedSignalHasEmptyCellsOnRowsItWasNotSampled) {
  TempDir dir;
  CsvWriter w(dir / "signals.csv");
  w.open({{"a", "m", 1}, {"b", "Pa", 2}});
  for (int tick = 0; tick < 4; ++tick) {
    const double v[2] = {tick + 1.0, 10.0 * (tick + 1)};
    w.write(RowView{tick, tick * 0.001, v});
  }
  w.close();
  EXPECT_EQ(slurp(dir / "signals.csv"), "time [s],a [m],b [Pa]\n0,1,10\n0.001,2,\n0.002,3,30\n0.003,4,\n");
}

TEST(RecordCsvWriter, NumbersReadBackBitForBit) {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      std::numbers::pi,
                                      -2.5e17,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      -0.0,
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::quiet_NaN()};
  TempDir dir;
  CsvWriter w(dir / "signals.csv");
  w.open({{"x", "1", 1}});
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v[1] = {values[i]};
    w.write(RowView{static_cast<std::int64_t>(i), 0.1 * static_cast<double>(i) + 1e-9, v});
  }
  w.close();
  const auto table = SignalTable::read_csv(dir / "signals.csv");
  ASSERT_EQ(table.rows(), values.size());
  const auto& x = table.column("x");
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(table.time()[i], 0.1 * static_cast<double>(i) + 1e-9);
    EXPECT_TRUE(x.present[i]);
    if (std::isnan(values[i]))
      EXPECT_TRUE(std::isnan(x.values[i]));
    else
      EXPECT_EQ(std::bit_cast<std::uint64_t>(x.values[i]), std::bit_cast<std::uint64_t>(values[i])) << values[i];
  }
}

TEST(RecordCsvWriter, WritesThePartialAndRenamesOnClose) {
  TempDir dir;
  CsvWriter w(dir / "signals.csv");
  w.open({{"a", "1", 1}});
  EXPECT_TRUE(std::filesystem::exists(dir / "signals.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir / "signals.csv"));
  w.close();
  EXPECT_FALSE(std::filesystem::exists(dir / "signals.csv.partial"));
  EXPECT_TRUE(std::filesystem::exists(dir / "signals.csv"));
}

TEST(RecordCsvWriter, DestroyedWithoutCloseKeepsEveryRowInThePartial) {
  TempDir dir;
  {
    CsvWriter w(dir / "signals.csv");
    w.open({{"a", "1", 1}});
    const double v[1] = {7};
    w.write(RowView{0, 0.0, v});
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "signals.csv"));
  EXPECT_EQ(slurp(dir / "signals.csv.partial"), "time [s],a [1]\n0,7\n");
}

// The whole path a run takes: registry -> writer thread -> CSV and HDF5 -> readers.
TEST(RecordCsvWriter, RegistryRunGivesTheSameTableInCsvAndHdf5) {
  TempDir dir;
  SignalRegistry reg;
  const SignalId q = reg.add("leg.RF.alpha.q", "rad");
  const SignalId p = reg.add("leg.RF.alpha.p", "Pa", 5);
  const SignalId z = reg.add("body.z", "m", 2);
  std::vector<std::unique_ptr<RowWriter>> sinks;
  sinks.push_back(std::make_unique<CsvWriter>(dir / "signals.csv"));
  sinks.push_back(std::make_unique<Hdf5Writer>(dir / "signals.h5", 16));
  auto& wt = reg.attach(std::make_unique<WriterThread>(std::move(sinks), 8));
  reg.freeze();
  for (int tick = 0; tick < 200; ++tick) {
    reg.set(q, std::sin(tick * 0.01));
    reg.set(p, 1e5 + tick);
    reg.set(z, 0.1 * tick);
    reg.sample(tick, tick * 0.001);
  }
  reg.close();
  EXPECT_EQ(wt.stats().rows_written, 200u);

  const auto csv = SignalTable::read(dir.path());  // a run folder reads its signals.csv
  const auto h5 = SignalTable::read(dir / "signals.h5");
  ASSERT_EQ(csv.rows(), 200u);
  EXPECT_EQ(csv.time(), h5.time());
  ASSERT_EQ(csv.columns().size(), 3u);
  ASSERT_EQ(h5.columns().size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& a = csv.columns()[c];
    const auto& b = h5.columns()[c];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.unit, b.unit);
    EXPECT_EQ(a.present, b.present);
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      if (a.present[r]) {
        EXPECT_EQ(a.values[r], b.values[r]) << a.name << " row " << r;
      }
    }
  }
  const auto pressure = csv.series(csv.column("leg.RF.alpha.p"));
  ASSERT_EQ(pressure.time.size(), 40u);
  EXPECT_EQ(pressure.time[1], 5 * 0.001);
  EXPECT_EQ(pressure.value[1], 1e5 + 5);
  EXPECT_EQ(csv.column("leg.RF.alpha.q").values[17], std::sin(17 * 0.01));
}

TEST(RecordCsvWriter, AttachSignalFilesWiresTheChosenFormats) {
  TempDir dir;
  SignalRegistry reg;
  const SignalId a = reg.add("a", "m");
  auto& writer = attach_signal_files(reg, dir.path(), {.csv = true, .hdf5 = true, .queue_rows = 4});
  reg.freeze();
  for (int tick = 0; tick < 10; ++tick) {
    reg.set(a, tick);
    reg.sample(tick, tick * 0.5);
  }
  reg.close();
  EXPECT_EQ(writer.stats().rows_written, 10u);
  EXPECT_EQ(SignalTable::read(dir / "signals.csv").column("a").values[9], 9);
  EXPECT_EQ(SignalTable::read(dir / "signals.h5").column("a").values[9], 9);
  SignalRegistry none;
  EXPECT_THROW(attach_signal_files(none, dir.path(), {.csv = false, .hdf5 = false}), std::invalid_argument);
}
