// URDF export: urdfdom's check_urdf accepts it, it has Robot V's 24 revolute joints with the
// ROM limits, and composing its joint transforms reproduces the forward kinematics of every
// leg (left legs included, whose mirror the export turns into proper rotations).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <regex>

#include "kinematics/forward.h"
#include "mesh/robot_meshes.h"
#include "test_support.h"
#include "urdf/urdf_export.h"

namespace blaberus {
namespace {

struct UrdfJoint {
  std::string name, type, parent, child;
  Eigen::Affine3d origin = Eigen::Affine3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower = 0, upper = 0;
};

Eigen::Vector3d three(const std::string& s) {
  std::istringstream in(s);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}

std::map<std::string, UrdfJoint> parse_joints(const std::string& xml) {
  std::map<std::string, UrdfJoint> out;
  const std::regex joint_re(R"re(<joint name="([^"]+)" type="([^"]+)">([\s\S]*?)</joint>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), joint_re); it != std::sregex_iterator(); ++it) {
    UrdfJoint j;
    j.name = (*it)[1];
    j.type = (*it)[2];
    const std::string body = (*it)[3];
    std::smatch m;
    if (std::regex_search(body, m, std::regex(R"re(<parent link="([^"]+)"/>)re"))) j.parent = m[1];
    if (std::regex_search(body, m, std::regex(R"re(<child link="([^"]+)"/>)re"))) j.child = m[1];
    if (std::regex_search(body, m, std::regex(R"re(<origin xyz="([^"]+)" rpy="([^"]+)"/>)re"))) {
      const auto xyz = three(m[1]), rpy = three(m[2]);
      j.origin.translation() = xyz;
      j.origin.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
    }
    if (std::regex_search(body, m, std::regex(R"re(<axis xyz="([^"]+)"/>)re"))) j.axis = three(m[1]);
    if (std::regex_search(body, m, std::regex(R"re(<limit lower="([^"]+)" upper="([^"]+)")re"))) {
      j.lower = std::stod(m[1]);
      j.upper = std::stod(m[2]);
    }
    out[j.name] = j;
  }
  return out;
}

std::string export_robot5(const std::string& prefix = "") {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(test::robot5_file(), {}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  urdf::UrdfOptions o;
  o.mesh_prefix = prefix;
  return urdf::export_urdf(m, mesh::load_robot_meshes(cfg, m, &sources), o);
}

TEST(Urdf, CheckUrdfAcceptsTheExport) {
  const auto dir = test::fresh_temp_dir("urdf");
  std::filesystem::create_directories(dir);
  const auto file = dir / "robot5.urdf";
  std::ofstream(file) << export_robot5();
  const std::string cmd = "check_urdf '" + file.string() + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_NE(out.find("Successfully Parsed XML"), std::string::npos) << out;
  EXPECT_NE(out.find("root Link: base_link has 6 child(ren)"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

TEST(Urdf, JointsLimitsAndMeshes) {
  const auto xml = export_robot5("package://robot5_description/meshes/");
  const auto joints = parse_joints(xml);
  const auto m = test::robot5();
  int revolute = 0;
  for (const auto& [n, j] : joints) revolute += j.type == "revolute" ? 1 : 0;
  EXPECT_EQ(revolute, m.joint_count());
  for (const auto& leg : m.legs)
    for (int k = 0; k < leg.dof(); ++k) {
      const auto it = joints.find(leg.name + "_" + leg.joints[static_cast<std::size_t>(k)]);
      ASSERT_NE(it, joints.end()) << leg.name << " " << leg.joints[static_cast<std::size_t>(k)];
      EXPECT_NEAR(it->second.lower, leg.rom[static_cast<std::size_t>(k)].min, 1e-8);
      EXPECT_NEAR(it->second.upper, leg.rom[static_cast<std::size_t>(k)].max, 1e-8);
    }
  EXPECT_NE(xml.find(R"(filename="package://robot5_description/meshes/front_femur.stl")"), std::string::npos);
  EXPECT_NE(xml.find(R"(scale="0.001 -0.001 0.001")"), std::string::npos) << "left legs draw the mirrored mesh";
  EXPECT_NE(xml.find("<inertia ixx="), std::string::npos);
}

TEST(Urdf, JointChainsReproduceForwardKinematics) {
  const auto joints = parse_joints(export_robot5());
  const auto m = test::robot5();
  std::map<std::string, const UrdfJoint*> by_child;
  for (const auto& [n, j] : joints) by_child[j.child] = &j;
  for (const auto& leg : m.legs) {
    for (double a : {0.2, 0.5, 0.9}) {
      std::vector<double> q;
      for (const auto& r : leg.rom) q.push_back(r.min + a * (r.max - r.min));
      // Walk from the foot link up to base_link, composing parent <- child transforms.
      Eigen::Affine3d t = Eigen::Affine3d::Identity();
      std::string link = leg.name + "_foot";
      while (link != "base_link") {
        const auto it = by_child.find(link);
        ASSERT_NE(it, by_child.end()) << link;
        const UrdfJoint& j = *it->second;
        Eigen::Affine3d step = j.origin;
        if (j.type == "revolute") {
          const std::string jn = j.name.substr(leg.name.size() + 1);
          step = step * Eigen::AngleAxisd(q[static_cast<std::size_t>(leg.joint_index(jn))], j.axis);
        }
        t = step * t;
        link = j.parent;
      }
      const auto fk = kinematics::forward_kinematics(leg, q);
      EXPECT_LT((t.translation() - fk.body_frame[4]).norm(), 1e-7) << leg.name << " a=" << a;
    }
  }
}

TEST(Urdf, TheBodysInertialSitsAtItsCentreOfMassAndTheMassesAddUp) {
  const std::string xml = export_robot5();
  const auto m = test::robot5();
  std::smatch base;
  ASSERT_TRUE(std::regex_search(xml, base, std::regex(R"re(<link name="base_link">[\s\S]*?<inertial>\s*<origin xyz="([^"]+)")re")));
  const Eigen::Vector3d com = three(base[1]);
  EXPECT_LT((com - m.body_com).norm(), 1e-9) << com.transpose() << " against body.com " << m.body_com.transpose();
  ASSERT_GT(m.body_com.norm(), 0.1);  // Robot V's body centre sits over the rear legs, far from the origin
  double total = 0;
  const std::regex mass_re(R"re(<mass value="([^"]+)"/>)re");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), mass_re); it != std::sregex_iterator(); ++it) total += std::stod((*it)[1]);
  EXPECT_NEAR(total, m.total_mass, 1e-6 * m.total_mass);
}

}  // namespace
}  // namespace blaberus
