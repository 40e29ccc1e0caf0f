#pragma once
// The files a mesh file names: an OBJ's material libraries (`mtllib`) and the texture maps
// they name, a glTF's buffers and images (`"uri"`). The importer reads them when an object
// takes its materials from its mesh file, so they are inputs of the run as much as the mesh
// itself, and no output may replace one (core/output_target.hpp). They are found here by
// scanning the text, before anything is imported, so that `-o` and `--save-scene` can be
// checked before any work.
//
// The scan errs on the side of naming too much: every word of a texture statement that is not
// an option is taken as a possible file name, and so is the whole rest of its line (names with
// spaces); a name that is no file costs nothing. Binary formats that name files of their own
// (FBX, COLLADA's references, ...) are not scanned; the textures any format names are checked
// again once the scene is built (Scene::textures), before anything is rendered.
#include <string>
#include <vector>

namespace raystep {

// Paths as the importer and build_scene resolve them: relative to the folder of the file that
// names them, a Windows backslash read as a slash. Never throws: a file that cannot be read
// names nothing (the import itself reports it).
std::vector<std::string> files_named_by_mesh(const std::string& mesh_path);

}  // namespace raystep
