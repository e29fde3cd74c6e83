#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <future>
#include <mutex>
#include <new>

#include "common/errors.h"
#include "record/csv_writer.h"
#include "record/signal_registry.h"
#include "record/writer_thread.h"
#include "record_test_util.h"

// Counts allocations per thread, so a test can assert that the control loop's thread does not
// allocate while the writer thread (which may) is busy. Replacing operator new is legal C++ and
// affects only this test binary.
namespace {
thread_local long g_allocations = 0;
}
// GCC cannot see that these replacements pair malloc with free on purpose.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace blaberus;
using namespace blaberus::record;
using blaberus::record::testing::eventually;
using blaberus::record::testing::TempDir;

namespace {

struct Row {
  std::int64_t tick;
  double time;
  std::vector<double> values;
  bool operator==(const Row&) const = default;
};

// Records rows; optionally waits on a gate before its first row, or fails on row `fail_at`.
struct TestWriter : RowWriter {
  std::vector<Row> rows;
  std::atomic<int> closes{0};
  std::shared_future<void> gate;
  long fail_at = -1;
  void open(const std::vector<SignalInfo>&) override {}
  void write(const RowView& r) override {
    if (gate.valid()) gate.wait();
    if (static_cast<long>(rows.size()) == fail_at) throw RunError("disk full");
    rows.push_back({r.tick, r.time_s, {r.values.begin(), r.values.end()}});
  }
  void close() override { ++closes; }
};

std::vector<std::unique_ptr<RowWriter>> one(std::unique_ptr<RowWriter> w) {
  std::vector<std::unique_ptr<RowWriter>> v;
  v.push_back(std::move(w));
  return v;
}

const std::vector<SignalInfo> kTwo = {{"a", "1", 1}, {"b", "1", 1}};

}  // namespace

TEST(RecordWriterThread, DeliversEveryRowInOrderThenClosesTheWriters) {
  auto owned = std::make_unique<TestWriter>();
  TestWriter& inner = *owned;
  WriterThread wt(one(std::move(owned)), 16);
  wt.open(kTwo);
  std::vector<Row> sent;
  for (int i = 0; i < 10000; ++i) {
    const double v[2] = {i * 0.5, -i * 1.0};
    wt.write(RowView{i, i * 1e-3, v});
    sent.push_back({i, i * 1e-3, {v[0], v[1]}});
  }
  wt.close();
  EXPECT_EQ(inner.rows, sent);
  EXPECT_EQ(inner.closes.load(), 1);
  EXPECT_EQ(wt.stats().rows_written, 10000u);
  EXPECT_LE(wt.stats().max_queued, 16u);
}

TEST(RecordWriterThread, FullQueueBlocksTheProducerInsteadOfDroppingRows) {
  std::promise<void> release;
  auto owned = std::make_unique<TestWriter>();
  TestWriter& inner = *owned;
  inner.gate = release.get_future().share();
  WriterThread wt(one(std::move(owned)), 4);
  wt.open(kTwo);

  std::atomic<bool> producer_done{false};
  std::thread producer([&] {
    for (int i = 0; i < 20; ++i) {
      const double v[2] = {double(i), double(i)};
      wt.write(RowView{i, double(i), v});
    }
    producer_done = true;
  });
  ASSERT_TRUE(eventually([&] { return wt.stats().blocked >= 1; }));
  EXPECT_FALSE(producer_done.load());  // waiting for room, not dropping
  EXPECT_EQ(wt.stats().rows_written, 0u);
  release.set_value();
  producer.join();
  wt.close();
  ASSERT_EQ(inner.rows.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(inner.rows[i].tick, i);
  EXPECT_GE(wt.stats().blocked, 1u);
  EXPECT_EQ(wt.stats().max_queued, 4u);
}

TEST(RecordWriterThread, WithTheDropPolicyAFullQueueDropsAndCountsRowsWithoutWaiting) {
  std::promise<void> release;
  auto owned = std::make_unique<TestWriter>();
  TestWriter& inner = *owned;
  inner.gate = release.get_future().share();
  WriterThread wt(one(std::move(owned)), 4, RingFull::Drop);
  wt.open(kTwo);
  // The writer is stuck on its first row: the producer must never wait (it runs on this thread,
  // so a wait would hang the test), and what does not fit is counted.
  for (int i = 0; i < 20; ++i) {
    const double v[2] = {double(i), double(i)};
    wt.write(RowView{i, double(i), v});
  }
  const auto full = wt.stats();
  EXPECT_EQ(full.blocked, 0u);
  // At most the ring's 4 rows (plus the one the thread may have taken out) were kept.
  EXPECT_GE(full.dropped, 15u);
  EXPECT_LE(full.dropped, 16u);
  release.set_value();
  wt.close();
  EXPECT_EQ(inner.rows.size() + wt.stats().dropped, 20u);  // every row written or counted
  for (std::size_t k = 1; k < inner.rows.size(); ++k) EXPECT_LT(inner.rows[k - 1].tick, inner.rows[k].tick);
  EXPECT_EQ(to_string(RingFull::Drop), "drop");
}

TEST(RecordWriterThread, WriterFailureReachesTheProducerAsRunError) {
  auto owned = std::make_unique<TestWriter>();
  TestWriter& inner = *owned;
  inner.fail_at = 0;
  WriterThread wt(one(std::move(owned)), 2);
  wt.open(kTwo);
  const double v[2] = {1, 2};
  // The first row fails in the thread, so the ring never drains: by the third write at the
  // latest the producer waits for room, and the failure must wake it rather than leave it hanging.
  std::string message;
  int writes = 0;
  for (; writes < 1000 && message.empty(); ++writes) {
    try {
      wt.write(RowView{writes, double(writes), v});
    } catch (const RunError& e) {
      message = e.what();
    }
  }
  EXPECT_LE(writes, 3);
  EXPECT_NE(message.find("disk full"), std::string::npos) << message;
  EXPECT_THROW(wt.close(), RunError);
  EXPECT_EQ(inner.closes.load(), 0);  // a failed writer is not committed: its file stays .partial
}

TEST(RecordWriterThread, CloseReportsAFailureThatHappenedWhileDraining) {
  auto owned = std::make_unique<TestWriter>();
  owned->fail_at = 2;
  WriterThread wt(one(std::move(owned)), 64);
  wt.open(kTwo);
  const double v[2] = {1, 2};
  for (int i = 0; i < 3; ++i) wt.write(RowView{i, double(i), v});
  try {
    wt.close();
    FAIL() << "close() did not report the failure";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos);
  }
}

TEST(RecordWriterThread, DestroyedWithoutCloseLeavesThePartialWithAllRows) {
  TempDir dir;
  {
    WriterThread wt(one(std::make_unique<CsvWriter>(dir / "signals.csv")), 8);
    wt.open(kTwo);
    for (int i = 0; i < 100; ++i) {
      const double v[2] = {double(i), 2.0 * i};
      wt.write(RowView{i, double(i), v});
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "signals.csv"));
  const std::string text = blaberus::record::testing::slurp(dir / "signals.csv.partial");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 101);  // header + every row drained
  EXPECT_NE(text.find("\n99,99,198\n"), std::string::npos);
}

TEST(RecordWriterThread, ControlThreadSetAndSampleDoNotAllocate) {
  TempDir dir;
  SignalRegistry reg;
  std::vector<SignalId> ids;
  for (int i = 0; i < 50; ++i) ids.push_back(reg.add("s.x" + std::to_string(i), "1", 1 + i % 3));
  reg.attach(std::make_unique<WriterThread>(one(std::make_unique<CsvWriter>(dir / "signals.csv")), 256));
  reg.freeze();
  reg.sample(0, 0.0);  // warm-up outside the measured loop
  const long before = g_allocations;
  for (int tick = 1; tick <= 5000; ++tick) {
    for (std::size_t i = 0; i < ids.size(); ++i) reg.set(ids[i], tick * 0.1 + double(i));
    reg.sample(tick, tick * 1e-3);
  }
  const long during = g_allocations - before;
  reg.close();
  EXPECT_EQ(during, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "signals.csv"));
}
