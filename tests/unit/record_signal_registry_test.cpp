#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "common/errors.h"
#include "record/signal_registry.h"

using namespace blaberus;
using namespace blaberus::record;

namespace {

// Keeps copies of everything it is given, for assertions.
struct CaptureWriter : RowWriter {
  struct Row {
    std::int64_t tick;
    double time;
    std::vector<double> values;
  };
  std::vector<SignalInfo> signals;
  std::vector<Row> rows;
  int opens = 0, closes = 0;
  bool fail_close = false;
  void open(const std::vector<SignalInfo>& s) override {
    signals = s;
    ++opens;
  }
  void write(const RowView& r) override { rows.push_back({r.tick, r.time_s, {r.values.begin(), r.values.end()}}); }
  void close() override {
    ++closes;
    if (fail_close) throw RunError("disk full");
  }
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

}  // namespace

TEST(RecordSignalRegistry, AddReturnsIdsAndKeepsNameUnitDecimation) {
  SignalRegistry reg;
  const SignalId a = reg.add("leg.RF.alpha.q", "rad");
  const SignalId b = reg.add("body.z", "m", 10);
  EXPECT_EQ(a.index, 0u);
  EXPECT_EQ(b.index, 1u);
  EXPECT_EQ(reg.size(), 2u);
  EXPECT_EQ(reg.info(b).name, "body.z");
  EXPECT_EQ(reg.info(b).unit, "m");
  EXPECT_EQ(reg.info(b).decimation, 10);
  EXPECT_EQ(reg.info(a).decimation, 1);
}

TEST(RecordSignalRegistry, DuplicateNameIsInputErrorNamingTheSignal) {
  SignalRegistry reg;
  reg.add("leg.RF.alpha.q", "rad");
  const std::string msg = message_of([&] { reg.add("leg.RF.alpha.q", "rad"); });
  EXPECT_NE(msg.find("leg.RF.alpha.q"), std::string::npos) << msg;
  EXPECT_NE(msg.find("twice"), std::string::npos) << msg;
}

TEST(RecordSignalRegistry, MalformedNameUnitOrDecimationIsInputErrorNamingTheSignal) {
  SignalRegistry reg;
  std::string msg = message_of([&] { reg.add("leg..q", "rad"); });
  EXPECT_NE(msg.find("'leg..q'"), std::string::npos) << msg;
  msg = message_of([&] { reg.add("leg.RF.p", "p s i"); });
  EXPECT_NE(msg.find("'leg.RF.p'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unit"), std::string::npos) << msg;
  msg = message_of([&] { reg.add("leg.RF.x", "m", 0); });
  EXPECT_NE(msg.find("decimation"), std::string::npos) << msg;
  EXPECT_EQ(reg.size(), 0u);  // nothing half-registered
}

TEST(RecordSignalRegistry, NameCannotBeBothSignalAndGroup) {
  SignalRegistry reg;
  reg.add("leg.RF.alpha.q", "rad");
  std::string msg = message_of([&] { reg.add("leg.RF", "1"); });
  EXPECT_NE(msg.find("group"), std::string::npos) << msg;
  reg.add("body.z", "m");
  msg = message_of([&] { reg.add("body.z.dot", "m/s"); });
  EXPECT_NE(msg.find("'body.z' is already a signal"), std::string::npos) << msg;
  EXPECT_NO_THROW(reg.add("leg.RF.alpha.qd", "rad/s"));  // a sibling sharing a prefix is fine
}

TEST(RecordSignalRegistry, AddAfterFreezeIsAProgrammingError) {
  SignalRegistry reg;
  reg.freeze();
  EXPECT_THROW(reg.add("late", "1"), std::logic_error);
}

TEST(RecordSignalRegistry, SetAndGetWithNeverSetSignalsReadingNaN) {
  SignalRegistry reg;
  const SignalId a = reg.add("a", "1");
  const SignalId b = reg.add("b", "1");
  reg.freeze();
  EXPECT_TRUE(std::isnan(reg.get(a)));
  reg.set(b, 2.5);
  EXPECT_EQ(reg.get(b), 2.5);
  EXPECT_TRUE(std::isnan(reg.get(a)));
}

TEST(RecordSignalRegistry, LookupByNameWithSuggestion) {
  SignalRegistry reg;
  reg.add("leg.RF.alpha.q", "rad");
  const SignalId b = reg.add("leg.RF.beta.q", "rad");
  EXPECT_EQ(reg.find("leg.RF.beta.q"), b);
  EXPECT_FALSE(reg.find("leg.RF.gamma.q").has_value());
  EXPECT_EQ(reg.at("leg.RF.beta.q"), b);
  const std::string msg = message_of([&] { reg.at("leg.RF.alpha.qq"); });
  EXPECT_NE(msg.find("did you mean 'leg.RF.alpha.q'"), std::string::npos) << msg;
}

TEST(RecordSignalRegistry, GlobMatchInRegistrationOrder) {
  SignalRegistry reg;
  const SignalId rf_b = reg.add("leg.RF.beta.q", "rad");
  const SignalId rf_a = reg.add("leg.RF.alpha.q", "rad");
  reg.add("leg.RF.alpha.qd", "rad/s");
  const SignalId lf_a = reg.add("leg.LF.alpha.q", "rad");
  EXPECT_EQ(reg.match("leg.RF.*.q"), (std::vector<SignalId>{rf_b, rf_a}));
  EXPECT_EQ(reg.match("**.alpha.q"), (std::vector<SignalId>{rf_a, lf_a}));
  EXPECT_TRUE(reg.match("body.*").empty());
  EXPECT_THROW(reg.match("leg.R**"), InputError);
}

TEST(RecordSignalRegistry, SampleSnapshotsCurrentValuesIntoEveryWriter) {
  SignalRegistry reg;
  const SignalId a = reg.add("a", "1");
  const SignalId b = reg.add("b", "1", 3);
  auto& w1 = reg.attach(std::make_unique<CaptureWriter>());
  auto& w2 = reg.attach(std::make_unique<CaptureWriter>());
  EXPECT_EQ(w1.opens, 0);  // opened by freeze, not by attach
  reg.freeze();
  EXPECT_EQ(w1.opens, 1);
  ASSERT_EQ(w1.signals.size(), 2u);
  EXPECT_EQ(w1.signals[1].decimation, 3);
  for (int tick = 0; tick < 4; ++tick) {
    reg.set(a, tick * 1.5);
    reg.set(b, -tick);
    reg.sample(tick, tick * 0.01);
  }
  ASSERT_EQ(w1.rows.size(), 4u);
  EXPECT_EQ(w1.rows[2].tick, 2);
  EXPECT_EQ(w1.rows[2].time, 0.02);
  EXPECT_EQ(w1.rows[2].values, (std::vector<double>{3.0, -2.0}));
  EXPECT_EQ(w2.rows.size(), 4u);
  EXPECT_EQ(reg.rows_sampled(), 4);
  reg.close();
  EXPECT_EQ(w1.closes, 1);
  EXPECT_EQ(w2.closes, 1);
  reg.close();  // idempotent
  EXPECT_EQ(w1.closes, 1);
}

TEST(RecordSignalRegistry, TicksWhereNoSignalIsDueProduceNoRow) {
  SignalRegistry reg;
  reg.add("slow", "1", 4);
  reg.add("slower", "1", 6);
  auto& w = reg.attach(std::make_unique<CaptureWriter>());
  reg.freeze();
  for (int tick = 0; tick <= 12; ++tick) reg.sample(tick, tick);
  std::vector<std::int64_t> ticks;
  for (const auto& r : w.rows) ticks.push_back(r.tick);
  EXPECT_EQ(ticks, (std::vector<std::int64_t>{0, 4, 6, 8, 12}));
}

TEST(RecordSignalRegistry, SampleRequiresFreezeAndIncreasingTicksAndTimes) {
  SignalRegistry reg;
  reg.add("a", "1");
  EXPECT_THROW(reg.sample(0, 0.0), std::logic_error);
  reg.freeze();
  reg.sample(5, 0.5);
  EXPECT_THROW(reg.sample(5, 0.6), std::logic_error);
  EXPECT_THROW(reg.sample(6, 0.5), std::logic_error);
  EXPECT_THROW(reg.sample(7, std::nan("")), std::logic_error);
}

TEST(RecordSignalRegistry, WriterAttachedAfterFreezeIsOpenedAtOnce) {
  SignalRegistry reg;
  reg.add("a", "1");
  reg.freeze();
  auto& w = reg.attach(std::make_unique<CaptureWriter>());
  EXPECT_EQ(w.opens, 1);
  EXPECT_EQ(w.signals.size(), 1u);
}

TEST(RecordSignalRegistry, CloseClosesEveryWriterAndRethrowsTheFirstFailure) {
  SignalRegistry reg;
  reg.add("a", "1");
  auto& bad = reg.attach(std::make_unique<CaptureWriter>());
  bad.fail_close = true;
  auto& good = reg.attach(std::make_unique<CaptureWriter>());
  reg.freeze();
  EXPECT_THROW(reg.close(), RunError);
  EXPECT_EQ(good.closes, 1);  // still closed despite the first writer failing
}
