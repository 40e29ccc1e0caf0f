#pragma once
// Runs a mesh import in a child process, so that a third-party importer that crashes, hangs
// or swallows memory on a broken file cannot take raystep (or the machine) down with it. The
// child sends the mesh (or its InputError) back through a pipe; the parent waits at most a
// fixed time, and stops at once on Ctrl-C (core/interrupt.hpp). The file's materials, vertex
// colours and embedded textures come back with the mesh (scene/mesh_material.hpp).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/mesh_material.hpp"

namespace raystep {

constexpr int kImportTimeoutSeconds = 60;

// The memory the child may take beyond what raystep had when it started it (RLIMIT_AS).
// Measured: the worst 20 M-triangle OBJ (no corner shared, each with its own uv and normal)
// needs about 9 GiB in the importer; a 24 GB machine has room for that and for raystep.
constexpr int64_t kImportMemoryBytes = int64_t{12} << 30;  // 12 GiB

// `import` runs in the child. Throws InputError naming `path` when the child throws one, dies
// (a signal), runs out of its memory, does not finish in time, or Ctrl-C is pressed (found
// "interrupted"; the command line then exits with 130), or when what it sends is not a sound
// mesh (counts beyond the limits, indices outside the arrays).
ImportedMesh run_sandboxed(const std::string& path, const std::function<ImportedMesh()>& import,
                           int timeout_seconds = kImportTimeoutSeconds,
                           int64_t memory_bytes = kImportMemoryBytes);

// The same, the child being another program: `program` (a path, or a name looked up in PATH)
// run with `arguments` and, after them, the number of the file descriptor it must answer on
// through answer_as_child. This is how assimp is run: only raystep-mesh-import links it
// (scene/mesh_import.hpp).
ImportedMesh run_program_sandboxed(const std::string& path, const std::string& program,
                                   const std::vector<std::string>& arguments,
                                   int timeout_seconds = kImportTimeoutSeconds,
                                   int64_t memory_bytes = kImportMemoryBytes);

// The child's side: limits the process to `memory_bytes` more than it has, sends the mesh
// `import` returns, or its error, through `fd`, and ends the process.
[[noreturn]] void answer_as_child(int fd, const std::string& path,
                                  const std::function<ImportedMesh()>& import,
                                  int64_t memory_bytes = kImportMemoryBytes);

}  // namespace raystep
