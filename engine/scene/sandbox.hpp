#pragma once
// Runs a mesh import in a child process, so that a third-party importer that crashes or hangs
// on a broken file cannot take raystep down with it. The child sends the mesh (or its
// InputError) back through a pipe; the parent waits at most a fixed time.
#include <functional>
#include <string>

#include "scene/mesh.hpp"

namespace raystep {

constexpr int kImportTimeoutSeconds = 60;

// `import` runs in the child. Throws InputError naming `path` when the child throws one, dies
// (a signal), or does not finish in time.
Mesh run_sandboxed(const std::string& path, const std::function<Mesh()>& import,
                   int timeout_seconds = kImportTimeoutSeconds);

}  // namespace raystep
