// The link key file: a good one loads; every way it can be wrong is an InputError naming the
// file and saying what is wrong with it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "link/link_key.h"

namespace blaberus::hardware {
namespace {

namespace fs = std::filesystem;

const std::string kHex = "00112233445566778899aabbccddeeff0123456789ABCDEFfedcba9876543210";

class HardwareLinkKey : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("blaberus_key_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text, mode_t mode = 0600) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    ::chmod(path.c_str(), mode);
    return path;
  }

  // The InputError's text for loading `path`, or "" when it loaded.
  static std::string refusal(const std::string& path) {
    try {
      (void)LinkKey::from_file(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(HardwareLinkKey, AGoodFileLoadsWithOrWithoutANewline) {
  const LinkKey a = LinkKey::from_file(write("a.key", kHex + "\n"));
  const LinkKey b = LinkKey::from_file(write("b.key", kHex));
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.bytes()[0], 0x00);
  EXPECT_EQ(a.bytes()[1], 0x11);
  EXPECT_EQ(a.bytes()[31], 0x10);
  EXPECT_EQ(a.bytes()[16], 0x01);
  EXPECT_EQ(a.bytes()[23], 0xEF);  // upper-case hex reads too
}

TEST_F(HardwareLinkKey, AMissingFileIsRefused) {
  const std::string path = (dir_ / "none.key").string();
  const std::string why = refusal(path);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("does not exist"), std::string::npos) << why;
}

TEST_F(HardwareLinkKey, AFileOthersCanReadOrWriteIsRefused) {
  const std::string path = write("open.key", kHex + "\n", 0644);
  const std::string why = refusal(path);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("readable by others (mode 0644)"), std::string::npos) << why;
  EXPECT_NE(why.find("chmod 600"), std::string::npos) << why;
  const std::string group_writable = write("gw.key", kHex + "\n", 0620);
  EXPECT_NE(refusal(group_writable).find("writable by others (mode 0620)"), std::string::npos) << refusal(group_writable);
  EXPECT_EQ(refusal(write("owner.key", kHex + "\n", 0400)), "");
}

TEST_F(HardwareLinkKey, AWrongLengthIsRefused) {
  for (const std::string& text : {kHex.substr(0, 62) + "\n", kHex + "00\n", std::string(), kHex + "\n\n"}) {
    const std::string path = write("len.key", text);
    const std::string why = refusal(path);
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_TRUE(why.find("hex characters") != std::string::npos || why.find("not a hex digit") != std::string::npos) << why;
  }
  EXPECT_NE(refusal(write("short.key", kHex.substr(0, 62))).find("has 62 hex characters"), std::string::npos);
}

TEST_F(HardwareLinkKey, NonHexIsRefused) {
  std::string text = kHex;
  text[13] = 'g';
  const std::string path = write("nonhex.key", text + "\n");
  const std::string why = refusal(path);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("not a hex digit (byte 14"), std::string::npos) << why;
}

TEST_F(HardwareLinkKey, ADirectoryIsNotAKey) {
  const std::string path = (dir_ / "sub").string();
  fs::create_directories(path);
  ::chmod(path.c_str(), 0700);
  EXPECT_NE(refusal(path).find("not a regular file"), std::string::npos) << refusal(path);
}

TEST_F(HardwareLinkKey, AWrittenKeyIsMode600AndReadsBack) {
  const LinkKey key = LinkKey::generate();
  EXPECT_FALSE(key == LinkKey::generate());
  const std::string path = (dir_ / "new.key").string();
  write_key_file(path, key);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(fs::file_size(path), 65u);
  EXPECT_TRUE(LinkKey::from_file(path) == key);
  EXPECT_THROW(write_key_file(path, LinkKey::generate()), InputError);  // never replaces a key
  EXPECT_TRUE(LinkKey::from_file(path) == key);
}

}  // namespace
}  // namespace blaberus::hardware
