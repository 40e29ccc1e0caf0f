// libFuzzer target: a mesh file of any content, in any of the formats we name, must be imported
// or refused with an InputError. The import runs in the sandbox (scene/sandbox.hpp), so an
// importer's own crash or hang becomes an error message; this target checks that it does.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "scene/mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  // The first byte picks the format (assimp chooses its reader by the extension).
  static const char* kExtensions[] = {".obj", ".ply", ".off", ".stl", ".3ds"};
  const std::string path = "/tmp/raystep-fuzz-" + std::to_string(::getpid()) + kExtensions[data[0] % 5];
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    (void)raystep::import_mesh(path, 100000, 5);
  } catch (const raystep::InputError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
