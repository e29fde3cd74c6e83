#pragma once
// A thin layer over tinygltf's document (Debian's libtinygltf-dev) for what the export adds:
// typed data packed into the one binary buffer of a .glb (each piece in its own buffer view,
// 4-byte aligned), accessors with the min/max the specification asks for, meshes, line strips
// and materials by colour. tinygltf writes the JSON and the GLB container.
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace blaberus::gltf {

class GlbBuilder {
 public:
  GlbBuilder();
  tinygltf::Model& doc() { return doc_; }

  // Accessors. Vertex data gets its buffer view target (ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER);
  // animation data has none, as the specification wants.
  int vec3(const std::vector<Eigen::Vector3f>& v, bool vertex_data, bool min_max);
  int vec4(const std::vector<Eigen::Vector4f>& v);
  int times(const std::vector<float>& t);  // animation input: scalar seconds with min and max
  int indices(const std::vector<std::uint32_t>& i);

  // A material per colour (metallic 0, rough), shared by everything of that colour.
  int material(const std::array<float, 3>& rgb);
  // A mesh of triangles (positions, normals, indices) or of one line strip.
  int triangles(const std::string& name, const mesh::TriangleMesh& m, int material);
  int line_strip(const std::string& name, const std::vector<Eigen::Vector3f>& points, int material);

  int node(tinygltf::Node n);

  // The whole file: header, JSON chunk, binary chunk.
  std::string glb();

 private:
  int add_mesh(const std::string& name, tinygltf::Primitive p);  // a one-primitive mesh; its index
  int view(const void* data, std::size_t bytes, int target);
  int accessor(int view, int component, int type, std::size_t count, std::vector<double> min, std::vector<double> max);

  tinygltf::Model doc_;
  std::map<std::array<float, 3>, int> materials_;
};

}  // namespace blaberus::gltf
