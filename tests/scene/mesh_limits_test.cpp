// A mesh file is checked before the importer runs: counts against the limits,
// numbers for being finite and in range, and the importer itself runs with a memory limit
// and stops on Ctrl-C. Every file here is tiny and written at test time.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "assimp_import.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/mesh_import.hpp"
#include "scene/sandbox.hpp"
#include "support/paths.hpp"
#include "support/sanitizer.hpp"

namespace raystep {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = test::output_dir("mesh_limits_" + name) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The InputError of importing `path` in this process, with at most `max_triangles`.
InputError import_error(const std::string& path, int64_t max_triangles = 1000) {
  try {
    import_mesh_in_process(path, max_triangles);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was imported";
  return InputError(path, "", "", "");
}

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(mesh_limits, obj_triangles_are_counted_before_import_with_their_line) {
  // A triangle, then a pentagon (three triangles): the fourth triangle is on line 7.
  const std::string path =
      write_file("many.obj", std::string(kQuad) + "v 2 2 0\nf 1 2 3\nf 1 3 4 2 5\n");
  const InputError e = import_error(path, 3);
  EXPECT_EQ(e.place(), "line 7");
  EXPECT_NE(e.expected().find("at most 3 triangles"), std::string::npos);
  EXPECT_NO_THROW(import_mesh_in_process(path, 4));
}

TEST(mesh_limits, obj_numbers_must_be_finite_and_in_range) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"vt inf 0.5\n", "texture coordinate"}, {"vt 0.5 nan\n", "texture coordinate"},
      {"vt 2e6 0\n", "texture coordinate"},   {"vn 0 0 nan\n", "normal"},
      {"vn 0 0 1e400\n", "normal"},           {"v 0 -inf 0\n", "coordinate"},
      {"v 0 0 2e9\n", "coordinate"}};
  for (const auto& [line, what] : cases) {
    SCOPED_TRACE(line);
    const std::string path = write_file("bad.obj", std::string(kQuad) + line + "f 1 2 3\n");
    const InputError e = import_error(path);
    EXPECT_EQ(e.place(), "line 5");
    EXPECT_NE(e.expected().find(what), std::string::npos) << e.what();
  }
}

TEST(mesh_limits, values_are_checked_after_import_in_every_format) {
  // An ASCII PLY with a texture coordinate of infinity: found in what assimp gives back.
  const std::string path = write_file(
      "uv.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "property float s\nproperty float t\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 0 0\n1 0 0 inf 0\n0 1 0 0 1\n3 0 1 2\n");
  const InputError e = import_error(path);
  EXPECT_EQ(e.place().rfind("vertex ", 0), 0u) << e.what();
  EXPECT_NE(e.expected().find("texture coordinate"), std::string::npos) << e.what();
}

TEST(mesh_limits, ply_and_off_headers_are_read_for_their_counts) {
  const std::string ply_head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2000\nproperty list uchar int vertex_indices\nend_header\n";
  const InputError many = import_error(write_file("many.ply", ply_head), 1000);
  EXPECT_EQ(many.place(), "the header");
  EXPECT_NE(many.expected().find("at most 1000 triangles"), std::string::npos);
  // Counts a file of its size cannot hold: a lie, refused before anything is reserved.
  const InputError lie = import_error(write_file("lie.ply", ply_head), 100000);
  EXPECT_NE(lie.expected().find("can hold"), std::string::npos) << lie.what();
  const InputError off = import_error(write_file("many.off", "OFF\n# a comment\n3 5000 0\n"), 1000);
  EXPECT_EQ(off.place(), "the header");
}

// Found by the mesh-import fuzzer: assimp reads an OFF file without its keyword too, trusts its
// counts, and aborts when the faces are not there. Both spellings are checked before it runs.
TEST(mesh_limits, off_counts_are_checked_with_or_without_the_keyword) {
  for (const std::string text : {"\n3 5\n5 \n", "OFF\n3 5 0\n0 0 0\n"}) {
    SCOPED_TRACE(text);
    const InputError e = import_error(write_file("lying.off", text), 1000);
    EXPECT_EQ(e.place(), "the header");
    EXPECT_NE(e.expected().find("can hold"), std::string::npos) << e.what();
  }
  // Found by the fuzzer as well: a vertex that is no number, a count cut by a NUL byte, and a
  // face naming a vertex that is not there. Each is refused at its line.
  const std::pair<std::string, std::string> bodies[] = {
      {std::string("OFF\n3 1 0\n0 0 0\n1 0 .3ds1 0\n3 0 1 2\n"), "line 4"},
      {std::string("OFF\n3 1\0v 0  00\nv 1 4 0\n\n 0\n3 0 1 2\n", 30), "line 2"},
      {std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "line 6"},
      {std::string("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "the header"},
  };
  for (const auto& [text, place] : bodies) {
    const InputError e = import_error(write_file("body.off", text), 1000);
    EXPECT_EQ(e.place(), place) << e.what();
  }
  // An honest file without the keyword still imports.
  EXPECT_NO_THROW(import_mesh_in_process(
      write_file("plain.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), 1000));
}

// A 2 GB sparse file that starts like a PLY: its header is read from the first MiB and refused
// before the file is mapped (the mapping brings in every page: seconds, and 2 GB of memory).
TEST(mesh_limits, a_sparse_ply_is_refused_by_its_header_before_it_is_read) {
  const std::string path = write_file("sparse.ply", "ply\nformat binary_little_endian 1.0\n");
  std::filesystem::resize_file(path, int64_t{2} << 30);
  rusage before{};
  ::getrusage(RUSAGE_SELF, &before);
  const InputError e = import_error(path);
  rusage after{};
  ::getrusage(RUSAGE_SELF, &after);
  EXPECT_EQ(e.place(), "the header") << e.what();
  EXPECT_NE(e.found().find("none in the first 1048576 bytes"), std::string::npos) << e.what();
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 256 << 10) << "KiB more at peak: it was read";
  // The same for a header whose counts a file of its size cannot hold.
  const std::string lie = write_file(
      "sparse-lie.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 900000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
      "vertex_indices\nend_header\n");
  std::filesystem::resize_file(lie, int64_t{2} << 30);
  EXPECT_EQ(import_error(lie, 20'000'000).place(), "the header");
  ::getrusage(RUSAGE_SELF, &before);
  EXPECT_LT(before.ru_maxrss - after.ru_maxrss, 256 << 10) << "KiB more at peak: it was read";
}

// The same for an OBJ, which is text: a NUL byte in its first MiB is refused at its line.
TEST(mesh_limits, a_sparse_obj_is_refused_by_its_first_bytes_before_it_is_read) {
  const std::string path = write_file("sparse.obj", std::string(kQuad) + "f 1 2 3\n");
  std::filesystem::resize_file(path, int64_t{2} << 30);
  rusage before{};
  ::getrusage(RUSAGE_SELF, &before);
  const InputError e = import_error(path);
  rusage after{};
  ::getrusage(RUSAGE_SELF, &after);
  EXPECT_EQ(e.place(), "line 6") << e.what();
  EXPECT_EQ(e.found(), "a NUL byte") << e.what();
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 256 << 10) << "KiB more at peak: it was read";
}

TEST(mesh_limits, binary_stl_count_is_read_from_its_header) {
  std::string stl(84, '\0');
  const uint32_t count = 3;
  std::memcpy(stl.data() + 80, &count, 4);
  stl += std::string(50 * count, '\0');
  const InputError e = import_error(write_file("three.stl", stl), 2);
  EXPECT_EQ(e.place(), "the header");
}

TEST(mesh_limits, repeated_corners_are_joined) {
  // Two triangles of an OBJ share an edge: assimp gives six corners, the mesh keeps four.
  const Mesh m =
      import_mesh_in_process(write_file("quad.obj", std::string(kQuad) + "f 1 2 3\nf 1 3 4\n"), 10)
          .mesh;
  EXPECT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0][0], m.triangles[1][0]);
  EXPECT_EQ(m.triangles[0][2], m.triangles[1][1]);
}

TEST(mesh_limits, a_material_library_that_is_a_fifo_is_not_waited_for) {
  const std::string dir = test::output_dir("mesh_limits_mtl");
  ASSERT_EQ(::mkfifo((dir + "/m.mtl").c_str(), 0600), 0);
  std::ofstream(dir + "/m.obj") << "mtllib m.mtl\n" << kQuad << "f 1 2 3\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(import_mesh(dir + "/m.obj", 10, 20).mesh.triangles.size(), 1u);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(mesh_limits, the_importer_has_a_memory_limit_it_names) {
  if (test::kAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer aborts on a failed allocation instead of throwing";
  try {
    run_sandboxed(
        "huge.obj",
        [] {
          std::vector<char> waste(size_t{1} << 30, 1);  // 1 GiB, above the 64 MiB given
          return ImportedMesh{};
        },
        20, int64_t{64} << 20);
    FAIL() << "no limit";
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("memory limit of 64 MiB"), std::string::npos) << e.what();
  }
}

TEST(mesh_limits, ctrl_c_stops_the_importer_at_once) {
  // The interrupt flag cannot be cleared, so this runs in a child of its own.
  EXPECT_EXIT(
      {
        std::thread press([] {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          request_interrupt();
        });
        const auto start = std::chrono::steady_clock::now();
        try {
          run_sandboxed(
              "slow.obj",
              [] {
                std::this_thread::sleep_for(std::chrono::seconds(30));
                return ImportedMesh{};
              },
              60);
        } catch (const InputError& e) {
          press.join();
          const bool quick = std::chrono::steady_clock::now() - start < std::chrono::seconds(5);
          std::_Exit(e.found() == "interrupted" && quick ? 7 : 1);
        }
        std::_Exit(2);
      },
      ::testing::ExitedWithCode(7), "");
}

}  // namespace
}  // namespace raystep
