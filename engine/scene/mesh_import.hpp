#pragma once
// Meshes from files. Which code reads which file:
//   .ply                        raystep's own reader (scene/ply_reader.hpp), in this process
//   .obj, geometry only         raystep's own reader (scene/obj_reader.hpp), in this process
//   .obj with its materials     assimp, in the sandbox (its MTL, textures, vertex colours)
//   OFF, 3DS, STL, glTF, ...    assimp, in the sandbox
// ("in the sandbox": in the program raystep-mesh-import, run as a child process)
// Either way, all meshes of the file are merged into one object; polygons are triangulated
// (fanned, in our readers), and vertices that repeat (same position, normal and uv, and
// colour when colours are read) are joined, so the mesh shares its corners.
#include <string>

#include "core/input_file.hpp"
#include "scene/mesh.hpp"
#include "scene/mesh_material.hpp"

namespace raystep {

// Throws InputError naming the file when it is not a regular file of at most
// limits::kMaxMeshFileBytes (core/input_file.hpp), cannot be read, holds no triangles or more
// than `max_triangles`, or has a position, normal or texture coordinate that is not finite or
// is outside the limits of a scene file (docs/scene-format.md, "Limits"). The counts are
// checked from the file by our own code before assimp runs (scene/mesh_file_check.hpp); our
// own readers check as they read, naming the line (OBJ) or the element and byte (PLY).
//
// assimp is run in a child process (scene/sandbox.hpp): on some broken files it loops forever
// or aborts on an internal assertion (a truncated PLY header, an OFF file whose counts lie),
// and a teaching tool must answer a broken file with a message, not a hang or a crash. It may
// take `timeout_seconds`, and one second more for each 4 MiB of the file.
//
// With MeshSurfaces::imported, the file's materials come too (scene/mesh_material.hpp): each
// triangle's material, the vertex colours, the textures stored inside the file (bytes, not
// yet decoded), and a note of what could not be mapped. A material value out of its range is
// an InputError at "material 'NAME'". With MeshSurfaces::ignored (the default) only the
// geometry is read, exactly as for an object that names its own material.
enum class MeshSurfaces { ignored, imported };
ImportedMesh import_mesh(const std::string& path, int64_t max_triangles, int timeout_seconds = 60,
                         MeshSurfaces surfaces = MeshSurfaces::ignored);

// Whether raystep's own readers read this file (the table above), and their reading of it.
bool own_reader_reads(const std::string& path, MeshSurfaces surfaces);
ImportedMesh read_with_own_reader(const InputFile& file, int64_t max_triangles,
                                  MeshSurfaces surfaces);

// assimp itself is linked into none of raystep's programs but raystep-mesh-import
// (mesh_importer/), which import_mesh runs in its sandbox: its libraries would cost every run
// 3.3 MB of memory and their share of the loading time. mesh_importer/assimp_import.hpp has
// the in-process imports the tests use.

}  // namespace raystep
