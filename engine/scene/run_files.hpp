#pragma once
// The files a run reads, so that no output is written over one of them (core/output_target.hpp):
// the scene file and every mesh and texture it names. Shared by `raystep render` and `trace`
// and by the live mode's saves (docs/cli.md, "Outputs").
#include <vector>

#include "core/output_target.hpp"
#include "scene/description.hpp"
#include "scene/scene.hpp"

namespace raystep {

// The scene file and every mesh and texture it names, resolved as build_scene resolves them.
// Among them, when an object takes its materials from its mesh file, the material libraries
// and textures that file names (scene/mesh_named_files.hpp).
std::vector<RunFile> input_files(const SceneDescription& d);
// Every texture the built scene read, whichever file named it (a binary mesh format's own
// references are not scanned): for the check made again once the scene is built, before
// anything is rendered or traced.
std::vector<RunFile> textures_read(const Scene& scene);

}  // namespace raystep
