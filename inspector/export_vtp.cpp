#include "export_vtp.hpp"

#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <system_error>

#include "core/error.hpp"
#include "core/output_target.hpp"
#include "core/temp_file.hpp"
#include "layers.hpp"

namespace raystep::inspect {

namespace {

ExportedFile write(const std::filesystem::path& path, vtkPolyData* data) {
  TempFile file(path.string());  // renamed into place only when complete
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(file.path().c_str());
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  if (writer->Write() != 1) {
    throw InputError(path.string(), "", "a file that can be written", "an error while writing it");
  }
  file.commit();
  return {path.string(), static_cast<long long>(data->GetNumberOfCells())};
}

}  // namespace

std::vector<ExportedFile> export_vtp(const std::string& folder, const TreeFile& tree,
                                     const PixelTree& pixel, const Scene& scene) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("command line", "--export-vtp", "a folder that can be created",
                     "\"" + folder + "\"");
  }
  const std::filesystem::path dir(folder);
  // Every file is asked for first, so a symlink or a device planted under one of the names
  // stops the export before anything is written (core/output_target.hpp).
  for (const char* name : {"rays.vtp", "hits.vtp", "blockers.vtp", "spheres.vtp",
                           "sphere_centers.vtp", "meshes.vtp", "camera.vtp", "lights.vtp"}) {
    check_output_target("--export-vtp", (dir / name).string(), {});
  }
  const Drawing d = draw_pixel(pixel, scene, Filter{}, lengths_for(pixel, scene));
  std::vector<ExportedFile> out;
  out.push_back(write(dir / "rays.vtp", rays_polydata(d, pixel)));
  out.push_back(write(dir / "hits.vtp", hits_polydata(d, pixel)));
  out.push_back(write(dir / "blockers.vtp", blockers_polydata(d)));
  auto centers = sphere_centers(tree, sphere_visits(pixel, Filter{}, std::nullopt));
  out.push_back(write(dir / "spheres.vtp", sphere_surfaces(centers, 8)));
  out.push_back(write(dir / "sphere_centers.vtp", centers));
  out.push_back(write(dir / "meshes.vtp", mesh_polydata(scene)));
  out.push_back(write(dir / "camera.vtp", camera_polydata(tree.camera)));
  out.push_back(write(dir / "lights.vtp", lights_polydata(tree)));
  return out;
}

}  // namespace raystep::inspect
