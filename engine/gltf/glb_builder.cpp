#include "gltf/glb_builder.h"

#include <limits>
#include <sstream>

#include "common/errors.h"

namespace blaberus::gltf {

GlbBuilder::GlbBuilder() {
  doc_.buffers.emplace_back();
  doc_.asset.version = "2.0";
}

int GlbBuilder::view(const void* data, std::size_t bytes, int target) {
  auto& buf = doc_.buffers[0].data;
  buf.resize((buf.size() + 3) / 4 * 4, 0);  // every view starts 4-byte aligned (floats, uint32)
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  doc_.bufferViews.push_back(v);
  return static_cast<int>(doc_.bufferViews.size()) - 1;
}

int GlbBuilder::accessor(int view, int component, int type, std::size_t count, std::vector<double> min, std::vector<double> max) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  doc_.accessors.push_back(std::move(a));
  return static_cast<int>(doc_.accessors.size()) - 1;
}

int GlbBuilder::vec3(const std::vector<Eigen::Vector3f>& v, bool vertex_data, bool min_max) {
  std::vector<float> flat;
  flat.reserve(3 * v.size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& p : v) {
    flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int bv = view(flat.data(), flat.size() * sizeof(float), vertex_data ? TINYGLTF_TARGET_ARRAY_BUFFER : 0);
  std::vector<double> mn, mx;
  if (min_max) {
    mn = {lo.x(), lo.y(), lo.z()};
    mx = {hi.x(), hi.y(), hi.z()};
  }
  return accessor(bv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(), mn, mx);
}

int GlbBuilder::vec4(const std::vector<Eigen::Vector4f>& v) {
  std::vector<float> flat;
  flat.reserve(4 * v.size());
  for (const auto& p : v) flat.insert(flat.end(), {p.x(), p.y(), p.z(), p.w()});
  return accessor(view(flat.data(), flat.size() * sizeof(float), 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, v.size(), {}, {});
}

int GlbBuilder::times(const std::vector<float>& t) {
  if (t.empty()) throw InputError("an animation needs at least one sample time");
  return accessor(view(t.data(), t.size() * sizeof(float), 0), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, t.size(),
                  {t.front()}, {t.back()});
}

int GlbBuilder::indices(const std::vector<std::uint32_t>& i) {
  return accessor(view(i.data(), i.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, i.size(), {}, {});
}

int GlbBuilder::material(const std::array<float, 3>& rgb) {
  if (auto it = materials_.find(rgb); it != materials_.end()) return it->second;
  tinygltf::Material m;
  m.name = "rgb_" + std::to_string(materials_.size());
  m.pbrMetallicRoughness.baseColorFactor = {rgb[0], rgb[1], rgb[2], 1.0};
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.7;
  doc_.materials.push_back(std::move(m));
  const int i = static_cast<int>(doc_.materials.size()) - 1;
  materials_[rgb] = i;
  return i;
}

int GlbBuilder::triangles(const std::string& name, const mesh::TriangleMesh& m, int material) {
  std::vector<std::uint32_t> idx;
  idx.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles) idx.insert(idx.end(), {t[0], t[1], t[2]});
  tinygltf::Primitive p;
  p.attributes["POSITION"] = vec3(m.vertices, true, true);
  p.attributes["NORMAL"] = vec3(m.normals, true, false);
  p.indices = indices(idx);
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  return add_mesh(name, std::move(p));
}

int GlbBuilder::line_strip(const std::string& name, const std::vector<Eigen::Vector3f>& points, int material) {
  tinygltf::Primitive p;
  p.attributes["POSITION"] = vec3(points, true, true);
  p.material = material;
  p.mode = TINYGLTF_MODE_LINE_STRIP;
  return add_mesh(name, std::move(p));
}

int GlbBuilder::add_mesh(const std::string& name, tinygltf::Primitive p) {
  tinygltf::Mesh out;
  out.name = name;
  out.primitives.push_back(std::move(p));
  doc_.meshes.push_back(std::move(out));
  return static_cast<int>(doc_.meshes.size()) - 1;
}

int GlbBuilder::node(tinygltf::Node n) {
  doc_.nodes.push_back(std::move(n));
  return static_cast<int>(doc_.nodes.size()) - 1;
}

std::string GlbBuilder::glb() {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&doc_, out, false, true)) throw std::runtime_error("tinygltf could not write the glTF document");
  return out.str();
}

}  // namespace blaberus::gltf
