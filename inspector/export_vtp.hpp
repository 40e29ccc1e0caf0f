#pragma once
// --export-vtp DIR: the pixel's rays, hit points, blockers, tested spheres, the scene's meshes,
// the camera and the lights as VTK XML poly data (.vtp) that ParaView opens.
#include <string>
#include <vector>

#include "drawing.hpp"

namespace raystep::inspect {

struct ExportedFile {
  std::string path;
  long long cells = 0;
};

// Writes every ray of the pixel (no filter) and every sphere test they made. Throws InputError
// naming the file when one cannot be written.
std::vector<ExportedFile> export_vtp(const std::string& folder, const TreeFile& tree,
                                     const PixelTree& pixel, const Scene& scene);

}  // namespace raystep::inspect
