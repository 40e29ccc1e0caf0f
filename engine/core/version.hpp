#pragma once
// What `--version` prints: raystep's own version (CMake's project VERSION) and the versions
// of the libraries the engine is built with. Read from the libraries' version macros (assimp
// has only functions, which return constants): printing them loads nothing and takes no time.
#include <string>
#include <utility>
#include <vector>

namespace raystep {

// "0.1.0", the project VERSION of the top CMakeLists.txt.
const char* raystep_version();

// {library, version} for each library the engine links: OpenImageIO, assimp, TBB, Embree
// (only when this build has it), nlohmann-json and GLM.
std::vector<std::pair<std::string, std::string>> engine_library_versions();

// The text of `PROGRAM --version`: "PROGRAM 0.1.0" and then one line per library, the engine's
// followed by the program's own `extra` (CLI11, VTK, ...); no newline after the last.
std::string version_text(const std::string& program,
                         const std::vector<std::pair<std::string, std::string>>& extra);

}  // namespace raystep
