#pragma once
// --export-vtp DIR: every pixel of the tree -- its rays with their numbers, hit points,
// blockers, tested spheres -- and the scene's meshes, the camera and the lights, as VTK XML poly
// data (.vtp), with a multiblock index (ray-tree.vtm) that ParaView opens in one go
// (docs/inspector.md, "Export for ParaView").
#include <string>
#include <vector>

#include "drawing.hpp"

namespace raystep::inspect {

// The index's name in the export folder.
inline constexpr const char* kVtmName = "ray-tree.vtm";

struct ExportedFile {
  std::string path;
  long long cells = 0;
};

struct VtpExport {
  std::vector<ExportedFile> files;  // the .vtp files, in the index's block order
  std::string index;                // the .vtm that lists them
};

// Writes every ray of every pixel of `tree` (no filter) and every sphere test they made. Each
// file is written to a temporary file first, and all are renamed into place only once every one
// is complete, the index last. Throws InputError naming the file when one cannot be written.
VtpExport export_vtp(const std::string& folder, const TreeFile& tree, const Scene& scene);

}  // namespace raystep::inspect
