#pragma once
// Scenario keys of puppet playback (`walking.puppet:`): a puppet file of joint targets against
// time (puppet/puppet_file.h) that the walking controller plays instead of gait -> IK, and the
// limits every target in it is checked against before the run starts.
#include <string>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

struct PuppetConfig {
  std::string file;  // empty: no puppet file, the gait and IK make the targets
  AngularVelocity max_joint_speed{degrees(500).si};  // README "Puppet files" says why
  Angle rom_margin = degrees(5);  // gait.workspace_margin's default: what the gait itself may plan
  template <class A>
  void visit(A& a) {
    a.field("file", file,
            "puppet file to play: joint targets against time (blaberus puppet record | plan write one), relative to the file that names it; "
            "empty: the gait and IK make the targets");
    a.field("max_joint_speed", max_joint_speed,
            "largest joint speed the file may command: each joint's largest step between rows times the file's rate", {.min = "1 deg/s", .max = "100000 deg/s"});
    a.field("rom_margin", rom_margin, "a target may be this far beyond the active ROM set (gait.rom)", {.min = "0 deg", .max = "45 deg"});
  }
};

}  // namespace blaberus::dsl
