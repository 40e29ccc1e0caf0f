#pragma once
// What a VTK window shows, written as a PNG: the inspector's --screenshot and x key, and the
// live window's. Written beside its name and renamed when complete (core/temp_file.hpp), so a
// failed write leaves nothing behind. Throws InputError naming the file.
#include <string>

class vtkRenderWindow;

namespace raystep::inspect {

void write_window_png(vtkRenderWindow* window, const std::string& path);

}  // namespace raystep::inspect
