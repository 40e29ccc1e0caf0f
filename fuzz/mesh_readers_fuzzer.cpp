// libFuzzer target: raystep's own PLY and OBJ readers (engine/scene/ply_reader.hpp,
// obj_reader.hpp), in this process with no sandbox: they are our code, so any bytes must give
// a mesh or an InputError, never a crash, a hang or a read out of bounds. The first byte picks
// the reader (even: PLY, odd: OBJ) and, for a PLY, whether colours are read (bit 1). A mesh
// that comes back is checked: every corner names a vertex, every value is within the limits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "fuzz_input_file.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_values.hpp"
#include "scene/obj_reader.hpp"
#include "scene/ply_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool ply = (data[0] & 1) == 0, colors = (data[0] & 2) != 0;
  const raystep::fuzz::FuzzInputFile file(data + 1, size - 1, ply ? ".ply" : ".obj");
  try {
    const raystep::InputFile input(file.path(), "a mesh file", raystep::limits::kMaxMeshFileBytes);
    const raystep::Mesh mesh =
        ply ? raystep::read_ply(input, 100000, colors) : raystep::read_obj(input, 100000);
    if (mesh.triangles.empty() || int64_t(mesh.triangles.size()) > 100000) std::abort();
    for (const auto& t : mesh.triangles) {
      for (const uint32_t i : t) {
        if (i >= mesh.vertices.size()) std::abort();
      }
    }
    for (const auto& v : mesh.vertices) {
      if (!raystep::vertex_values_ok(v, mesh.has_normals, true)) std::abort();
    }
    if (!mesh.vertex_colors.empty() && mesh.vertex_colors.size() != mesh.vertices.size())
      std::abort();
  } catch (const raystep::InputError&) {
  }
  return 0;
}
