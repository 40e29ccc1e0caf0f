#pragma once
// May a run write its output here? Asked before any work, so that a slip in `-o` costs a
// second, not a render, and never destroys anything: the answer is yes only for a regular file
// or a new name, in a folder that exists and may be written, with a name short enough for its
// temporary file (core/temp_file), that is none of the run's other files (its scene, meshes and
// textures, or its other output).
#include <string>
#include <vector>

namespace raystep {

// A file the run reads or writes, and how a message names it ("the scene file").
struct RunFile {
  std::string path;
  std::string role;
};

// Throws InputError("command line", option, expected, found) naming the first problem.
void check_output_target(const std::string& option, const std::string& path,
                         const std::vector<RunFile>& other_files);

}  // namespace raystep
