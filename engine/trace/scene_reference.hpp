#pragma once
// How a ray tree names the scene it was traced in (the header's "scene"), so that the
// inspector finds the scene from any folder: relative to the folder of the tree file, the way
// a scene names its meshes, or absolute. The path as typed to `raystep trace` was relative to
// the folder raystep ran in, which the inspector, run from elsewhere, cannot know.
#include <string>

namespace raystep {

// What a tree written to `tree_path` records for the scene `scene_path` (both as given on the
// command line): an absolute `scene_path` as it is; a relative one rewritten to lead from the
// tree's folder to the scene ("../scenes/showcase.json"), or absolute when no relative path
// exists. The scene's own file name is kept, even when it is a symlink.
std::string scene_path_for_tree(const std::string& scene_path, const std::string& tree_path);

// The scene a tree read from `tree_path` names with `recorded`: an absolute path as it is, a
// relative one taken from the tree's folder.
std::string scene_path_from_tree(const std::string& recorded, const std::string& tree_path);

}  // namespace raystep
