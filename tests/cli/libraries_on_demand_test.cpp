// The large libraries a run seldom needs are not linked into raystep's programs but loaded
// when a run needs them (docs/architecture.md, "the third-party libraries"): OpenImageIO and
// Embree as modules (core/loadable_module.hpp), assimp in the child program
// raystep-mesh-import (scene/mesh_import.hpp). Linked, they cost every run their memory and
// their loading time (docs/experiments.md, section 4).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

using test::bin_path;
using test::output_dir;
using test::run_command;
using test::shell_quote;

// The shared libraries a program names in its dynamic section (what the loader loads first).
std::string needed_libraries(const std::string& program) {
  const auto r = run_command("readelf -d " + shell_quote(bin_path(program)) + " | grep NEEDED");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.output;
}

TEST(libraries_on_demand, no_program_a_user_runs_links_openimageio_embree_or_assimp) {
  for (const char* program : {"raystep", "raystep-student"}) {
    const std::string needed = needed_libraries(program);
    EXPECT_NE(needed.find("libtbb"), std::string::npos) << program << ":\n" << needed;
    for (const char* library : {"libOpenImageIO", "libembree", "libassimp"})
      EXPECT_EQ(needed.find(library), std::string::npos) << program << " links " << library;
  }
  // The child that runs assimp does link it.
  EXPECT_NE(needed_libraries("raystep-mesh-import").find("libassimp"), std::string::npos);
}

// A one-triangle OFF file: a format raystep's own readers leave to assimp.
std::string write_off_scene(const std::string& dir) {
  std::ofstream(dir + "/triangle.off") << "OFF\n3 1 0\n-1 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir + "/scene.json") << R"({
  "format": "raystep-scene",
  "version": 1,
  "camera": { "position": [0, 0.3, 3], "look_at": [0, 0.3, 0], "width": 16, "height": 12 },
  "lights": [ { "name": "l", "type": "omni", "position": [0, 2, 3], "intensity": [1, 1, 1] } ],
  "materials": [ { "name": "white", "color": [1, 1, 1] } ],
  "objects": [ { "name": "t", "mesh": { "file": "triangle.off" }, "material": "white" } ]
})";
  return dir + "/scene.json";
}

TEST(libraries_on_demand, an_off_mesh_is_imported_through_raystep_mesh_import) {
  const std::string dir = output_dir("libraries_on_demand_off");
  const std::string scene = write_off_scene(dir);
  const auto ok = run_command(shell_quote(bin_path("raystep")) + " render " + shell_quote(scene) +
                              " -o " + shell_quote(dir + "/ok.png"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  // The triangle was found: only a hit sends shadow rays.
  EXPECT_EQ(ok.output.find(" 0 shadow rays"), std::string::npos) << ok.output;

  // Without the child program the mesh cannot be read, and the message says why and where.
  const auto missing = run_command("RAYSTEP_MESH_IMPORTER=" + shell_quote(dir + "/nowhere") + " " +
                                   shell_quote(bin_path("raystep")) + " render " +
                                   shell_quote(scene) + " -o " + shell_quote(dir + "/no.png"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("triangle.off"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("raystep-mesh-import"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::ifstream(dir + "/no.png").good());
}

}  // namespace
}  // namespace raystep
