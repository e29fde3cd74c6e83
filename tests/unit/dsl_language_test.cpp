// The scenario language: units, expressions, params, extends, --set, typed reading, errors.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "dsl/expr.h"
#include "dsl/scenario.h"
#include "test_support.h"

using namespace blaberus;
using namespace blaberus::dsl;

namespace {

class TempFiles : public ::testing::Test {
 protected:
  std::filesystem::path dir = test::fresh_temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  std::string robot() const { return (test::source_dir() / "scenarios/robots/robot5.yaml").string(); }
};

TEST(Units, QuantitiesConvertToSi) {
  EXPECT_NEAR(parse_quantity("4.452 in").si, 0.1130808, 1e-12);
  EXPECT_NEAR(parse_quantity("35deg").si, 35 * std::numbers::pi / 180, 1e-15);
  EXPECT_NEAR(parse_quantity("90 psi").si, 620528.0, 1.0);
  EXPECT_NEAR(parse_quantity("6 bar").si, 6e5, 1e-9);
  EXPECT_NEAR(parse_quantity("0.227 lb").si, 0.227 * 0.45359237, 1e-15);
  EXPECT_NEAR(parse_quantity("1 lbf").si, 4.4482216152605, 1e-12);  // pound-force, not pound-mass
  EXPECT_NEAR(parse_quantity("6.2e-1 lb*in^2").si, 0.62 * 0.45359237 * 0.0254 * 0.0254, 1e-15);
  EXPECT_TRUE(parse_quantity("6.2e-1 lb*in^2").dim == dims::Inertia);
  EXPECT_NEAR(parse_quantity("60 ms").si, 0.06, 1e-15);
  EXPECT_NEAR(parse_quantity("50 %").si, 0.5, 1e-15);
  EXPECT_TRUE(parse_quantity("7.32 in/s").dim == dims::Velocity);
  EXPECT_THROW(parse_quantity("3 furlongs"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("nan deg"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("1e400 deg"), std::invalid_argument);
}

TEST(Expressions, UnitAwareArithmetic) {
  auto none = [](const std::string& n) -> Quantity { throw std::invalid_argument("no " + n); };
  EXPECT_NEAR(evaluate_expression("(2 in + 3 in) * 2", none).si, 10 * 0.0254, 1e-15);
  EXPECT_TRUE(evaluate_expression("8 in / 2 s", none).dim == dims::Velocity);
  EXPECT_THROW(evaluate_expression("2 in + 3 deg", none), std::invalid_argument);
  EXPECT_THROW(evaluate_expression("2 in / 0", none), std::invalid_argument);
  EXPECT_THROW(evaluate_expression("2 in +", none), std::invalid_argument);
  EXPECT_TRUE(looks_like_expression("${a} * 2"));
  EXPECT_TRUE(looks_like_expression("2 in + 3 in"));
  EXPECT_FALSE(looks_like_expression("-35 deg"));
  EXPECT_FALSE(looks_like_expression("1e-6"));
  EXPECT_FALSE(looks_like_expression("X-Y / X-Z projections"));
}

TEST_F(TempFiles, ParamsExtendsAndOverridesResolveWithLocations) {
  write("base.yaml",
        "schema_version: 1\ntask: workspace\nrobot: " + robot() +
            "\nparams:\n  n: 5\n  half_cell: 0.125 in\nworkspace:\n  legs: [RF, RM]\n  samples_per_joint: ${n}\n"
            "  grid_cell: ${half_cell} * 2\n");
  const auto f = write("child.yaml", "schema_version: 1\nextends: base.yaml\nparams:\n  n: 7\nworkspace:\n  legs: [RR]\n");
  const auto l = load_scenario(f, {{"robot.legs.front.coxa_inclination", "0deg"}});
  EXPECT_EQ(l.scenario.workspace.samples_per_joint, 7);                 // child's param wins
  EXPECT_EQ(l.scenario.workspace.legs, std::vector<std::string>{"RR"});  // lists are replaced, not merged
  EXPECT_NEAR(l.scenario.workspace.grid_cell.si, 0.25 * 0.0254, 1e-15);
  EXPECT_NEAR(l.scenario.robot.legs.at("front").coxa_inclination->si, 0.0, 0.0);
  EXPECT_EQ(l.scenario.name, "child");
  // Every value knows where it came from, through extends and --set.
  EXPECT_EQ(l.sources.at("workspace.legs").file, f.string());
  EXPECT_EQ(l.sources.at("workspace.legs").line, 6);
  EXPECT_EQ(l.sources.at("workspace.grid_cell").file, (dir / "base.yaml").string());
  EXPECT_EQ(l.sources.at("workspace.grid_cell").line, 10);
  EXPECT_EQ(l.sources.at("robot.legs.front.coxa_inclination").file, "--set robot.legs.front.coxa_inclination");
  EXPECT_NE(l.sources.at("robot.legs.rear.femur").file.find("robot5.yaml"), std::string::npos);
}

TEST_F(TempFiles, AllErrorsOfAFileInOnePassWithDidYouMean) {
  const auto f = write("bad.yaml", "schema_version: 1\ntask: workspace\nrobot: " + robot() +
                                       "\nworkspace:\n  samples_per_jont: 5\n  grid_cell: 3\n  legs: RF\n");
  try {
    load_scenario(f);
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml:5:3: error: 'workspace.samples_per_jont': unknown key (did you mean 'samples_per_joint'?)"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("bad.yaml:6:14: error: 'workspace.grid_cell': '3' has no unit; expected a length"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.yaml:7:9: error: 'workspace.legs': expected a list"), std::string::npos) << msg;
  }
}

TEST_F(TempFiles, CompactQuantityListsAndEnumsWithNearMisses) {
  const auto f = write("r.yaml", "axis: zz\n");
  Node n = parse_yaml_file(f);
  ParseContext ctx;
  RotationConfig r;
  read_value(n, r, "rot", ctx, {});
  ASSERT_EQ(ctx.diags.size(), 1u);
  EXPECT_NE(ctx.diags[0].hint.find("did you mean 'z'"), std::string::npos) << ctx.diags[0].str();
  Node list = parse_yaml("{unit: deg, values: [0, 8, 16]}", "inline");
  std::vector<Angle> angles;
  ParseContext c2;
  read_value(list, angles, "a", c2, {});
  ASSERT_TRUE(c2.diags.empty());
  ASSERT_EQ(angles.size(), 3u);
  EXPECT_NEAR(angles[2].si, 16 * std::numbers::pi / 180, 1e-15);
}

TEST(Schema, EveryScenarioKeyIsInTheSchemaAndUnknownKeysAreClosed) {
  const auto top = scenario_schema();
  // A complete file (no extends) must have its required keys; an overlay (extends) need not.
  EXPECT_EQ(top["if"]["required"], nlohmann::json::array({"extends"}));
  const auto& s = top["else"];
  EXPECT_EQ(s["additionalProperties"], false);
  EXPECT_TRUE(s["properties"].contains("workspace"));
  EXPECT_TRUE(s["properties"]["workspace"]["properties"].contains("samples_per_joint"));
  EXPECT_EQ(s["required"], nlohmann::json::array({"schema_version", "task", "robot"}));
  EXPECT_FALSE(top["then"].contains("required"));
  EXPECT_EQ(top["then"]["additionalProperties"], false) << "an overlay's keys are still checked";
}

TEST(Resolve, DumpRoundTripsThroughTheParser) {
  const auto l = load_scenario(test::source_dir() / "scenarios/workspace_rear.yaml");
  const auto j = resolved_json(l.scenario);
  EXPECT_EQ(j["workspace"]["samples_per_joint"], 41);
  EXPECT_EQ(j["robot"]["legs"]["rear"]["femur"], "0.196596 m");
  // The dump is itself a valid scenario: SI values read back to the same numbers.
  const Node again = parse_yaml(j.dump(), "dump");
  ParseContext ctx;
  Scenario s;
  read_value(again, s, "", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_EQ(s.robot.legs.at("rear").femur.si, l.scenario.robot.legs.at("rear").femur.si);
  EXPECT_EQ(resolved_json(s), j);
}

}  // namespace
