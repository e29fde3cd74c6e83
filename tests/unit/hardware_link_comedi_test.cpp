// The comedi board cannot be tried against a card here; what can be checked is that a device
// that is not there is a RunError saying which one and that it cannot be opened.
#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"
#include "link/board_factory.h"
#include "link/comedi_board.h"

namespace blaberus::hardware {
namespace {

using namespace std::chrono_literals;

TEST(HardwareLinkComedi, AMissingDeviceIsARunErrorNamingIt) {
  ComediConfig config;
  config.device = "/tmp/blaberus-no-such-comedi-device";
  auto board = make_comedi_board(config);
  EXPECT_EQ(board->describe(), "comedi /tmp/blaberus-no-such-comedi-device");
  try {
    board->open(100ms);
    FAIL() << "opened a comedi device that is not there";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot open /tmp/blaberus-no-such-comedi-device"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
    EXPECT_NE(what.find("comedi_config"), std::string::npos) << what;
  }
}

TEST(HardwareLinkComedi, ImpossibleNumbersAreInputErrors) {
  ComediConfig config;
  config.inputs = 0;
  EXPECT_THROW(ComediBoard{config}, InputError);
  config.inputs = 8;
  config.ao_subdevice = -1;
  EXPECT_THROW(ComediBoard{config}, InputError);
}

TEST(HardwareLinkComedi, NothingIsDrivenBeforeOpen) {
  ComediBoard board(ComediConfig{});
  std::vector<std::uint16_t> duties(96), counts(96);
  InputScan scan;
  EXPECT_THROW(board.send_outputs(duties, false), std::logic_error);
  EXPECT_THROW(board.poll_inputs(counts, scan), std::logic_error);
  EXPECT_EQ(board.input_bits(), 0);
}

}  // namespace
}  // namespace blaberus::hardware
