// Meshes come from files in every format the issue names: OBJ, PLY, OFF, STL (written here,
// tiny) and 3DS (glmark2's cube), plus the Stanford bunny; all through the sandboxed import.
#include "scene/mesh_import.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// A unit tetrahedron, four faces.
const char* kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
const char* kOff = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* kPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* kStl =
    "solid t\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "endsolid t\n";

TEST(mesh_import, every_named_format_gives_the_tetrahedron) {
  const std::string dir = test::output_dir("mesh_import");
  for (const auto& [ext, text] :
       {std::pair{".obj", kObj}, {".off", kOff}, {".ply", kPly}, {".stl", kStl}}) {
    SCOPED_TRACE(ext);
    const std::string path = dir + "/tetra" + ext;
    std::ofstream(path) << text;
    const Mesh m = import_mesh(path, 1000).mesh;
    EXPECT_EQ(m.triangles.size(), 4u);
    EXPECT_GE(m.vertices.size(), 4u);
    double volume = 0;  // signed volume by the divergence theorem: 1/6 for outward winding
    for (const auto& t : m.triangles) {
      volume += glm::dot(m.vertices[t[0]].position,
                         glm::cross(m.vertices[t[1]].position, m.vertices[t[2]].position)) /
                6.0;
    }
    EXPECT_NEAR(std::abs(volume), 1.0 / 6.0, 1e-6);
  }
}

TEST(mesh_import, three_ds_and_the_bunny) {
  const Mesh cube = import_mesh("/usr/share/glmark2/models/cube.3ds", 1000000).mesh;
  EXPECT_EQ(cube.triangles.size(), 12u);
  const Mesh bunny = import_mesh("/usr/share/glmark2/models/bunny.obj", 1000000).mesh;
  EXPECT_EQ(bunny.triangles.size(), 69666u);
  EXPECT_FALSE(bunny.has_normals);  // the file has none: the scene builder computes them
}

TEST(mesh_import, sandbox_and_in_process_agree) {
  const Mesh a = import_mesh("/usr/share/glmark2/models/cube.3ds", 1000).mesh;
  const Mesh b = import_mesh_in_process("/usr/share/glmark2/models/cube.3ds", 1000).mesh;
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (size_t i = 0; i < a.vertices.size(); ++i)
    EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
}

TEST(mesh_import, too_many_triangles_is_refused) {
  EXPECT_THROW(import_mesh("/usr/share/glmark2/models/bunny.obj", 1000), InputError);
}

}  // namespace
}  // namespace raystep
