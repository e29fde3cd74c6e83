#include "ik/weights_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace blaberus::ik {
namespace {

using nlohmann::json;

// Collects every problem of a file before throwing, each with its JSON path.
struct Checker {
  std::string file;
  std::vector<Diagnostic> problems;

  void fail(const std::string& path, const std::string& msg) {
    Diagnostic d;
    d.loc = SourceLoc{file, 0, 0};
    d.key_path = path;
    d.message = msg;
    problems.push_back(d);
  }
  const json* get(const json& obj, const std::string& key, const std::string& path, bool required = true) {
    if (!obj.is_object() || !obj.contains(key)) {
      if (required) fail(path + "/" + key, "missing");
      return nullptr;
    }
    return &obj.at(key);
  }
  std::string text(const json& obj, const std::string& key, const std::string& path) {
    const json* v = get(obj, key, path);
    if (!v) return {};
    if (!v->is_string()) {
      fail(path + "/" + key, "must be a string");
      return {};
    }
    return v->get<std::string>();
  }
  std::optional<std::string> optional_text(const json& obj, const std::string& key, const std::string& path) {
    const json* v = get(obj, key, path, false);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_string()) {
      fail(path + "/" + key, "must be a string or null");
      return std::nullopt;
    }
    return v->get<std::string>();
  }
  Eigen::VectorXd vector(const json& obj, const std::string& key, const std::string& path, Eigen::Index size) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(size);
    const json* v = get(obj, key, path);
    if (!v) return out;
    const std::string p = path + "/" + key;
    if (!v->is_array() || static_cast<Eigen::Index>(v->size()) != size) {
      fail(p, "must be a list of " + std::to_string(size) + " numbers" +
                  (v->is_array() ? ", got " + std::to_string(v->size()) : ""));
      return out;
    }
    for (Eigen::Index i = 0; i < size; ++i) out(i) = number(v->at(static_cast<std::size_t>(i)), p + "/" + std::to_string(i));
    return out;
  }
  Eigen::MatrixXd matrix(const json& obj, const std::string& key, const std::string& path, Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(rows, cols);
    const json* v = get(obj, key, path);
    if (!v) return out;
    const std::string p = path + "/" + key;
    if (!v->is_array() || static_cast<Eigen::Index>(v->size()) != rows) {
      fail(p, "must be " + std::to_string(rows) + " rows of " + std::to_string(cols) + " numbers" +
                  (v->is_array() ? ", got " + std::to_string(v->size()) + " rows" : ""));
      return out;
    }
    for (Eigen::Index r = 0; r < rows; ++r) {
      const json& row = v->at(static_cast<std::size_t>(r));
      const std::string rp = p + "/" + std::to_string(r);
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols) {
        fail(rp, "must be a row of " + std::to_string(cols) + " numbers" + (row.is_array() ? ", got " + std::to_string(row.size()) : ""));
        continue;
      }
      for (Eigen::Index c = 0; c < cols; ++c) out(r, c) = number(row.at(static_cast<std::size_t>(c)), rp + "/" + std::to_string(c));
    }
    return out;
  }
  double number(const json& v, const std::string& path) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      fail(path, "must be a finite number");
      return 0.0;
    }
    return v.get<double>();
  }
  int size(const json& obj, const std::string& key, const std::string& path, int lo, int hi) {
    const json* v = get(obj, key, path);
    if (!v) return lo;
    if (!v->is_number_integer() || v->get<int>() < lo || v->get<int>() > hi) {
      fail(path + "/" + key, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
      return lo;
    }
    return v->get<int>();
  }
};

json parse_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file.string(), 0, 0}, "", "cannot read the weights file", "check the path");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line:column.
    int line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw InputError(SourceLoc{file.string(), line, col}, "", "not valid JSON", "a weights file is JSON written by `blaberus ik train`");
  }
}

std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
json rows_of(const Eigen::MatrixXd& m) {
  json j = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) j.push_back(to_std(m.row(r).transpose()));
  return j;
}

}  // namespace

NetworkWeights load_weights(const std::filesystem::path& file) {
  const json doc = parse_file(file);
  Checker c{file.string(), {}};
  NetworkWeights w;
  if (!doc.is_object()) throw InputError(SourceLoc{file.string(), 1, 1}, "", "a weights file is a JSON object", "");
  if (c.text(doc, "format", "") != kWeightsFormat && c.problems.empty())
    c.fail("/format", std::string("must be \"") + kWeightsFormat + "\"");
  if (const json* v = c.get(doc, "version", ""); v && (!v->is_number_integer() || v->get<int>() != kWeightsVersion))
    c.fail("/version", "this engine reads version " + std::to_string(kWeightsVersion));
  w.leg_type = c.text(doc, "leg_type", "");
  if (!w.leg_type.empty() && w.leg_type != "front" && w.leg_type != "middle" && w.leg_type != "rear")
    c.fail("/leg_type", "must be front, middle or rear");
  if (const json* j = c.get(doc, "joints", "")) {
    if (!j->is_array() || j->empty()) c.fail("/joints", "must be a list of joint names");
    else
      for (std::size_t i = 0; i < j->size(); ++i) {
        if (!j->at(i).is_string()) c.fail("/joints/" + std::to_string(i), "must be a joint name");
        else w.joints.push_back(j->at(i).get<std::string>());
      }
  }
  w.rom_set = c.optional_text(doc, "rom_set", "");
  w.fingerprint = c.optional_text(doc, "model_fingerprint", "");
  if (c.get(doc, "leg_fingerprint", "", false)) w.leg_fingerprint = c.optional_text(doc, "leg_fingerprint", "");
  if (const json* u = c.get(doc, "units", "")) {
    w.input_unit = c.text(*u, "input", "/units");
    w.output_unit = c.text(*u, "output", "/units");
    const std::string conv = c.text(*u, "convention", "/units");
    if (w.input_unit == "m") w.input_scale_to_m = 1.0;
    else if (w.input_unit == "mm") w.input_scale_to_m = 1e-3;
    else if (w.input_unit == "in") w.input_scale_to_m = 0.0254;
    else if (!w.input_unit.empty()) c.fail("/units/input", "must be m, mm or in");
    if (w.output_unit == "rad") w.output_scale_to_rad = 1.0;
    else if (w.output_unit == "deg") w.output_scale_to_rad = M_PI / 180.0;
    else if (!w.output_unit.empty()) c.fail("/units/output", "must be rad or deg");
    bool known = false;
    for (const auto& [value, name] : dsl::EnumNames<model::AngleConvention>::names)
      if (conv == name) {
        w.convention = value;
        known = true;
      }
    if (!known && !conv.empty()) c.fail("/units/convention", "must be engine, appendix, yobotics or cockroach");
  }
  if (const json* l = c.get(doc, "layers", "")) {
    const int inputs = c.size(*l, "inputs", "/layers", 3, 3);
    const int hidden = c.size(*l, "hidden", "/layers", 1, kMaxHidden);
    const int outputs = c.size(*l, "outputs", "/layers", 1, 8);
    (void)inputs;
    if (!w.joints.empty() && static_cast<int>(w.joints.size()) != outputs)
      c.fail("/layers/outputs", std::to_string(outputs) + " outputs but " + std::to_string(w.joints.size()) + " joints are named");
    Network& n = w.network;
    n.w1 = c.matrix(doc, "w1", "", hidden, 3);
    n.b1 = c.vector(doc, "b1", "", hidden);
    n.w2 = c.matrix(doc, "w2", "", outputs, hidden);
    n.b2 = c.vector(doc, "b2", "", outputs);
    if (const json* norm = c.get(doc, "normalisation", "")) {
      n.in_center = c.vector(*norm, "in_center", "/normalisation", 3);
      n.in_scale = c.vector(*norm, "in_scale", "/normalisation", 3);
      n.out_center = c.vector(*norm, "out_center", "/normalisation", outputs);
      n.out_scale = c.vector(*norm, "out_scale", "/normalisation", outputs);
      if ((n.in_scale.array() == 0).any() || (n.out_scale.array() == 0).any())
        c.fail("/normalisation", "a scale of 0 would divide by zero");
    }
  }
  if (const json* t = c.get(doc, "training", "", false)) w.training = *t;
  if (const json* s = c.get(doc, "source", "", false); s && s->is_string()) w.source = s->get<std::string>();
  if (!c.problems.empty()) throw InputError(c.problems);
  return w;
}

json weights_to_json(const NetworkWeights& w) {
  const Network& n = w.network;
  json j;
  j["format"] = kWeightsFormat;
  j["version"] = kWeightsVersion;
  j["source"] = w.source;
  j["leg_type"] = w.leg_type;
  j["joints"] = w.joints;
  j["rom_set"] = w.rom_set ? json(*w.rom_set) : json(nullptr);
  j["model_fingerprint"] = w.fingerprint ? json(*w.fingerprint) : json(nullptr);
  if (w.leg_fingerprint) j["leg_fingerprint"] = *w.leg_fingerprint;
  std::string conv;
  for (const auto& [value, name] : dsl::EnumNames<model::AngleConvention>::names)
    if (value == w.convention) conv = name;
  j["units"] = {{"input", w.input_unit}, {"output", w.output_unit}, {"convention", conv}};
  j["layers"] = {{"inputs", 3}, {"hidden", n.hidden()}, {"outputs", n.outputs()}};
  j["normalisation"] = {{"in_center", to_std(n.in_center)},
                        {"in_scale", to_std(n.in_scale)},
                        {"out_center", to_std(n.out_center)},
                        {"out_scale", to_std(n.out_scale)}};
  j["w1"] = rows_of(n.w1);
  j["b1"] = to_std(n.b1);
  j["w2"] = rows_of(n.w2);
  j["b2"] = to_std(n.b2);
  j["training"] = w.training;
  return j;
}

void save_weights(const NetworkWeights& w, const std::filesystem::path& file) {
  // 17 significant digits: the file round-trips bit for bit.
  write_file_atomic(file, weights_to_json(w).dump(1) + "\n");
}

bool same_joints(const NetworkWeights& w, const model::LegModel& leg) {
  auto a = w.joints, b = leg.joints;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b && std::adjacent_find(a.begin(), a.end()) == a.end();
}

const model::LegModel& right_leg_of_type(const model::Model& m, const std::string& type) {
  for (const auto& l : m.legs)
    if (l.side == model::Side::Right && l.type == type) return l;
  throw InputError("the robot has no right-side " + type + " leg");
}

void check_fits(const NetworkWeights& w, const model::LegModel& leg, const model::Model& m, const std::string& file) {
  std::vector<Diagnostic> problems;
  auto fail = [&](const std::string& key, const std::string& msg) {
    Diagnostic d;
    d.loc = SourceLoc{file, 0, 0};
    d.key_path = key;
    d.message = msg;
    problems.push_back(d);
  };
  if (w.leg_type != leg.type) fail("/leg_type", "network is for a " + w.leg_type + " leg, leg " + leg.name + " is a " + leg.type + " leg");
  if (!same_joints(w, leg)) {
    std::string have, want;
    for (const auto& j : w.joints) have += (have.empty() ? "" : ", ") + j;
    for (const auto& j : leg.joints) want += (want.empty() ? "" : ", ") + j;
    fail("/joints", "network outputs [" + have + "], leg " + leg.name + " has [" + want + "]");
  }
  if (w.rom_set && *w.rom_set != m.rom_set)
    fail("/rom_set", "network was trained for ROM set '" + *w.rom_set + "', the model uses '" + m.rom_set + "'; retrain or choose that ROM set");
  if (w.leg_fingerprint) {
    const std::string here = model::leg_fingerprint(right_leg_of_type(m, leg.type));
    if (*w.leg_fingerprint != here)
      fail("/leg_fingerprint", "network was trained for a " + leg.type + " leg " + *w.leg_fingerprint + ", this robot's is " + here +
                                   " (its geometry or ROM changed); retrain with `blaberus ik train` or set ik.cache.train: true");
  } else if (w.fingerprint && *w.fingerprint != m.fingerprint) {
    fail("/model_fingerprint", "network was trained for model " + *w.fingerprint + ", this model is " + m.fingerprint +
                                   " (geometry or ROM changed); retrain with `blaberus ik train` or set ik.cache.train: true");
  }
  if (!problems.empty()) throw InputError(problems);
}

NetworkIk::NetworkIk(const model::LegModel& leg, NetworkWeights w) : leg_(&leg), w_(std::move(w)) {
  if (w_.network.outputs() != leg.dof() || !same_joints(w_, leg))
    throw InputError("network outputs do not match the joints of leg " + leg.name);
  for (const auto& j : w_.joints) joint_of_output_.push_back(leg.joint_index(j));
}

JointVector NetworkIk::solve(const Eigen::Vector3d& target) const {
  Eigen::Vector3d x = target / w_.input_scale_to_m;
  if (leg_->side == model::Side::Left) x.y() = -x.y();  // the right-side network on the mirrored target
  const OutputVector z = w_.network.evaluate(x);
  const int n = leg_->dof();
  JointVector q(n);
  for (int o = 0; o < n; ++o) {
    const int i = joint_of_output_[static_cast<std::size_t>(o)];
    q(i) = leg_->mirror_sign[static_cast<std::size_t>(i)] * z(o) * w_.output_scale_to_rad;
  }
  if (w_.convention == model::AngleConvention::Engine) return q;
  const auto e = model::to_engine(*leg_, as_span(q), w_.convention);
  for (int i = 0; i < n; ++i) q(i) = e[static_cast<std::size_t>(i)];
  return q;
}

}  // namespace blaberus::ik
