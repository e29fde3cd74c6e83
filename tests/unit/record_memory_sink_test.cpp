// The in-memory copy of a run's signals: the rows the files get, for the chosen signals, at each
// signal's own decimation, with the times they were sampled at.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "record/memory_sink.h"
#include "record/signal_registry.h"

namespace blaberus::record {
namespace {

TEST(RecordMemorySink, KeepsTheChosenSignalsAtTheirOwnDecimation) {
  SignalRegistry reg;
  const auto q = reg.add("joint.RF.alpha.q", "rad");
  const auto slow = reg.add("joint.RF.alpha.q_des", "rad", 3);
  const auto line = reg.add("line.RF.alpha.flexor.p_gauge", "Pa");
  auto& memory = reg.attach(std::make_unique<MemorySink>(std::vector<std::string>{"joint.**"}));
  reg.freeze();
  for (int tick = 0; tick < 10; ++tick) {
    reg.set(q, tick * 0.5);
    reg.set(slow, -tick);
    reg.set(line, 1e5);
    reg.sample(tick, tick * 1e-3);
  }
  reg.close();
  EXPECT_EQ(memory.rows(), 10u);
  EXPECT_EQ(memory.find("line.RF.alpha.flexor.p_gauge"), nullptr) << "not kept";
  EXPECT_EQ(memory.find("joint.RF.beta.q"), nullptr) << "not registered";
  const auto* a = memory.find("joint.RF.alpha.q");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->size(), 10u);
  EXPECT_EQ(a->v[7], 3.5);
  EXPECT_EQ((*a->t)[7], 7 * 1e-3);
  const auto* b = memory.find("joint.RF.alpha.q_des");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->size(), 4u);  // ticks 0, 3, 6, 9
  EXPECT_EQ(b->v[2], -6.0);
  EXPECT_EQ((*b->t)[3], 9 * 1e-3);  // the time given at tick 9
  EXPECT_NE(a->t, b->t);
}

TEST(RecordMemorySink, WithoutPatternsKeepsEverySignalAndRefusesAMalformedOne) {
  SignalRegistry reg;
  const auto x = reg.add("body.x", "m");
  auto& memory = reg.attach(std::make_unique<MemorySink>());
  reg.freeze();
  reg.set(x, 1.25);
  reg.sample(0, 0.0);
  ASSERT_NE(memory.find("body.x"), nullptr);
  EXPECT_EQ(memory.find("body.x")->v.front(), 1.25);
  EXPECT_THROW(MemorySink(std::vector<std::string>{"body..x"}), InputError);
}

}  // namespace
}  // namespace blaberus::record
