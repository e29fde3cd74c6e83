#include <gtest/gtest.h>

#include <thread>

#include "common/errors.h"
#include "record/event_log.h"
#include "record_test_util.h"

using namespace blaberus;
using namespace blaberus::record;
using blaberus::record::testing::slurp;
using blaberus::record::testing::spit;
using blaberus::record::testing::TempDir;

TEST(RecordEventLog, OneObjectPerLineStartingWithTimeAndKind) {
  TempDir dir;
  EventLog log(dir / "events.jsonl");
  log.append(0.5, "contact", {{"leg", "RF"}, {"force", 12.5}});
  log.append(1.25, "phase.switch");
  log.close();
  EXPECT_EQ(slurp(dir / "events.jsonl"),
            "{\"t\":0.5,\"kind\":\"contact\",\"leg\":\"RF\",\"force\":12.5}\n"
            "{\"t\":1.25,\"kind\":\"phase.switch\"}\n");
  EXPECT_EQ(log.size(), 2u);
}

TEST(RecordEventLog, PartialUntilCloseAndEveryEventKeptWithoutClose) {
  TempDir dir;
  {
    EventLog log(dir / "events.jsonl");
    EXPECT_TRUE(std::filesystem::exists(dir / "events.jsonl.partial"));
    log.append(0.1, "fault", {{"code", 3}});
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "events.jsonl"));
  const auto events = read_events(dir / "events.jsonl.partial");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["code"], 3);
}

TEST(RecordEventLog, TimesReadBackExactly) {
  TempDir dir;
  EventLog log(dir / "events.jsonl");
  const double t = 0.1 + 0.2;  // 0.30000000000000004
  log.append(t, "x");
  log.close();
  const auto events = read_events(dir / "events.jsonl");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["t"].get<double>(), t);
  EXPECT_EQ(events[0]["kind"], "x");
}

TEST(RecordEventLog, RejectsReservedFieldsNonObjectsAndBadTimes) {
  TempDir dir;
  EventLog log(dir / "events.jsonl");
  EXPECT_THROW(log.append(0, "x", {{"t", 1}}), std::invalid_argument);
  EXPECT_THROW(log.append(0, "x", {{"kind", "y"}}), std::invalid_argument);
  EXPECT_THROW(log.append(0, "x", nlohmann::ordered_json::array({1, 2})), std::invalid_argument);
  EXPECT_NO_THROW(log.append(0, "plain", nlohmann::json{{"b", 1}, {"a", 2}}));  // a plain json converts
  EXPECT_EQ(log.size(), 1u);
  EXPECT_THROW(log.append(std::nan(""), "x"), std::invalid_argument);
  EXPECT_THROW(log.append(0, ""), std::invalid_argument);
  EXPECT_EQ(log.size(), 1u);
  log.close();
  EXPECT_EQ(slurp(dir / "events.jsonl"), "{\"t\":0.0,\"kind\":\"plain\",\"a\":2,\"b\":1}\n");
}

TEST(RecordEventLog, AppendsFromManyThreadsKeepWholeLines) {
  TempDir dir;
  EventLog log(dir / "events.jsonl");
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&log, k] {
      for (int i = 0; i < 500; ++i) log.append(i * 0.001, "tick", {{"thread", k}, {"i", i}});
    });
  for (auto& t : threads) t.join();
  log.close();
  const auto events = read_events(dir / "events.jsonl");  // throws if any line were torn
  EXPECT_EQ(events.size(), 2000u);
}

TEST(RecordEventLog, ReaderNamesFileAndLineOfAMalformedEvent) {
  TempDir dir;
  spit(dir / "events.jsonl", "{\"t\":0,\"kind\":\"a\"}\n{\"t\":1,\"kind\":\n");
  try {
    read_events(dir / "events.jsonl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("events.jsonl:2:1"), std::string::npos) << e.what();
  }
  spit(dir / "b.jsonl", "{\"kind\":\"a\"}\n");
  EXPECT_THROW(read_events(dir / "b.jsonl"), InputError);
  spit(dir / "c.jsonl.partial", "{\"t\":0,\"kind\":\"a\"}\n{\"t\":1,\"ki");  // died mid-line
  EXPECT_EQ(read_events(dir / "c.jsonl.partial").size(), 1u);
}
