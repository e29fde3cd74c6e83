#include "mesh/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <cmath>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <memory>
#include <system_error>

#include "common/errors.h"

namespace blaberus::mesh {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what, const std::string& msg, const std::string& hint = {}) {
  throw InputError(SourceLoc{file.string(), 0, 0}, what, "mesh file of " + what + ": " + msg, hint);
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& file, double unit, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file, what, "'" + file.string() + "' does not exist");
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, what, "'" + file.string() + "' is not a file");
  if (std::filesystem::file_size(file, ec) == 0) fail(file, what, "'" + file.string() + "' is empty");
  Assimp::Importer importer;
  // Keep only triangles: lines and points of a CAD export are not surfaces.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                              aiProcess_GenNormals | aiProcess_PreTransformVertices |
                                                              aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    fail(file, what, "cannot read '" + file.string() + "': " + importer.GetErrorString(),
         "assimp reads STL, OBJ, PLY, glTF, COLLADA and more; check the file is complete");
  TriangleMesh out;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* m = scene->mMeshes[mi];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out.vertices.emplace_back(static_cast<float>(p.x * unit), static_cast<float>(p.y * unit), static_cast<float>(p.z * unit));
      Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
      if (m->mNormals) n = Eigen::Vector3f(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z);
      out.normals.push_back(n.norm() > 0 && std::isfinite(n.norm()) ? n.normalized() : Eigen::Vector3f::UnitZ());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (out.triangles.empty()) fail(file, what, "'" + file.string() + "' holds no triangles");
  for (const auto& v : out.vertices)
    if (!v.allFinite()) fail(file, what, "'" + file.string() + "' has a vertex that is not a finite number");
  return out;
}

MeshFormat parse_mesh_format(const std::string& name) {
  if (name == "stl") return MeshFormat::StlBinary;
  if (name == "gltf") return MeshFormat::Gltf;
  if (name == "obj") return MeshFormat::Obj;
  if (name == "ply") return MeshFormat::Ply;
  throw InputError(SourceLoc{"--format", 0, 0}, "format", "unknown mesh format '" + name + "'", "use stl, gltf, obj or ply");
}

const char* mesh_extension(MeshFormat f) {
  switch (f) {
    case MeshFormat::StlBinary: return ".stl";
    case MeshFormat::Gltf: return ".gltf";
    case MeshFormat::Obj: return ".obj";
    case MeshFormat::Ply: return ".ply";
  }
  return "";
}

void save_mesh(const TriangleMesh& m, const std::filesystem::path& file, MeshFormat format, double unit) {
  // An aiScene the exporter can take: one mesh, one material, a root node referencing it.
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMaterials = 1;
  scene.mMeshes = new aiMesh*[1]{new aiMesh()};
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  aiMesh* out = scene.mMeshes[0];
  out->mMaterialIndex = 0;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(m.vertices.size());
  out->mVertices = new aiVector3D[m.vertices.size()];
  out->mNormals = new aiVector3D[m.vertices.size()];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d p = m.vertices[i].cast<double>() / unit;
    out->mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()), static_cast<ai_real>(p.z()));
    out->mNormals[i] = aiVector3D(m.normals[i].x(), m.normals[i].y(), m.normals[i].z());
  }
  out->mNumFaces = static_cast<unsigned>(m.triangles.size());
  out->mFaces = new aiFace[m.triangles.size()];
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    aiFace& f = out->mFaces[i];
    f.mNumIndices = 3;
    f.mIndices = new unsigned[3]{m.triangles[i][0], m.triangles[i][1], m.triangles[i][2]};
  }
  const char* id = "stlb";
  switch (format) {
    case MeshFormat::StlBinary: id = "stlb"; break;
    case MeshFormat::Gltf: id = "gltf2"; break;
    case MeshFormat::Obj: id = "obj"; break;
    case MeshFormat::Ply: id = "ply"; break;
  }
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, id, file.string()) != AI_SUCCESS)
    throw RunError("cannot write mesh '" + file.string() + "': " + exporter.GetErrorString());
}

}  // namespace blaberus::mesh
