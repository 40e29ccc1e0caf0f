#include "export_vtp.hpp"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <system_error>

#include "core/error.hpp"
#include "core/output_target.hpp"
#include "core/temp_file.hpp"
#include "layers.hpp"
#include "ray_numbers.hpp"
#include "vtm_index.hpp"

namespace raystep::inspect {

namespace {

// The blocks of the index, in order: its name in ParaView, and its file.
struct BlockFile {
  const char* name;
  const char* file;
};
constexpr BlockFile kBlocks[] = {
    {"rays", "rays.vtp"},
    {"hits", "hits.vtp"},
    {"blockers", "blockers.vtp"},
    {"spheres", "spheres.vtp"},
    {"sphere_centers", "sphere_centers.vtp"},
    {"meshes", "meshes.vtp"},
    {"camera", "camera.vtp"},
    {"lights", "lights.vtp"},
};

vtkSmartPointer<vtkIntArray> constant_ints(const char* name, int value, vtkIdType count) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(count);
  a->FillValue(value);
  return a;
}

vtkSmartPointer<vtkDoubleArray> doubles(const char* name, int components) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

// The pixel that a layer of one pixel belongs to, on every point or cell, so that ParaView
// can threshold one pixel out of a region; and the layers' "node" named as the ray's id.
void mark_pixel(vtkDataSetAttributes* data, const PixelTree& pixel, vtkIdType count) {
  if (vtkDataArray* node = data->GetArray("node")) node->SetName("ray_id");
  data->AddArray(constant_ints("pixel_x", pixel.x, count));
  data->AddArray(constant_ints("pixel_y", pixel.y, count));
}

vtkSmartPointer<vtkPolyData> appended(const std::vector<vtkSmartPointer<vtkPolyData>>& parts) {
  if (parts.size() == 1) return parts.front();
  vtkNew<vtkAppendPolyData> append;
  for (const auto& p : parts) append->AddInputData(p);
  append->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(append->GetOutput());
  return out;
}

vtkSmartPointer<vtkStringArray> names_array(const char* name,
                                            const std::vector<std::string>& names) {
  auto a = vtkSmartPointer<vtkStringArray>::New();
  a->SetName(name);
  for (const auto& n : names) a->InsertNextValue(n);
  return a;
}

// One pixel's rays as the view draws them (rays_polydata), with the numbers of each ray
// (ray_numbers.hpp) on its cells. A feeler that went on past a transparent blocker is two
// cells; `segment` tells them apart (0, then 1), so that sums over segment 0 count each ray once.
vtkSmartPointer<vtkPolyData> pixel_rays(const PixelTree& pixel, const Drawing& d) {
  auto pd = rays_polydata(d, pixel);
  const auto cells = static_cast<vtkIdType>(d.segments.size());
  std::vector<std::vector<RayNumbers>> numbers;
  for (const Sample& s : pixel.samples)
    numbers.push_back(ray_numbers(s, static_cast<int>(pixel.samples.size())));
  auto segment = constant_ints("segment", 0, cells), parent = constant_ints("parent", -1, cells);
  auto color = doubles("ray_color", 3), weight = doubles("weight", 1), t = doubles("t", 1),
       contribution = doubles("contribution", 3), own = doubles("own_contribution", 3);
  for (vtkIdType i = 0; i < cells; ++i) {
    const Segment& s = d.segments[i];
    if (i > 0 && d.segments[i - 1].node == s.node) segment->SetValue(i, 1);
    parent->SetValue(i, pixel.samples[s.node.sample].rays[s.node.id].start.parent);
    const RayNumbers& n = numbers[s.node.sample][s.node.id];
    color->InsertNextTuple3(n.color.r, n.color.g, n.color.b);
    weight->InsertNextValue(n.weight);
    t->InsertNextValue(n.t);
    contribution->InsertNextTuple3(n.contribution.r, n.contribution.g, n.contribution.b);
    own->InsertNextTuple3(n.own_contribution.r, n.own_contribution.g, n.own_contribution.b);
  }
  vtkCellData* data = pd->GetCellData();
  mark_pixel(data, pixel, cells);
  const std::initializer_list<vtkDataArray*> numbers_arrays = {segment, parent,       color, weight,
                                                               t,       contribution, own};
  for (vtkDataArray* a : numbers_arrays) data->AddArray(a);
  return pd;
}

// Each sphere the rays tested, once, however many tests it had: a region's rays test the same
// spheres again and again, and one surface per test would make the file grow with the region.
// Point data: radius (the scalars), sphere, level, tests, hits (how many tests, how many hit).
vtkSmartPointer<vtkPolyData> tested_spheres(const TreeFile& tree) {
  std::map<uint32_t, std::pair<int, int>> counts;  // sphere -> (tests, hits)
  for (const PixelTree& p : tree.pixels) {
    for (const SphereVisit& v : sphere_visits(p, Filter{}, std::nullopt)) {
      if (v.sphere >= tree.spheres.size()) continue;
      auto& [tests, hits] = counts[v.sphere];
      tests += 1;
      hits += v.hit ? 1 : 0;
    }
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  auto radius = doubles("radius", 1);
  vtkNew<vtkIntArray> sphere, level, tests, hits;
  sphere->SetName("sphere");
  level->SetName("level");
  tests->SetName("tests");
  hits->SetName("hits");
  for (const auto& [id, c] : counts) {
    const TreeSphere& s = tree.spheres[id];
    const vtkIdType p = points->InsertNextPoint(s.center.x, s.center.y, s.center.z);
    verts->InsertNextCell(1, &p);
    radius->InsertNextValue(s.radius);
    sphere->InsertNextValue(static_cast<int>(id));
    level->InsertNextValue(s.level);
    tests->InsertNextValue(c.first);
    hits->InsertNextValue(c.second);
  }
  vtkNew<vtkPolyData> centers;
  centers->SetPoints(points);
  centers->SetVerts(verts);
  centers->GetPointData()->SetScalars(radius);
  for (vtkDataArray* a : {sphere.Get(), level.Get(), tests.Get(), hits.Get()})
    centers->GetPointData()->AddArray(a);
  return sphere_surfaces(centers, 8);
}

// Every pixel's layers, each point or cell marked with its pixel.
struct PixelLayers {
  vtkSmartPointer<vtkPolyData> rays, hits, blockers, sphere_tests;
};

PixelLayers every_pixel(const TreeFile& tree, const Scene& scene) {
  // One length for the misses of every pixel, so that a bundle's open rays end together.
  Lengths lengths;
  lengths.miss = 0;
  for (const PixelTree& p : tree.pixels) {
    const Lengths l = lengths_for(p, scene);
    if (l.miss > lengths.miss) lengths = l;
  }
  std::vector<vtkSmartPointer<vtkPolyData>> rays, hits, blockers, tests;
  for (const PixelTree& p : tree.pixels) {
    const Drawing d = draw_pixel(p, scene, Filter{}, lengths);
    rays.push_back(pixel_rays(p, d));
    hits.push_back(hits_polydata(d, p));
    mark_pixel(hits.back()->GetPointData(), p, hits.back()->GetNumberOfPoints());
    blockers.push_back(blockers_polydata(d));
    mark_pixel(blockers.back()->GetPointData(), p, blockers.back()->GetNumberOfPoints());
    tests.push_back(sphere_centers(tree, sphere_visits(p, Filter{}, std::nullopt)));
    mark_pixel(tests.back()->GetPointData(), p, tests.back()->GetNumberOfPoints());
  }
  PixelLayers out{appended(rays), appended(hits), appended(blockers), appended(tests)};
  // The names of the integer codes, as field data: ParaView lists them with the file.
  vtkFieldData* field = out.rays->GetFieldData();
  field->AddArray(names_array("kind_names", ray_kind_names()));
  field->AddArray(names_array("style_names", names_in(kStyleNames)));
  return out;
}

// A file written to its temporary name, waiting for the rename.
struct PendingFile {
  std::string path;
  std::unique_ptr<TempFile> temp;
};

PendingFile write_text(const std::filesystem::path& path, const std::string& text) {
  PendingFile f{path.string(), std::make_unique<TempFile>(path.string())};
  std::ofstream out(f.temp->path(), std::ios::binary | std::ios::trunc);
  errno = 0;
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) {
    const std::string why = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    throw InputError(f.path, "", "a file that can be written", "an error while writing it" + why);
  }
  return f;
}

// VTK writes the file into a string, and the string is written here: VTK 9.1's writer crashes
// (a bad free in vtkXMLPolyDataWriter::DeletePositionArrays) when the disk refuses a write, so
// the file itself is left to code that checks every write.
PendingFile write_vtp(const std::filesystem::path& path, vtkPolyData* data) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  // zlib, which every VTK reader knows, at its fastest level: a 64x64 region's 3.4 million
  // sphere tests take 5 s instead of 18 s at the default level, for a 44 MB export, not 36 MB.
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  if (writer->Write() != 1) {
    throw InputError(path.string(), "", "poly data that VTK can write",
                     "an error while writing it");
  }
  return write_text(path, writer->GetOutputString());
}

}  // namespace

VtpExport export_vtp(const std::string& folder, const TreeFile& tree, const Scene& scene) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("command line", "--export-vtp", "a folder that can be created",
                     "\"" + folder + "\"");
  }
  const std::filesystem::path dir(folder);
  // Every file is asked for first, so a symlink or a device planted under one of the names
  // stops the export before anything is written (core/output_target.hpp).
  for (const BlockFile& b : kBlocks)
    check_output_target("--export-vtp", (dir / b.file).string(), {});
  check_output_target("--export-vtp", (dir / kVtmName).string(), {});

  const PixelLayers layers = every_pixel(tree, scene);
  const vtkSmartPointer<vtkPolyData> data[] = {layers.rays,
                                               layers.hits,
                                               layers.blockers,
                                               tested_spheres(tree),
                                               layers.sphere_tests,
                                               mesh_polydata(scene),
                                               camera_polydata(tree.camera),
                                               lights_polydata(tree)};
  static_assert(std::size(data) == std::size(kBlocks));

  // Nothing appears under its name until every file is complete: a failure on the way removes
  // the temporary files already written (~TempFile), and the index comes last, so it never
  // lists a file that is not there.
  VtpExport out;
  std::vector<PendingFile> pending;
  std::vector<VtmBlock> blocks;
  for (size_t i = 0; i < std::size(kBlocks); ++i) {
    pending.push_back(write_vtp(dir / kBlocks[i].file, data[i]));
    out.files.push_back({pending.back().path, static_cast<long long>(data[i]->GetNumberOfCells())});
    blocks.push_back({kBlocks[i].name, kBlocks[i].file});
  }
  pending.push_back(write_text(dir / kVtmName, vtm_index_text(blocks)));
  out.index = pending.back().path;
  for (PendingFile& f : pending) f.temp->commit();
  return out;
}

}  // namespace raystep::inspect
