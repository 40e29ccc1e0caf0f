// --export-vtp writes every pixel of a tree, each ray with its numbers, and an index that
// ParaView opens in one go. Read back with VTK's own readers and checked against the tree files
// (read here as plain JSON) and against what the numbers mean: a primary ray weighs 1, a
// mirror's ray weighs the mirror's Kr, t is the distance to the hit point, and the rays' own
// parts of a pixel add up to the pixel.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "render/ray_observer.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"
#include "vtp_file.hpp"

namespace raystep::inspect {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::shell_quote;

std::string raystep_cmd() { return shell_quote(test::bin_path("raystep")); }
std::string inspect_cmd() { return shell_quote(test::bin_path("raystep-inspect")); }

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

using test::read_all;

std::vector<std::string> names_in_folder(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A ray of the export, named as its cells name it.
struct RayKey {
  int x, y, sample, id;
  auto operator<=>(const RayKey&) const = default;
};

// The rays of the tree files, by key, and each pixel's value.
struct TreeRays {
  std::map<RayKey, json> rays;
  std::map<std::pair<int, int>, json> values;
  std::map<std::pair<int, int>, int> samples;
  std::map<std::array<int, 3>, json> sample_colors;  // (x, y, sample) -> colour
};

void add_tree(TreeRays& t, const json& tree) {
  for (const auto& p : tree["pixels"]) {
    const int x = p["pixel"][0], y = p["pixel"][1];
    t.values[{x, y}] = p["value"];
    t.samples[{x, y}] = static_cast<int>(p["samples"].size());
    for (size_t s = 0; s < p["samples"].size(); ++s) {
      t.sample_colors[{x, y, static_cast<int>(s)}] = p["samples"][s]["color"];
      for (const auto& r : p["samples"][s]["rays"])
        t.rays[{x, y, static_cast<int>(s), r["id"].get<int>()}] = r;
    }
  }
}

double sample_color(const TreeRays& t, int x, int y, int sample, int channel) {
  return t.sample_colors.at({x, y, sample})[channel].get<double>();
}

double length(const json& a, const json& b) {
  const double dx = a[0].get<double>() - b[0].get<double>(),
               dy = a[1].get<double>() - b[1].get<double>(),
               dz = a[2].get<double>() - b[2].get<double>();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

vtkDataArray* cell_array(vtkPolyData* pd, const char* name) {
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

RayKey key_of(vtkPolyData* rays, vtkIdType i) {
  auto at = [&](const char* name) {
    return static_cast<int>(rays->GetCellData()->GetArray(name)->GetTuple1(i));
  };
  return {at("pixel_x"), at("pixel_y"), at("sample"), at("ray_id")};
}

// Sum of a 3-component cell array over the cells that start a ray (segment 0), by pixel.
std::map<std::pair<int, int>, std::array<double, 3>> sums_by_pixel(vtkPolyData* rays,
                                                                   const char* name) {
  std::map<std::pair<int, int>, std::array<double, 3>> out;
  vtkDataArray* a = cell_array(rays, name);
  vtkDataArray* segment = cell_array(rays, "segment");
  for (vtkIdType i = 0; i < rays->GetNumberOfCells(); ++i) {
    if (segment->GetTuple1(i) != 0) continue;
    const RayKey k = key_of(rays, i);
    auto& sum = out[{k.x, k.y}];
    for (int c = 0; c < 3; ++c) sum[c] += a->GetComponent(i, c);
  }
  return out;
}

// Lesson 3's mirror (Kr 0.8) at stage reflection: a 2x2 region whose primary rays hit the
// mirror, each reflected twice, plus a pixel traced by the inspector itself (--trace-pixel).
TEST(InspectExport, EveryPixelOfARegionAndTheTracedOneWithTheirNumbers) {
  const std::string dir = test::output_dir("InspectExport.EveryPixel");
  const std::string scene = shell_quote(test::source_path("lessons/03-reflection/scene.json"));
  const std::string common = " --stage reflection --width 40 --height 30 ";
  const std::string region = dir + "/region.json", extra = dir + "/extra.json";
  auto r = test::run_command(raystep_cmd() + " trace " + scene + common +
                             "--region 20,10,21,11 -o " + shell_quote(region));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(raystep_cmd() + " trace " + scene + common + "--pixel 3,25 -o " +
                        shell_quote(extra));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(inspect_cmd() + " " + shell_quote(region) +
                        " --trace-pixel 3,25 --export-vtp " + shell_quote(dir + "/vtp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  TreeRays expected;
  const json tree = read_json(region);
  add_tree(expected, tree);
  add_tree(expected, read_json(extra));  // what the inspector's own trace of 3,25 must equal
  ASSERT_EQ(expected.values.size(), 5u);

  const auto rays = read_vtp(dir + "/vtp/rays.vtp");
  ASSERT_EQ(rays->GetNumberOfCells(), static_cast<vtkIdType>(expected.rays.size()))
      << "one cell per ray of the five pixels (no feelers at stage reflection)";

  // The kinds' names, in the engine's order, as field data; each cell's kind indexes them.
  auto* names = vtkStringArray::SafeDownCast(rays->GetFieldData()->GetAbstractArray("kind_names"));
  ASSERT_NE(names, nullptr);
  const std::vector<std::string> engine_names = ray_kind_names();
  ASSERT_EQ(names->GetNumberOfValues(), static_cast<vtkIdType>(engine_names.size()));
  for (size_t k = 0; k < engine_names.size(); ++k)
    EXPECT_EQ(names->GetValue(static_cast<vtkIdType>(k)), engine_names[k]);

  const auto& materials = tree["materials"];
  vtkDataArray *kind = cell_array(rays, "kind"), *weight = cell_array(rays, "weight"),
               *t = cell_array(rays, "t"), *color = cell_array(rays, "ray_color"),
               *generation = cell_array(rays, "generation"), *parent = cell_array(rays, "parent"),
               *segment = cell_array(rays, "segment"),
               *contribution = cell_array(rays, "contribution");
  std::set<RayKey> seen;
  int mirror_rays = 0, hits = 0, misses = 0;
  for (vtkIdType i = 0; i < rays->GetNumberOfCells(); ++i) {
    const RayKey k = key_of(rays, i);
    ASSERT_TRUE(expected.rays.count(k)) << k.x << "," << k.y << " ray " << k.id;
    EXPECT_TRUE(seen.insert(k).second) << "ray " << k.id << " twice";
    const json& ray = expected.rays[k];
    EXPECT_EQ(segment->GetTuple1(i), 0);
    EXPECT_EQ(names->GetValue(static_cast<vtkIdType>(kind->GetTuple1(i))),
              ray["kind"].get<std::string>());
    EXPECT_EQ(generation->GetTuple1(i), ray["generation"].get<int>());
    EXPECT_EQ(parent->GetTuple1(i), ray["parent"].get<int>());
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(color->GetComponent(i, c), ray["color"][c].get<double>(), 1e-12);

    if (ray["kind"] == "primary") {
      EXPECT_EQ(weight->GetTuple1(i), 1.0);
      // A primary ray's colour is its sample's, and the one sample is all of its pixel.
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(contribution->GetComponent(i, c), sample_color(expected, k.x, k.y, 0, c),
                    1e-12);
    }
    if (ray["kind"] == "reflected" && ray["generation"] == 1) {
      // It left its parent's surface, whose material's Kr weighs it (air: no attenuation).
      const json& from = expected.rays[{k.x, k.y, k.sample, ray["parent"].get<int>()}];
      const double kr = materials[from["surface"]["material"].get<int>()]["kr"];
      EXPECT_NEAR(weight->GetTuple1(i), kr, 1e-12);
      if (kr == 0.8) ++mirror_rays;
    }
    if (ray.contains("surface")) {
      ++hits;
      const double d = length(ray["surface"]["point"], ray["origin"]);
      EXPECT_NEAR(t->GetTuple1(i), d, 1e-9 * std::max(1.0, d));
      EXPECT_GT(t->GetTuple1(i), 0);
    } else {
      ++misses;
      EXPECT_EQ(t->GetTuple1(i), -1.0) << "a miss has no t";
    }
  }
  EXPECT_EQ(seen.size(), expected.rays.size());
  EXPECT_GE(mirror_rays, 4) << "the region's primary rays should hit the mirror";
  EXPECT_GT(hits, 0);
  EXPECT_GT(misses, 0) << "the pixel traced at 3,25 should reflect into the sky";

  // Each pixel's rays' own parts add up to its colour (the value, a float, to its precision).
  for (const auto& [pixel, sum] : sums_by_pixel(rays, "own_contribution")) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(sum[c], sample_color(expected, pixel.first, pixel.second, 0, c), 1e-12)
          << pixel.first << "," << pixel.second << " channel " << c;
      EXPECT_NEAR(sum[c], expected.values[pixel][c].get<double>(), 1e-6);
    }
  }

  // The index: every file it names is there, and VTK reads it back as eight named blocks.
  const std::string index = dir + "/vtp/ray-tree.vtm";
  const std::string text = read_all(index);
  const std::regex file_attr("file=\"([^\"]+)\"");
  int listed = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), file_attr);
       it != std::sregex_iterator(); ++it, ++listed) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/vtp/" + (*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_EQ(listed, 8);
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(index.c_str());
  reader->Update();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  ASSERT_NE(blocks, nullptr);
  const std::vector<std::string> block_names = {"rays",           "hits",   "blockers", "spheres",
                                                "sphere_centers", "meshes", "camera",   "lights"};
  ASSERT_EQ(blocks->GetNumberOfBlocks(), block_names.size());
  for (unsigned b = 0; b < blocks->GetNumberOfBlocks(); ++b) {
    ASSERT_TRUE(blocks->HasMetaData(b));
    EXPECT_EQ(std::string(blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())),
              block_names[b]);
    EXPECT_NE(vtkPolyData::SafeDownCast(blocks->GetBlock(b)), nullptr) << block_names[b];
  }
  auto* rays_block = vtkPolyData::SafeDownCast(blocks->GetBlock(0));
  ASSERT_NE(rays_block, nullptr);
  EXPECT_EQ(rays_block->GetNumberOfCells(), rays->GetNumberOfCells());
  EXPECT_NE(rays_block->GetCellData()->GetArray("weight"), nullptr);
  auto* meshes_block = vtkPolyData::SafeDownCast(blocks->GetBlock(5));
  ASSERT_NE(meshes_block, nullptr);
  EXPECT_EQ(meshes_block->GetNumberOfCells(), tree["triangle_count"].get<vtkIdType>());
}

// The showcase's glass ball with --aa and shadows: refracted rays inside absorbing glass,
// feelers through transparent blockers (two cells each), four samples per pixel. The numbers
// still add up: each pixel's rays' own parts give its value, its primary rays' contributions too.
TEST(InspectExport, OwnPartsAddUpToEachPixelThroughGlassShadowsAndSamples) {
  const std::string dir = test::output_dir("InspectExport.Glass");
  const std::string tree_path = dir + "/glass.json";
  auto r = test::run_command(raystep_cmd() + " trace " +
                             shell_quote(test::source_path("scenes/showcase.json")) +
                             " --stage hierarchies --width 200 --height 150 --aa --pixel 168,90 "
                             "--pixel 100,75 -o " +
                             shell_quote(tree_path));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(inspect_cmd() + " " + shell_quote(tree_path) + " --export-vtp " +
                        shell_quote(dir + "/vtp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  TreeRays expected;
  const json tree = read_json(tree_path);
  add_tree(expected, tree);
  long long sphere_tests = 0;
  for (const auto& [k, ray] : expected.rays)
    sphere_tests += static_cast<long long>(ray["traversal"]["spheres_tested"].size());

  const auto rays = read_vtp(dir + "/vtp/rays.vtp");
  vtkDataArray* segment = cell_array(rays, "segment");
  vtkDataArray* kind = cell_array(rays, "kind");
  vtkDataArray* weight = cell_array(rays, "weight");
  vtkDataArray* contribution = cell_array(rays, "contribution");
  long long first_segments = 0, continued = 0, refracted = 0;
  std::map<std::pair<int, int>, std::array<double, 3>> primary_sums;
  for (vtkIdType i = 0; i < rays->GetNumberOfCells(); ++i) {
    const RayKey k = key_of(rays, i);
    ASSERT_TRUE(expected.rays.count(k));
    if (segment->GetTuple1(i) == 0) {
      ++first_segments;
    } else {
      ++continued;
      ASSERT_GT(i, 0);
      EXPECT_TRUE(key_of(rays, i - 1) == k) << "the rest of a feeler follows its first part";
      EXPECT_EQ(kind->GetTuple1(i), static_cast<int>(RayKind::shadow));
    }
    EXPECT_DOUBLE_EQ(weight->GetTuple1(i), expected.rays[k]["weight"].get<double>());
    if (kind->GetTuple1(i) == static_cast<int>(RayKind::refracted)) {
      ++refracted;
      EXPECT_LT(weight->GetTuple1(i), 1.0);
    }
    if (kind->GetTuple1(i) == static_cast<int>(RayKind::primary)) {
      for (int c = 0; c < 3; ++c) primary_sums[{k.x, k.y}][c] += contribution->GetComponent(i, c);
      // With --aa a sample counts a quarter.
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(contribution->GetComponent(i, c),
                    sample_color(expected, k.x, k.y, k.sample, c) / 4, 1e-12);
    }
  }
  EXPECT_EQ(first_segments, static_cast<long long>(expected.rays.size())) << "each ray once";
  EXPECT_GT(continued, 0) << "feelers should pass the glass";
  EXPECT_GT(refracted, 0);
  ASSERT_EQ(expected.samples[std::pair(168, 90)], 4);

  for (const auto& [pixel, sum] : sums_by_pixel(rays, "own_contribution")) {
    for (int c = 0; c < 3; ++c) {
      double mean = 0;  // the pixel is the mean of its samples (Tracer::combine)
      for (int s = 0; s < 4; ++s) mean += sample_color(expected, pixel.first, pixel.second, s, c);
      mean /= 4;
      EXPECT_NEAR(sum[c], mean, 1e-12) << pixel.first << "," << pixel.second << " channel " << c;
      EXPECT_NEAR(primary_sums[pixel][c], mean, 1e-12);
      EXPECT_NEAR(sum[c], expected.values[pixel][c].get<double>(), 1e-6);  // a float
    }
  }
  EXPECT_EQ(primary_sums.size(), 2u);

  // Spheres: one vertex per test in sphere_centers, one surface per sphere tested in spheres,
  // whose `tests` add up to the same number.
  const auto centers = read_vtp(dir + "/vtp/sphere_centers.vtp");
  EXPECT_EQ(centers->GetNumberOfCells(), sphere_tests);
  ASSERT_NE(centers->GetPointData()->GetArray("pixel_x"), nullptr);
  const auto spheres = read_vtp(dir + "/vtp/spheres.vtp");
  vtkDataArray* tests = spheres->GetPointData()->GetArray("tests");
  vtkDataArray* sphere = spheres->GetPointData()->GetArray("sphere");
  ASSERT_NE(tests, nullptr);
  ASSERT_NE(sphere, nullptr);
  std::map<int, double> tests_of;  // every point of a sphere's surface carries its count
  for (vtkIdType p = 0; p < spheres->GetNumberOfPoints(); ++p)
    tests_of[static_cast<int>(sphere->GetTuple1(p))] = tests->GetTuple1(p);
  double total = 0;
  for (const auto& [id, n] : tests_of) total += n;
  EXPECT_EQ(total, static_cast<double>(sphere_tests));
}

// A write that fails half-way (here: a file-size limit that the mesh file passes) leaves no file
// behind, not even the ones already complete, and an earlier export stays as it was.
TEST(InspectExport, AFailedWriteLeavesNoFileBehindAndNamesIt) {
  const std::string dir = test::output_dir("InspectExport.Failure");
  const std::string tree = dir + "/t.json", out = dir + "/vtp";
  auto r = test::run_command(raystep_cmd() + " trace " +
                             shell_quote(test::source_path("lessons/03-reflection/scene.json")) +
                             " --stage reflection --width 40 --height 30 --region 20,10,21,11 -o " +
                             shell_quote(tree));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 20 KiB: the rays fit, the lesson's 1624 triangles (about 29 KB) do not. An ignored SIGXFSZ
  // turns the limit into a failed write (EFBIG) instead of killing the program.
  const std::string limited = "bash -c " + shell_quote("trap \"\" XFSZ; ulimit -f 20; exec " +
                                                       test::bin_path("raystep-inspect") + " " +
                                                       tree + " --export-vtp " + out);
  r = test::run_command(limited);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(out + "/meshes.vtp: expected a file that can be written"),
            std::string::npos)
      << r.output;
  ASSERT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(names_in_folder(out).empty()) << "left behind: " << names_in_folder(out).front();

  r = test::run_command(inspect_cmd() + " " + shell_quote(tree) + " --export-vtp " +
                        shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> all = {"blockers.vtp", "camera.vtp",         "hits.vtp",
                                        "lights.vtp",   "meshes.vtp",         "ray-tree.vtm",
                                        "rays.vtp",     "sphere_centers.vtp", "spheres.vtp"};
  EXPECT_EQ(names_in_folder(out), all);
  const std::string rays_before = read_all(out + "/rays.vtp");
  r = test::run_command(limited);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(names_in_folder(out), all) << "no temporary file left beside the earlier export";
  EXPECT_EQ(read_all(out + "/rays.vtp"), rays_before);
}

}  // namespace
}  // namespace raystep::inspect
