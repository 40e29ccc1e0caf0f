// The files a mesh file names, found by scanning its text before any import
// (scene/mesh_named_files.hpp): an OBJ's material libraries and their texture maps, a glTF's
// buffers and images, each resolved from the mesh file's folder.
#include "scene/mesh_named_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/paths.hpp"

namespace raystep {
namespace {

bool names(const std::vector<std::string>& files, const std::string& path) {
  return std::find(files.begin(), files.end(), path) != files.end();
}

TEST(mesh_named_files, an_obj_names_its_libraries_and_their_maps) {
  const std::string dir = test::output_dir("mesh_named_files_obj");
  std::ofstream(dir + "/a.mtl") << "newmtl a\nKd 1 1 1\n  map_Kd -s 1 1 1 -clamp on wood.png\n"
                                   "bump sub\\bump.png\nmap_d   my alpha.png\n";
  std::ofstream(dir + "/b.mtl") << "newmtl b\r\nMAP_KS shine.jpg\r\n";
  std::ofstream(dir + "/m.obj") << "# mtllib in a comment\nmtllib a.mtl b.mtl\nv 0 0 0\n"
                                   "mtllib none.mtl\nmtllibx not-one.mtl\n";
  const auto files = files_named_by_mesh(dir + "/m.obj");
  for (const std::string named :
       {"a.mtl", "b.mtl", "none.mtl", "wood.png", "sub/bump.png", "my alpha.png", "shine.jpg"}) {
    EXPECT_TRUE(names(files, dir + "/" + named)) << named;
  }
  EXPECT_FALSE(names(files, dir + "/not-one.mtl"));
  EXPECT_FALSE(names(files, dir + "/-s"));
  EXPECT_FALSE(names(files, dir + "/m.obj"));
}

TEST(mesh_named_files, a_gltf_names_its_buffers_and_images_but_not_data_uris) {
  const std::string dir = test::output_dir("mesh_named_files_gltf");
  std::ofstream(dir + "/m.gltf")
      << R"({"buffers": [{"uri": "m.bin", "byteLength": 36}, {"uri":"data:application/octet-stream;base64,AAAA"}],
             "images": [{ "uri" : "tex/base.png" }]})";
  const auto files = files_named_by_mesh(dir + "/m.gltf");
  EXPECT_TRUE(names(files, dir + "/m.bin"));
  EXPECT_TRUE(names(files, dir + "/tex/base.png"));
  EXPECT_EQ(files.size(), 2u);
}

TEST(mesh_named_files, what_cannot_be_read_names_nothing) {
  const std::string dir = test::output_dir("mesh_named_files_none");
  EXPECT_TRUE(files_named_by_mesh(dir + "/missing.obj").empty());
  EXPECT_TRUE(files_named_by_mesh("/dev/zero").empty());
  EXPECT_TRUE(files_named_by_mesh(dir).empty());
  // A line of megabytes is skipped, not held.
  std::ofstream(dir + "/long.obj")
      << "mtllib " << std::string(1 << 20, 'x') << ".mtl\nmtllib ok.mtl\n";
  const auto files = files_named_by_mesh(dir + "/long.obj");
  EXPECT_TRUE(names(files, dir + "/ok.mtl"));
  EXPECT_EQ(files.size(), 1u);
}

}  // namespace
}  // namespace raystep
