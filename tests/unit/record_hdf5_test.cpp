#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>

#include "common/errors.h"
#include "record/hdf5_writer.h"
#include "record/signal_table.h"
#include "record_test_util.h"

using namespace blaberus;
using namespace blaberus::record;
using blaberus::record::testing::spit;
using blaberus::record::testing::TempDir;

namespace {

void write_run(const std::filesystem::path& file, std::size_t chunk, int rows) {
  Hdf5Writer w(file, chunk);
  w.open({{"leg.RF.alpha.q", "rad", 1}, {"leg.RF.alpha.p", "Pa", 3}, {"body.z", "m", 10}});
  for (int tick = 0; tick < rows; ++tick) {
    const double v[3] = {tick * 0.5, 1e5 + tick, -double(tick)};
    w.write(RowView{tick, tick * 0.002, v});
  }
  w.close();
}

std::string string_attribute(hid_t obj, const char* name) {
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* p = nullptr;
  H5Aread(attr, type, &p);
  std::string s = p ? p : "";
  H5free_memory(p);
  H5Tclose(type);
  H5Aclose(attr);
  return s;
}

hsize_t length(hid_t file, const char* path) {
  const hid_t ds = H5Dopen2(file, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  H5Sclose(space);
  H5Dclose(ds);
  return n;
}

}  // namespace

TEST(RecordHdf5, GroupsMirrorDotPathsWithUnitsAndOneTimePerDecimation) {
  TempDir dir;
  write_run(dir / "signals.h5", 4, 25);
  const hid_t file = H5Fopen((dir / "signals.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t ds = H5Dopen2(file, "/signals/leg/RF/alpha/q", H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  EXPECT_EQ(string_attribute(ds, "unit"), "rad");
  EXPECT_EQ(string_attribute(ds, "time"), "/time/decimation_1");
  const hid_t dcpl = H5Dget_create_plist(ds);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  H5Pclose(dcpl);
  H5Dclose(ds);
  EXPECT_EQ(length(file, "/signals/leg/RF/alpha/q"), 25u);
  EXPECT_EQ(length(file, "/signals/leg/RF/alpha/p"), 9u);  // ticks 0,3,...,24
  EXPECT_EQ(length(file, "/signals/body/z"), 3u);          // ticks 0,10,20
  EXPECT_EQ(length(file, "/time/decimation_1"), 25u);
  EXPECT_EQ(length(file, "/time/decimation_3"), 9u);
  EXPECT_EQ(length(file, "/time/decimation_10"), 3u);
  H5Fclose(file);
}

TEST(RecordHdf5, ReadsBackAcrossChunkBoundariesWithDecimationGaps) {
  TempDir dir;
  write_run(dir / "signals.h5", 7, 100);
  const auto t = SignalTable::read_hdf5(dir / "signals.h5");
  ASSERT_EQ(t.rows(), 100u);
  EXPECT_EQ(t.time()[99], 99 * 0.002);
  ASSERT_EQ(t.columns().size(), 3u);
  EXPECT_EQ(t.columns()[0].name, "leg.RF.alpha.q");  // registration order, not HDF5's alphabetical
  EXPECT_EQ(t.columns()[2].name, "body.z");
  EXPECT_EQ(t.column("body.z").unit, "m");
  const auto& p = t.column("leg.RF.alpha.p");
  EXPECT_TRUE(p.present[99]);
  EXPECT_EQ(p.values[99], 1e5 + 99);
  EXPECT_FALSE(p.present[98]);
  EXPECT_TRUE(std::isnan(p.values[98]));
  EXPECT_EQ(t.series(t.column("body.z")).value, (std::vector<double>{0, -10, -20, -30, -40, -50, -60, -70, -80, -90}));
}

TEST(RecordHdf5, PartialUntilCloseAndLeftPartialWithoutClose) {
  TempDir dir;
  {
    Hdf5Writer w(dir / "a.h5");
    w.open({{"x", "1", 1}});
    EXPECT_TRUE(std::filesystem::exists(dir / "a.h5.partial"));
    w.close();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "a.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.h5.partial"));
  {
    Hdf5Writer w(dir / "b.h5");
    w.open({{"x", "1", 1}});
    const double v[1] = {1};
    w.write(RowView{0, 0, v});
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "b.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir / "b.h5.partial"));
}

TEST(RecordHdf5, EmptyRunIsReadable) {
  TempDir dir;
  write_run(dir / "signals.h5", 8, 0);
  const auto t = SignalTable::read_hdf5(dir / "signals.h5");
  EXPECT_EQ(t.rows(), 0u);
  EXPECT_EQ(t.columns().size(), 3u);
}

TEST(RecordHdf5, ReaderRejectsFilesThatAreNotSignalFiles) {
  TempDir dir;
  spit(dir / "text.h5", "time [s]\n0\n");
  try {
    SignalTable::read_hdf5(dir / "text.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.h5"), std::string::npos) << e.what();
  }
  const hid_t f = H5Fcreate((dir / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  try {
    SignalTable::read_hdf5(dir / "other.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a blaberus signal file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SignalTable::read_hdf5(dir / "missing.h5"), InputError);
}
