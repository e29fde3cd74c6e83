#include "model/pose.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "common/errors.h"
#include "model/angle_convention.h"
#include "common/text.h"
#include "dsl/tree.h"

namespace blaberus::model {

std::vector<double> Pose::joint_vector() const {
  std::vector<double> out;
  for (const auto& leg : q) out.insert(out.end(), leg.begin(), leg.end());
  return out;
}

Pose pose_from_config(const model::Model& m, const dsl::PoseConfig& c, const dsl::SourceMap& sources, const std::string& file) {
  Pose p;
  for (const auto& leg : m.legs) p.q.emplace_back(static_cast<std::size_t>(leg.dof()), 0.0);
  std::vector<Diagnostic> diags;
  auto loc = [&](const std::string& key) {
    auto it = sources.find(key);
    return it != sources.end() ? it->second : SourceLoc{file, 0, 0};
  };
  // Leg types first, then single legs, so "RF" refines "front" whatever the file order.
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& entry : c.legs) {
      const std::string& name = entry.first;
      const auto& joints = entry.second;
      std::vector<std::size_t> targets;
      for (std::size_t l = 0; l < m.legs.size(); ++l)
        if ((pass == 0 && m.legs[l].type == name) || (pass == 1 && m.legs[l].name == name)) targets.push_back(l);
      const bool is_type = std::any_of(m.legs.begin(), m.legs.end(), [&](const auto& leg) { return leg.type == name; });
      if (targets.empty()) {
        if (pass == 1 && !is_type) {
          std::vector<std::string> known;
          for (const auto& leg : m.legs) known.push_back(leg.name);
          for (const auto& leg : m.legs)
            if (std::find(known.begin(), known.end(), leg.type) == known.end()) known.push_back(leg.type);
          const std::string near = closest_match(name, known);
          diags.push_back({loc("legs." + name), "legs." + name, "no leg or leg type '" + name + "'",
                           near.empty() ? "legs are RF, RM, RR, LF, LM, LR; types front, middle, rear" : "did you mean '" + near + "'?"});
        }
        continue;
      }
      for (const auto& [joint, angle] : joints) {
        for (auto l : targets) {
          const int j = m.legs[l].joint_index(joint);
          if (j < 0) {
            const std::string key = "legs." + name + "." + joint;
            if (l == targets.front())
              diags.push_back({loc(key), key, "leg " + m.legs[l].name + " has no joint '" + joint + "'",
                               "its joints: " + fmt::format("{}", fmt::join(m.legs[l].joints, ", "))});
            continue;
          }
          // A leg type's angles are the right leg's; the left one takes them by the sign rule.
          const double sign = pass == 0 ? m.legs[l].mirror_sign[static_cast<std::size_t>(j)] : 1.0;
          p.q[l][static_cast<std::size_t>(j)] = sign * angle.si;
        }
      }
    }
  }
  std::optional<AngleConvention> conv;
  for (const auto& [value, n] : dsl::EnumNames<AngleConvention>::names)
    if (c.convention == n) conv = value;
  if (!conv) diags.push_back({loc("convention"), "convention", "no angle convention '" + c.convention + "'", "engine, appendix, yobotics or cockroach"});
  if (!diags.empty()) throw InputError(std::move(diags));
  // Joints the file leaves out are 0 in its own convention, like the ones it names.
  if (*conv != AngleConvention::Engine)
    for (std::size_t l = 0; l < m.legs.size(); ++l) p.q[l] = to_engine(m.legs[l], p.q[l], *conv);
  if (c.body_height) p.body_height = c.body_height->si;
  return p;
}

Pose load_pose(const model::Model& m, const std::filesystem::path& file) {
  const dsl::Node tree = dsl::parse_yaml_file(file);
  dsl::ParseContext ctx;
  dsl::PoseConfig c;
  dsl::read_value(tree, c, "", ctx, {});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  return pose_from_config(m, c, ctx.sources, file.string());
}

}  // namespace blaberus::model
