// IK networks: weights files (round trip, refusal of corrupted or unfitting files), training
// (reproducible, learns), the shipped networks on the seed's validation paths, and what the
// seed's own printed networks produce there.
#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.h"
#include "ik/grid.h"
#include "ik/seed_paths.h"
#include "ik/training.h"
#include "ik/weights_file.h"
#include "kinematics/forward.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kIn = 0.0254;

std::filesystem::path ik_file(const std::string& name) { return test::source_dir() / "scenarios/ik" / name; }

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string load_error(const std::filesystem::path& p) {
  try {
    ik::load_weights(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Max |actual - desired| per axis over a seed loop, for a network on a leg [in].
Eigen::Vector3d path_error(const model::LegModel& leg, const ik::NetworkIk& net, const std::string& type) {
  const auto loop = ik::sample_loop(ik::seed_path(type), 240, 1.2);
  Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  for (auto p : loop.p) {
    if (leg.side == model::Side::Left) p.y() = -p.y();
    const ik::JointVector q = net.solve(p);
    worst = worst.cwiseMax((kinematics::foot_position(leg, ik::as_span(q)) - p).cwiseAbs() / kIn);
  }
  return worst;
}

TEST(IkNetwork, WeightsRoundTripBitForBit) {
  auto w = ik::load_weights(ik_file("robot5_front.json"));
  const auto dir = test::fresh_temp_dir("weights");
  std::filesystem::create_directories(dir);
  ik::save_weights(w, dir / "w.json");
  const auto back = ik::load_weights(dir / "w.json");
  EXPECT_EQ(back.network.parameters(), w.network.parameters());
  EXPECT_EQ(back.network.out_scale, w.network.out_scale);
  EXPECT_EQ(back.joints, w.joints);
  EXPECT_EQ(back.fingerprint, w.fingerprint);
  const Eigen::Vector3d x(0.05, -0.25, -0.2);
  EXPECT_EQ(back.network.evaluate(x), w.network.evaluate(x));
  std::filesystem::remove_all(dir);
}

TEST(IkNetwork, CorruptedFilesAreRefusedWithTheirLocation) {
  const auto dir = test::fresh_temp_dir("badweights");
  std::filesystem::create_directories(dir);
  std::ifstream in(ik_file("robot5_rear.json"));
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto j = nlohmann::json::parse(good);

  write(dir / "trunc.json", good.substr(0, good.size() / 2));
  EXPECT_NE(load_error(dir / "trunc.json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(load_error(dir / "trunc.json").find("trunc.json:"), std::string::npos);

  auto bad = j;
  bad["w1"].erase(bad["w1"].begin());
  write(dir / "rows.json", bad.dump());
  EXPECT_NE(load_error(dir / "rows.json").find("/w1"), std::string::npos) << load_error(dir / "rows.json");

  bad = j;
  bad["b2"][1] = "x";
  write(dir / "number.json", bad.dump());
  EXPECT_NE(load_error(dir / "number.json").find("/b2/1"), std::string::npos);

  bad = j;
  bad.erase("normalisation");
  bad["units"]["output"] = "grad";
  write(dir / "two.json", bad.dump());
  const auto two = load_error(dir / "two.json");
  EXPECT_NE(two.find("/normalisation"), std::string::npos) << two;
  EXPECT_NE(two.find("/units/output"), std::string::npos) << two;

  bad = j;
  bad["format"] = "something-else";
  write(dir / "format.json", bad.dump());
  EXPECT_NE(load_error(dir / "format.json").find("/format"), std::string::npos);

  bad = j;
  bad["layers"]["hidden"] = 10;  // the matrices have 9 rows
  write(dir / "layers.json", bad.dump());
  EXPECT_NE(load_error(dir / "layers.json").find("/w1"), std::string::npos);

  EXPECT_NE(load_error(dir / "missing.json").find("cannot read"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(IkNetwork, NetworkThatDoesNotFitTheLegIsRefused) {
  const auto m = test::robot5();
  const auto front = ik::load_weights(ik_file("robot5_front.json"));
  EXPECT_NO_THROW(ik::check_fits(front, m.leg("RF"), m, "f"));
  EXPECT_NO_THROW(ik::check_fits(front, m.leg("LF"), m, "f"));
  EXPECT_THROW(ik::check_fits(front, m.leg("RM"), m, "f"), InputError);
  const auto other_rom = test::robot5("desired");
  try {
    ik::check_fits(front, other_rom.leg("RF"), other_rom, "f");
    ADD_FAILURE() << "a network trained for another ROM set was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ROM set 'design'"), std::string::npos) << e.what();
  }
  const auto variant = test::robot5("", {dsl::parse_override("robot.legs.front.femur=5.9in"),
                                         dsl::parse_override("robot.legs.front.table_lengths=[4.452in, 5.036in, 5.9in, 5.80in]")});
  EXPECT_THROW(ik::check_fits(front, variant.leg("RF"), variant, "f"), InputError);
  // The shipped files name their leg type's fingerprint: a front-leg variant keeps the middle
  // and rear networks (their legs did not change) and loses only the front one.
  const auto middle = ik::load_weights(ik_file("robot5_middle.json"));
  ASSERT_TRUE(middle.leg_fingerprint.has_value());
  EXPECT_NO_THROW(ik::check_fits(middle, variant.leg("RM"), variant, "m"));
  EXPECT_NO_THROW(ik::check_fits(middle, variant.leg("LM"), variant, "m"));
  const auto middle_variant = test::robot5("", {dsl::parse_override("robot.legs.middle.tibia=6.7in"),
                                                dsl::parse_override("robot.legs.middle.table_lengths=[4.15in, 4.334in, 7.16in, 6.7in]")});
  try {
    ik::check_fits(middle, middle_variant.leg("RM"), middle_variant, "m");
    ADD_FAILURE() << "a middle network was accepted for another middle-leg geometry";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/leg_fingerprint"), std::string::npos) << e.what();
  }
}

TEST(IkNetwork, TrainingIsReproducibleAndLearns) {
  const auto m = test::robot5();
  const auto& leg = m.leg("RR");
  const ik::GridBox box{Eigen::Vector3d(-14, -11, -9) * kIn, Eigen::Vector3d(-10, -9, -6) * kIn, 0.5 * kIn};
  const auto grid = ik::solve_grid(leg, box, {});
  std::vector<const ik::GridPoint*> kept;
  for (const auto& g : grid)
    if (g.result.on_target()) kept.push_back(&g);
  ASSERT_GT(kept.size(), 150u);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(kept.size()), 3), y(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = kept[i]->target.transpose();
    y.row(static_cast<Eigen::Index>(i)) = kept[i]->result.q.transpose();
  }
  ik::TrainingOptions o;
  o.hidden = 6;
  o.max_iterations = 60;
  o.seed = 3;
  const auto a = ik::train_network(x, y, o);
  const auto b = ik::train_network(x, y, o);
  EXPECT_EQ(a.network.parameters(), b.network.parameters());
  o.seed = 4;
  const auto c = ik::train_network(x, y, o);
  EXPECT_NE(a.network.parameters(), c.network.parameters());
  // The joint angles span tens of degrees; a trained 6-unit network is within a fraction of one.
  EXPECT_LT(a.validation_rmse * 180 / M_PI, 0.5);
  EXPECT_GT(a.validation_samples, 20);
  EXPECT_EQ(a.train_samples + a.validation_samples, static_cast<int>(kept.size()));
}

TEST(IkNetwork, ShippedNetworksMeetTheTargetOnTheSeedPathsForBothSides) {
  const auto m = test::robot5();
  for (const auto& [type, right, left] : {std::tuple{"front", "RF", "LF"}, {"middle", "RM", "LM"}, {"rear", "RR", "LR"}}) {
    const auto w = ik::load_weights(ik_file(std::string("robot5_") + type + ".json"));
    for (const char* name : {right, left}) {
      const auto& leg = m.leg(name);
      ik::check_fits(w, leg, m, type);
      const Eigen::Vector3d e = path_error(leg, ik::NetworkIk(leg, w), type);
      std::printf("%s network on its seed path: max |error| x %.4f y %.4f z %.4f in\n", name, e.x(), e.y(), e.z());
      EXPECT_LE(e.maxCoeff(), 0.05) << name;
    }
    // The validation path is never in the training data: every grid target is off the path.
    const auto& g = w.training.at("grid");
    const ik::GridBox box{Eigen::Vector3d(g["x_in"][0], g["y_in"][0], g["z_in"][0]) * kIn,
                          Eigen::Vector3d(g["x_in"][1], g["y_in"][1], g["z_in"][1]) * kIn, g["spacing_in"].get<double>() * kIn};
    const auto loop = ik::sample_loop(ik::seed_path(type), 240, 1.2);
    double nearest = INFINITY;
    for (const auto& t : ik::grid_targets(box))
      for (const auto& p : loop.p) nearest = std::min(nearest, (t - p).norm());
    EXPECT_GT(nearest / kIn, 0.1) << type;
  }
}

TEST(IkNetwork, SeedPrintedNetworksOnTheirPaths) {
  const auto m = test::robot5();
  const auto rear = ik::load_weights(ik_file("seed_rear.json"));
  const auto middle = ik::load_weights(ik_file("seed_middle.json"));
  const auto printed = ik::load_weights(ik_file("seed_middle_as_printed.json"));
  const Eigen::Vector3d er = path_error(m.leg("RR"), ik::NetworkIk(m.leg("RR"), rear), "rear");
  const Eigen::Vector3d em = path_error(m.leg("RM"), ik::NetworkIk(m.leg("RM"), middle), "middle");
  const Eigen::Vector3d ep = path_error(m.leg("RM"), ik::NetworkIk(m.leg("RM"), printed), "middle");
  std::printf("seed rear network: max |error| x %.4f y %.4f z %.4f in (seed: -0.05..0.1)\n", er.x(), er.y(), er.z());
  std::printf("seed middle network, sign-corrected: max |error| x %.4f y %.4f z %.4f in (seed: +-0.05)\n", em.x(), em.y(), em.z());
  std::printf("seed middle network as printed: max |error| x %.4f y %.4f z %.4f in\n", ep.x(), ep.y(), ep.z());
  // The rear network as printed stays inside the seed's band; the middle one does so only with
  // the sign of its first output weight corrected (as printed it misses by inches).
  EXPECT_LT(er.maxCoeff(), 0.1);
  EXPECT_LT(em.maxCoeff(), 0.1);
  EXPECT_GT(ep.maxCoeff(), 1.0);
  // Their files tie them to no model, so they load for any ROM set; their output order differs.
  EXPECT_FALSE(middle.rom_set.has_value());
  EXPECT_EQ(middle.joints, (std::vector<std::string>{"alpha", "beta", "cf", "ft"}));
}

}  // namespace
}  // namespace blaberus
