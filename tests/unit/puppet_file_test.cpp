// The puppet file reader and writer: what the writer writes reads back to the same targets, any
// column order and comments are read, and every kind of bad file is an InputError at the line and
// column of the problem (never a crash, never a half-read file).
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "common/errors.h"
#include "puppet/puppet_file.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Robot V at mid ROM, `rows` rows at 100 Hz, every joint moving 0.1 deg per row; stance columns.
puppet::PuppetFile mid_rom_file(const model::Model& m, std::size_t rows = 3) {
  auto p = puppet::empty_puppet(m, 100, true);
  p.source = "a unit test";
  for (std::size_t r = 0; r < rows; ++r) {
    for (const auto& leg : m.legs)
      for (const auto& rom : leg.rom) p.q.push_back(rom.mid() + 0.1 * kDeg * static_cast<double>(r));
    for (std::size_t l = 0; l < m.legs.size(); ++l) p.stance.push_back(static_cast<char>((r + l) % 2));
  }
  return p;
}

class PuppetFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_temp_dir("puppet-file");
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& text) {
    const auto f = dir_ / "p.csv";
    std::ofstream(f, std::ios::binary) << text;
    return f;
  }
  // The text of a good file: three rows.
  std::string good_text() { return puppet::format_puppet(mid_rom_file(model_)); }
  // The message of the InputError reading `text` throws; FAIL when it reads.
  std::string error_of(const std::string& text) {
    try {
      (void)puppet::load_puppet(write(text), model_);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "read without an error:\n" << text.substr(0, 400);
    return {};
  }
  std::string at(int line, int col) { return (dir_ / "p.csv").string() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: "; }

  model::Model model_ = test::robot5();
  std::filesystem::path dir_;
};

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::string out;
  std::size_t start = 0;
  for (int l = 1; start <= text.size(); ++l) {
    const auto end = text.find('\n', start);
    const std::string cur = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (end == std::string::npos && cur.empty()) break;
    out += (l == line ? with : cur) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string line_of(const std::string& text, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

TEST_F(PuppetFileTest, WhatTheWriterWritesReadsBackToTheSameTargetsAndStance) {
  const auto p = mid_rom_file(model_, 5);
  const auto f = dir_ / "round.csv";
  puppet::write_puppet(f, p);
  const auto back = puppet::load_puppet(f, model_);
  EXPECT_EQ(back.rate, 100);
  EXPECT_EQ(back.robot, model_.name);
  EXPECT_EQ(back.source, "a unit test");
  ASSERT_EQ(back.rows(), 5u);
  ASSERT_EQ(back.joints.size(), 24u);
  EXPECT_EQ(back.joints.front(), "RF.gamma");
  EXPECT_NEAR(back.duration(), 0.04, 1e-12);
  for (std::size_t i = 0; i < p.q.size(); ++i) EXPECT_NEAR(back.q[i], p.q[i], 0.5e-4 * kDeg) << i;  // four decimals of a degree
  EXPECT_EQ(back.stance, p.stance);
  for (std::size_t l = 0; l < 6; ++l) EXPECT_TRUE(back.has_stance[l]);
  EXPECT_EQ(back.line(0), 7);  // five header lines, the header row, then the rows
}

TEST_F(PuppetFileTest, AFileAtAHighRateReadsBackItsTimes) {
  auto p = mid_rom_file(model_, 400);
  p.rate = 50e3;  // a period of 20 us: the times need more than six decimals
  const auto f = dir_ / "fast.csv";
  puppet::write_puppet(f, p);
  const auto back = puppet::load_puppet(f, model_);
  EXPECT_EQ(back.rate, 50e3);
  EXPECT_EQ(back.rows(), 400u);
}

TEST_F(PuppetFileTest, ReadsColumnsInAnyOrderCommentsAndNoStance) {
  auto p = mid_rom_file(model_, 2);
  p.has_stance.assign(6, false);
  std::string text = puppet::format_puppet(p);
  // Swap the first two joint columns in the header and in every row, and add a comment between rows.
  std::string out;
  std::size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    std::string cur = text.substr(start, end - start);
    start = end + 1;
    ++line;
    if (line >= 6) {
      const auto a = cur.find(','), b = cur.find(',', a + 1), c = cur.find(',', b + 1);
      cur = cur.substr(0, a) + "," + cur.substr(b + 1, c - b - 1) + "," + cur.substr(a + 1, b - a - 1) + cur.substr(c);
    }
    out += cur + "\n";
    if (line == 7) out += "# a comment between rows\n\n";
  }
  const auto back = puppet::load_puppet(write(out), model_);
  ASSERT_EQ(back.rows(), 2u);
  EXPECT_NEAR(back.row(1)[0], p.row(1)[0], 1e-6);  // RF.gamma where the model has it
  EXPECT_NEAR(back.row(1)[1], p.row(1)[1], 1e-6);
  EXPECT_TRUE(back.row_stance(0, 0) && back.row_stance(1, 5));  // no stance column: in stance
  EXPECT_FALSE(back.has_stance[0]);
}

TEST_F(PuppetFileTest, EveryBadFileIsAnInputErrorAtItsLineAndColumn) {
  const std::string good = good_text();
  // Line 1: the format; 2 rate; 3 robot; 4 source; 5 angles; 6 the header row; 7.. rows.
  EXPECT_NE(error_of(replace_line(good, 1, "# some other file")).find(at(1, 1) + "not a puppet file"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 1, "# blaberus puppet 2")).find(at(1, 1) + "'blaberus puppet 2': a version"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 2, "# rate: fast")).find(at(2, 9) + "rate 'fast'"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 2, "# rate: -5")).find(at(2, 9)), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 2, "# a comment")).find(at(6, 1) + "no '# rate: <Hz>' line"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 5, "# angles: radians")).find(at(5, 11) + "angles 'radians'"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 5, "#")).find(at(6, 1) + "no '# angles:"), std::string::npos);

  const std::string header = line_of(good, 6);
  std::string h = header;
  h.replace(h.find("RF.beta"), 7, "RF.betta");
  const std::string unknown = error_of(replace_line(good, 6, h));
  EXPECT_NE(unknown.find(at(6, static_cast<int>(header.find("RF.beta")) + 1) + "column 'RF.betta' is no joint"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'RF.beta'"), std::string::npos) << unknown;
  h = header;
  h.replace(h.find("RF.beta"), 7, "RF.gamma");
  EXPECT_NE(error_of(replace_line(good, 6, h)).find("'RF.gamma' has a second column (the first is at column 3)"), std::string::npos);
  h = header;
  h.replace(h.find(",LR.ft"), 6, "");
  const std::string missing = error_of(replace_line(good, 6, h));
  EXPECT_NE(missing.find(":6:"), std::string::npos);
  EXPECT_NE(missing.find("1 joint of Robot V without a column: LR.ft"), std::string::npos) << missing;
  EXPECT_NE(error_of(replace_line(good, 6, "time" + header.substr(1))).find(at(6, 1) + "the first column is 'time'"), std::string::npos);

  // Rows (line 8 is the second): a non-number, a cell too few, a time off the rate, a stance that
  // is not 0/1, an angle in radians' place, fewer than two rows.
  const std::string row = line_of(good, 8);
  ASSERT_EQ(row.substr(0, 9), "0.010000,");
  const std::string rest = row.substr(row.find(',', 9));  // from RF.beta's comma on
  EXPECT_NE(error_of(replace_line(good, 8, "0.010000,abc" + rest)).find(at(8, 10) + "RF.gamma is 'abc', not a finite number"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 8, "0.010000,400" + rest)).find(at(8, 10) + "RF.gamma is 400 deg: more than a turn"), std::string::npos);
  const std::string short_row = row.substr(0, row.rfind(','));
  const std::string too_few = error_of(replace_line(good, 8, short_row));
  EXPECT_NE(too_few.find(at(8, static_cast<int>(short_row.rfind(',')) + 2) + "30 cells where the header has 31"), std::string::npos) << too_few;
  EXPECT_NE(error_of(replace_line(good, 8, "0.015" + row.substr(8))).find(at(8, 1) + "t = 0.015 s, but row 2 at 100 Hz is at t = 0.010000 s"), std::string::npos);
  EXPECT_NE(error_of(replace_line(good, 8, row.substr(0, row.size() - 1) + "2")).find(at(8, static_cast<int>(row.size())) + "stance.LR is '2', not 0 or 1"),
            std::string::npos);
  const std::string one_row = good.substr(0, good.find("\n0.010000") + 1);
  EXPECT_NE(error_of(one_row).find("1 row: a puppet file has at least two"), std::string::npos);
  EXPECT_NE(error_of(good.substr(0, good.find("\nt,") + 1)).find("no header row"), std::string::npos);
  EXPECT_NE(error_of("").find("the puppet file is empty"), std::string::npos);
  EXPECT_NE(error_of(std::string("# blaberus puppet 1\n\0", 21)).find("NUL bytes"), std::string::npos);
  try {
    (void)puppet::load_puppet(dir_ / "none.csv", model_);
    ADD_FAILURE() << "a missing file read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read the puppet file"), std::string::npos);
  }
}

}  // namespace
}  // namespace blaberus
