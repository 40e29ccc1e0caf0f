// --export-vtp writes files that VTK (and so ParaView) reads back, holding what the tree says:
// one line cell per ray (plus the rest of the way past a transparent blocker), one vertex per
// hit point and per blocker, one sphere per sphere tested, one triangle per scene triangle.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "support/paths.hpp"
#include "support/run.hpp"
#include "vtp_file.hpp"

namespace raystep::inspect {
namespace {

namespace fs = std::filesystem;
std::string sh_quote(const std::string& s) { return "'" + s + "'"; }

struct Expected {
  long long rays = 0, hits = 0, blockers = 0, sphere_tests = 0, triangles = 0, lights = 0;
  long long spheres_tested = 0;              // distinct spheres among the tests
  std::set<std::pair<int, int>> node_kinds;  // (id, kind index)
};

Expected expected_from(const std::string& tree_path) {
  std::ifstream in(tree_path);
  const auto t = nlohmann::json::parse(in);
  Expected e;
  const auto& rays = t["pixels"][0]["samples"][0]["rays"];
  std::set<int> distinct;
  const std::vector<std::string> kinds = {"primary", "reflected", "refracted", "shadow"};
  for (const auto& r : rays) {
    e.rays += 1;
    if (r.contains("surface")) e.hits += 1;
    e.sphere_tests += static_cast<long long>(r["traversal"]["spheres_tested"].size());
    for (const auto& test : r["traversal"]["spheres_tested"]) distinct.insert(test[0].get<int>());
    e.node_kinds.insert(
        {r["id"].get<int>(),
         static_cast<int>(std::find(kinds.begin(), kinds.end(), r["kind"].get<std::string>()) -
                          kinds.begin())});
    for (const auto& l : r["lights"]) {
      if (l["feeler"].is_null()) continue;
      e.blockers += static_cast<long long>(l["blockers"].size());
      // Light that got through a transparent blocker goes on to the light: a second segment.
      const auto& tr = l["transmittance"];
      if (!l["blockers"].empty() &&
          std::max({tr[0].get<double>(), tr[1].get<double>(), tr[2].get<double>()}) > 0)
        e.rays += 1;
    }
  }
  e.spheres_tested = static_cast<long long>(distinct.size());
  e.triangles = t["triangle_count"].get<long long>();
  e.lights = static_cast<long long>(t["lights"].size());
  return e;
}

TEST(InspectVtp, FilesReadBackWithTheTreesCounts) {
  const std::string inspect = test::bin_path("raystep-inspect");
  ASSERT_TRUE(fs::exists(inspect));
  const std::string dir = test::output_dir("InspectVtp");
  const std::string tree = dir + "/glass.json";
  auto r = test::run_command(sh_quote(test::bin_path("raystep")) + " trace " +
                             sh_quote(test::source_path("scenes/showcase.json")) +
                             " --stage hierarchies --width 200 --height 150 --pixel 168,90 -o " +
                             sh_quote(tree));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(sh_quote(inspect) + " " + sh_quote(tree) + " --export-vtp " +
                        sh_quote(dir + "/vtp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Expected e = expected_from(tree);
  ASSERT_GT(e.blockers, 0) << "the known tree should have feelers blocked by the glass";
  ASSERT_GT(e.sphere_tests, 0);

  const auto rays = read_vtp(dir + "/vtp/rays.vtp");
  EXPECT_EQ(rays->GetNumberOfCells(), e.rays);
  EXPECT_EQ(rays->GetNumberOfLines(), e.rays);
  vtkDataArray* node = rays->GetCellData()->GetArray("ray_id");
  vtkDataArray* kind = rays->GetCellData()->GetArray("kind");
  ASSERT_NE(node, nullptr);
  ASSERT_NE(kind, nullptr);
  std::set<std::pair<int, int>> seen;
  for (vtkIdType i = 0; i < rays->GetNumberOfCells(); ++i) {
    seen.insert({static_cast<int>(node->GetTuple1(i)), static_cast<int>(kind->GetTuple1(i))});
  }
  EXPECT_EQ(seen, e.node_kinds) << "every ray once, with its kind";
  ASSERT_NE(rays->GetCellData()->GetArray("colors"), nullptr);

  const auto hits = read_vtp(dir + "/vtp/hits.vtp");
  EXPECT_EQ(hits->GetNumberOfCells(), e.hits);
  EXPECT_EQ(hits->GetNumberOfVerts(), e.hits);
  ASSERT_NE(hits->GetPointData()->GetArray("normal"), nullptr);

  EXPECT_EQ(read_vtp(dir + "/vtp/blockers.vtp")->GetNumberOfCells(), e.blockers);

  const auto centers = read_vtp(dir + "/vtp/sphere_centers.vtp");
  EXPECT_EQ(centers->GetNumberOfCells(), e.sphere_tests);
  ASSERT_NE(centers->GetPointData()->GetArray("radius"), nullptr);
  ASSERT_NE(centers->GetPointData()->GetArray("hit"), nullptr);
  const auto spheres = read_vtp(dir + "/vtp/spheres.vtp");
  ASSERT_GT(spheres->GetNumberOfCells(), 0);
  EXPECT_EQ(spheres->GetNumberOfCells() % e.spheres_tested, 0)
      << "the same tessellation for every sphere tested, once each";
  EXPECT_EQ(spheres->GetNumberOfPoints() % e.spheres_tested, 0);
  vtkDataArray* sphere_ids = spheres->GetPointData()->GetArray("sphere");
  ASSERT_NE(sphere_ids, nullptr);
  std::set<int> drawn;
  for (vtkIdType p = 0; p < spheres->GetNumberOfPoints(); ++p)
    drawn.insert(static_cast<int>(sphere_ids->GetTuple1(p)));
  EXPECT_EQ(static_cast<long long>(drawn.size()), e.spheres_tested);

  const auto meshes = read_vtp(dir + "/vtp/meshes.vtp");
  EXPECT_EQ(meshes->GetNumberOfCells(), e.triangles);
  EXPECT_EQ(meshes->GetNumberOfPolys(), e.triangles);

  EXPECT_EQ(read_vtp(dir + "/vtp/lights.vtp")->GetNumberOfCells(), e.lights);
  const auto camera = read_vtp(dir + "/vtp/camera.vtp");
  EXPECT_EQ(camera->GetNumberOfVerts(), 1);  // the eye
  EXPECT_EQ(camera->GetNumberOfLines(), 5);  // four frustum edges and the screen's outline
}

}  // namespace
}  // namespace raystep::inspect
