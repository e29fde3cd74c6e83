#pragma once
// Mesh files through assimp: anything it imports (STL, OBJ, PLY, glTF, COLLADA, STEP where the
// Debian build includes it) and the formats `blaberus meshes generate` writes.
#include <filesystem>
#include <string>

#include "mesh/triangle_mesh.h"

namespace blaberus::mesh {

// Reads every triangle of the file (node transforms applied, polygons triangulated, lines and
// points dropped), scaled by `unit` [m per file unit]. `what` names the segment in errors
// ("segment front.femur"). A missing, empty or unreadable file is an InputError naming both.
TriangleMesh load_mesh(const std::filesystem::path& file, double unit, const std::string& what);

enum class MeshFormat { StlBinary, Gltf, Obj, Ply };
MeshFormat parse_mesh_format(const std::string& name);  // stl | gltf | obj | ply; InputError otherwise
const char* mesh_extension(MeshFormat f);                // ".stl", ".gltf", ...

// Writes the mesh with vertices divided by `unit` (metres per file unit). RunError on failure.
void save_mesh(const TriangleMesh& m, const std::filesystem::path& file, MeshFormat format, double unit);

}  // namespace blaberus::mesh
