// libFuzzer target: a mesh file of any content, in any of the formats we name, must be imported,
// with its materials and vertex colours, or refused with an InputError. The import runs in the
// sandbox (scene/sandbox.hpp), so an importer's own crash or hang becomes an error message;
// this target checks that it does.
//
// The sandbox's child is a fork of this process, so when the importer crashes there,
// libFuzzer's crash handler runs in the child: it writes a crash-* file, but the child's stderr
// is /dev/null and this process goes on as if nothing happened. scripts/fuzz.sh therefore
// counts the files, not the exit code. To see the stack of such a crash, replay the file with
// RAYSTEP_FUZZ_IN_PROCESS=1, which imports without the sandbox.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "fuzz_input_file.hpp"
#include "scene/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  // The first byte picks the format (assimp chooses its reader by the extension).
  static const char* kExtensions[] = {".obj", ".ply", ".off", ".stl", ".3ds"};
  static const bool in_process = std::getenv("RAYSTEP_FUZZ_IN_PROCESS") != nullptr;
  const raystep::fuzz::FuzzInputFile file(data + 1, size - 1, kExtensions[data[0] % 5]);
  try {
    if (in_process) {
      (void)raystep::import_mesh_in_process(file.path(), 100000, raystep::MeshSurfaces::imported);
    } else {
      (void)raystep::import_mesh(file.path(), 100000, 5, raystep::MeshSurfaces::imported);
    }
  } catch (const raystep::InputError&) {
  }
  return 0;
}
