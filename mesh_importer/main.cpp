// raystep-mesh-import: assimp, run by raystep in a child process (scene/sandbox.hpp) for the
// mesh files raystep's own readers do not read (scene/mesh_import.hpp). Not a program for
// people: raystep starts it as
//   raystep-mesh-import PATH MAX_TRIANGLES imported|ignored FD
// and it answers, through the file descriptor FD, with the mesh or the error, in the format
// of answer_as_child.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_file_check.hpp"
#include "scene/sandbox.hpp"

int main(int argc, char** argv) {
  using namespace raystep;
  if (argc != 5) {
    std::cerr << "raystep-mesh-import: raystep runs this program itself, as\n"
                 "  raystep-mesh-import PATH MAX_TRIANGLES imported|ignored FD\n";
    return 2;
  }
  const std::string path = argv[1];
  char* end = nullptr;
  const long long max_triangles = std::strtoll(argv[2], &end, 10);
  const bool counted = *end == '\0' && max_triangles > 0;
  const MeshSurfaces surfaces =
      std::strcmp(argv[3], "imported") == 0 ? MeshSurfaces::imported : MeshSurfaces::ignored;
  const int fd = std::atoi(argv[4]);
  if (!counted || fd < 3) {
    std::cerr << "raystep-mesh-import: bad arguments\n";
    return 2;
  }
  answer_as_child(fd, path, [&] {
    const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
    check_mesh_file(file, max_triangles);
    return import_opened_mesh(file, max_triangles, surfaces);
  });
}
