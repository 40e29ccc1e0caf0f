// raystep's own PLY and OBJ readers (scene/ply_reader.hpp, scene/obj_reader.hpp) against
// assimp on the same files, written here: the same triangles, positions, normals, texture
// coordinates and colours, corner by corner. Then what each refuses, and where it says so.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <random>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "scene/mesh_import.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// A small random mesh of triangles with every per-vertex value, its numbers exact in float.
struct Source {
  std::vector<std::array<float, 11>> vertices;  // x y z nx ny nz u v r g b
  std::vector<std::array<int, 3>> faces;
};

Source random_mesh(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> small(-1000, 1000), byte(0, 255);
  Source s;
  for (int i = 0; i < 40; ++i) {
    std::array<float, 11> v{};
    for (int k = 0; k < 8; ++k) v[k] = float(small(rng)) / 64.0f;
    if (v[3] == 0 && v[4] == 0 && v[5] == 0) v[5] = 1;
    for (int k = 8; k < 11; ++k) v[k] = float(byte(rng));
    s.vertices.push_back(v);
  }
  std::uniform_int_distribution<int> pick(0, 39);
  for (int i = 0; i < 60; ++i) {
    std::array<int, 3> f{pick(rng), pick(rng), pick(rng)};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    s.faces.push_back(f);
  }
  return s;
}

template <class T>
void put(std::string& out, T value, bool big) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  if (big) std::reverse(bytes, bytes + sizeof value);
  out.append(bytes, sizeof value);
}

// The mesh as a PLY, with an element and properties our reader must skip: a vertex's
// "quality" before its normal, a face's "flags" and a list of ints, and an "edge" element
// between the vertices and the faces.
// With `plain`, none of those: the layout most writers use, which the reader takes by a
// faster path (float values, uchar colours, faces of a uchar count and int indices).
std::string ply_of(const Source& s, const std::string& format, bool plain = false) {
  std::string out = "ply\nformat " + format + " 1.0\ncomment written by mesh_readers_test\n";
  out += "element vertex " + std::to_string(s.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (!plain) out += "property double quality\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "property float s\nproperty float t\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!plain) out += "element edge 2\nproperty int vertex1\nproperty int vertex2\n";
  out += "element face " + std::to_string(s.faces.size()) + "\n";
  if (!plain) out += "property uchar flags\n";
  out += "property list uchar int vertex_indices\n";
  if (!plain) out += "property list ushort int extra\n";
  out += "end_header\n";
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  for (const auto& v : s.vertices) {
    if (ascii) {
      for (int k = 0; k < 3; ++k) out += std::to_string(v[k]) + " ";
      if (!plain) out += "0.5 ";
      for (int k = 3; k < 8; ++k) out += std::to_string(v[k]) + " ";
      for (int k = 8; k < 11; ++k) out += std::to_string(int(v[k])) + (k < 10 ? " " : "\n");
    } else {
      for (int k = 0; k < 3; ++k) put(out, v[k], big);
      if (!plain) put(out, 0.5, big);
      for (int k = 3; k < 8; ++k) put(out, v[k], big);
      for (int k = 8; k < 11; ++k) put(out, uint8_t(v[k]), big);
    }
  }
  for (int e = 0; e < (plain ? 0 : 2); ++e) {
    if (ascii)
      out += "0 1\n";
    else
      put(out, int32_t(0), big), put(out, int32_t(1), big);
  }
  for (const auto& f : s.faces) {
    if (ascii) {
      out += (plain ? "3 " : "7 3 ") + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
             std::to_string(f[2]) + (plain ? "\n" : " 2 9 9\n");
    } else {
      if (!plain) put(out, uint8_t(7), big);
      put(out, uint8_t(3), big);
      for (int i : f) put(out, int32_t(i), big);
      if (!plain) put(out, uint16_t(2), big), put(out, int32_t(9), big), put(out, int32_t(9), big);
    }
  }
  return out;
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = test::output_dir(dir) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Corner by corner: the same triangles, in the same order, with the same values.
void expect_same(const ImportedMesh& ours, const ImportedMesh& theirs, bool colors) {
  const Mesh &a = ours.mesh, &b = theirs.mesh;
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.has_normals, b.has_normals);
  EXPECT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.vertex_colors.size(), a.vertices.size() * colors);
  ASSERT_EQ(b.vertex_colors.size(), b.vertices.size() * colors);
  for (size_t t = 0; t < a.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vertex &va = a.vertices[a.triangles[t][k]], &vb = b.vertices[b.triangles[t][k]];
      ASSERT_EQ(va.position, vb.position) << "triangle " << t << " corner " << k;
      ASSERT_EQ(va.uv, vb.uv) << "triangle " << t << " corner " << k;
      // Both unit, from the same floats; assimp may round its own way by a few ulps.
      ASSERT_LT(glm::length(va.normal - vb.normal), 1e-6) << "triangle " << t;
      if (colors) {
        const VertexColor ca = a.vertex_colors[a.triangles[t][k]];
        const VertexColor cb = b.vertex_colors[b.triangles[t][k]];
        ASSERT_LT(glm::length(ca - cb), 1e-6f) << "triangle " << t;
      }
    }
  }
}

TEST(mesh_readers, every_ply_encoding_reads_as_assimp_reads_it) {
  const Source s = random_mesh(7);
  for (const auto& [format, plain] : {std::pair{"ascii", false},
                                      {"binary_little_endian", false},
                                      {"binary_big_endian", false},
                                      {"binary_little_endian", true},
                                      {"binary_big_endian", true}}) {
    SCOPED_TRACE(std::string(format) + (plain ? ", plain" : ""));
    const std::string path =
        write_file("mesh_readers_ply", std::string(format) + ".ply", ply_of(s, format, plain));
    for (const MeshSurfaces surfaces : {MeshSurfaces::ignored, MeshSurfaces::imported}) {
      const ImportedMesh ours = import_mesh(path, 1000, 10, surfaces);
      const ImportedMesh theirs = import_mesh_with_assimp(path, 1000, surfaces);
      expect_same(ours, theirs, surfaces == MeshSurfaces::imported);
      EXPECT_EQ(ours.mesh.triangles.size(), s.faces.size());
      if (surfaces == MeshSurfaces::imported) {
        ASSERT_EQ(ours.materials.size(), 1u);
        ASSERT_EQ(theirs.materials.size(), 1u);
        EXPECT_EQ(ours.materials[0].material.name, theirs.materials[0].material.name);
        EXPECT_EQ(ours.materials[0].material.color, theirs.materials[0].material.color);
      }
    }
  }
}

// An OBJ of every corner form, with negative indices and a polygon; the same mesh written
// with plain indices through assimp.
TEST(mesh_readers, obj_corner_forms_read_as_assimp_reads_them) {
  const std::string head =
      "# every form\no thing\ng part\ns 1\nmtllib none.mtl\nusemtl none\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\nvn 0 0 2\nvn 1 0 0\nvn 0 1 0\n";
  const std::string forms[] = {
      "f 1 2 3\nf 1 3 4\nf 1 2 5\n",
      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\nf 1/1 2/2 5/3\n",
      "f 1//1 2//2 3//1\nf 1//1 3//1 4//3 \nf 1//4 2//4 5//4\n",
      "f 1/1/1 2/2/2 3/3/1\nf -5/-4/-4 -3/-2/-4 -2/-1/-2\nf 1/1/4 2/2/4 5/3/4\n",
  };
  int n = 0;
  for (const std::string& faces : forms) {
    SCOPED_TRACE(faces);
    const std::string path =
        write_file("mesh_readers_obj", "form" + std::to_string(n++) + ".obj", head + faces);
    const ImportedMesh ours = import_mesh(path, 1000);
    const ImportedMesh theirs = import_mesh_with_assimp(path, 1000);
    expect_same(ours, theirs, false);
    EXPECT_EQ(ours.mesh.triangles.size(), 3u);
  }
}

TEST(mesh_readers, polygons_are_fanned_around_their_first_corner) {
  const std::string obj = write_file("mesh_readers_fan", "pentagon.obj",
                                     "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  const std::string ply = write_file(
      "mesh_readers_fan_ply", "pentagon.ply",
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty "
      "float z\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n"
      "0 0 0\n2 0 0\n3 1 0\n1 2 0\n-1 1 0\n5 0 1 2 3 4\n");
  for (const std::string& path : {obj, ply}) {
    const Mesh m = import_mesh(path, 10).mesh;
    using T = std::array<uint32_t, 3>;
    EXPECT_EQ(m.triangles, (std::vector<T>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}})) << path;
  }
}

TEST(mesh_readers, equal_vertices_are_joined_and_zero_normals_computed) {
  // Two triangles that write their shared edge's corners twice (as STL-like files do), with a
  // zero normal on one: four vertices, and normals left for the scene builder to compute.
  const std::string path = write_file(
      "mesh_readers_join", "split.ply",
      "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty "
      "float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 2\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 0\n"
      "3 0 1 2\n3 3 4 5\n");
  const Mesh m = import_mesh(path, 10).mesh;
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles[1][0], 0u);
  EXPECT_EQ(m.triangles[1][1], 2u);
  EXPECT_FALSE(m.has_normals);
}

// ---- What each refuses ----------------------------------------------------------------------

InputError error_of(const std::string& path, int64_t max_triangles = 1000) {
  try {
    import_mesh(path, max_triangles, 10);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was read";
  return InputError(path, "", "", "");
}

const char* kPlyHead =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float "
    "y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";

std::string binary_triangle_body(int third_index, float x = 0.0f) {
  std::string body;
  for (const float v : {x, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(body, v, false);
  for (int f = 0; f < 2; ++f) {
    put(body, uint8_t(3), false);
    for (const int i : {0, 1, third_index}) put(body, int32_t(i), false);
  }
  return body;
}

TEST(mesh_readers, broken_plys_are_refused_at_their_element_and_byte) {
  const std::string dir = "mesh_readers_bad_ply";
  const std::string good = std::string(kPlyHead) + binary_triangle_body(2);
  EXPECT_EQ(import_mesh(write_file(dir, "good.ply", good), 10).mesh.triangles.size(), 2u);

  // Cut in the second face: 36 bytes of vertices, 13 of the first face, then 5 bytes.
  const size_t body = std::strlen(kPlyHead);
  const InputError cut = error_of(write_file(dir, "cut.ply", good.substr(0, good.size() - 8)));
  EXPECT_EQ(cut.place(), "face 1 (byte " + std::to_string(body + 36 + 13 + 5) + ")") << cut.what();
  EXPECT_EQ(cut.found(), "the end of the file");

  const InputError range =
      error_of(write_file(dir, "range.ply", std::string(kPlyHead) + binary_triangle_body(3)));
  EXPECT_EQ(range.place().rfind("face 0 (byte ", 0), 0u) << range.what();
  EXPECT_EQ(range.expected(), "vertex indices from 0 to 2");
  EXPECT_EQ(range.found(), "3");

  const InputError nan = error_of(
      write_file(dir, "nan.ply", std::string(kPlyHead) + binary_triangle_body(2, std::nanf(""))));
  EXPECT_EQ(nan.place(), "vertex 0 (byte " + std::to_string(body + 12) + ")") << nan.what();
  EXPECT_NE(nan.expected().find("position that is finite"), std::string::npos);

  // A header announcing more than the file holds, or more than the limit.
  std::string lie = kPlyHead;
  lie.replace(lie.find("vertex 3"), 8, "vertex 3000");
  const InputError lies = error_of(write_file(dir, "lie.ply", lie + binary_triangle_body(2)));
  EXPECT_EQ(lies.place(), "the header");
  EXPECT_NE(lies.expected().find("can hold"), std::string::npos) << lies.what();
  EXPECT_NE(error_of(write_file(dir, "many.ply", good), 1).expected().find("at most 1 triangles"),
            std::string::npos);

  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
      "float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  const InputError two = error_of(write_file(dir, "two.ply", ascii + "2 0 1\n"));
  EXPECT_EQ(two.place(), "face 0 (line 13)") << two.what();
  EXPECT_EQ(two.expected(), "a face of at least 3 corners");
  const InputError word = error_of(write_file(dir, "word.ply", ascii + "3 0 1 two\n"));
  EXPECT_EQ(word.place(), "face 0 (line 13)") << word.what();
  EXPECT_EQ(word.found(), "\"two\"");
  const InputError typo = error_of(
      write_file(dir, "typo.ply", "ply\nformat ascii 1.0\nproperty flaot x\nend_header\n"));
  EXPECT_EQ(typo.place(), "the header");
}

TEST(mesh_readers, broken_objs_are_refused_at_their_line) {
  const std::string dir = "mesh_readers_bad_obj";
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"f 1 2\n", "a face of at least 3 corners"},
      {"f 1 2 0\n", "a position index from 1 to 3 (or -1 to -3)"},
      {"f 1 2 -4\n", "a position index from 1 to 3 (or -1 to -3)"},
      {"f 1/1 2/2 3/2\n", "a texture coordinate index from 1 to 1 (or -1 to -1)"},
      {"f 1//1 2//1 3//1\n", "a normal index, with such values given before this line"},
      {"f 1/1/1/1 2 3\n", "a corner v, v/vt, v//vn or v/vt/vn of whole numbers"},
      {"f 1 2 x\n", "a corner v, v/vt, v//vn or v/vt/vn of whole numbers"},
      {"v 0 0\n", "3 numbers after the keyword"},
      {"v 0 0 zero\n", "a number: a coordinate"},
  };
  for (const auto& [line, expected] : cases) {
    SCOPED_TRACE(line);
    const InputError e = error_of(write_file(dir, "bad.obj", v + line));
    EXPECT_EQ(e.place(), "line 5") << e.what();
    EXPECT_EQ(e.expected(), expected) << e.what();
  }
}

}  // namespace
}  // namespace raystep
