// Writing what the window shows as a PNG: --screenshot and the x key.
#include <string>

#include "view_impl.hpp"
#include "window_png.hpp"

namespace raystep::inspect {

void InspectorWindow::Impl::write_png(const std::string& path) {
  main->ResetCameraClippingRange();
  write_window_png(window, path);
}

}  // namespace raystep::inspect
