#pragma once
// Reading and writing scene files, format version 1 (docs/scene-format.md, and its JSON
// Schema docs/scene.schema.json). Errors name the file and the JSON pointer of the value at
// fault (or the line and column of a syntax error), what was expected and what was found.
#include <string>
#include <vector>

#include "scene/description.hpp"

namespace raystep {

constexpr int kSceneFormatVersion = 1;

// Reads the file at `path`. Unknown fields are not errors; each adds a warning naming it.
SceneDescription load_scene_description(const std::string& path,
                                        std::vector<std::string>* warnings = nullptr);

// The same from text; `file` is used in messages and to resolve relative paths.
SceneDescription parse_scene_description(const std::string& text, const std::string& file,
                                         std::vector<std::string>* warnings = nullptr);

// Writes every field, in a fixed order, so that save(load(save(x))) == save(x) byte for byte.
std::string scene_description_to_json(const SceneDescription& scene);
void save_scene_description(const std::string& path, const SceneDescription& scene);

}  // namespace raystep
