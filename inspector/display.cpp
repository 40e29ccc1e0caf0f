#include "display.hpp"

#include <X11/Xlib.h>

#include <cstdlib>

namespace raystep::inspect {

bool have_x_display() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) return false;
  Display* d = XOpenDisplay(nullptr);
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

}  // namespace raystep::inspect
