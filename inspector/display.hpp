#pragma once
// Whether an X display can be opened. Debian's VTK draws through X11 only (no EGL, no OSMesa),
// and its window aborts the program when there is none; the inspector asks first.
// (Xlib's macros, such as Success, stay inside display.cpp.)

namespace raystep::inspect {

bool have_x_display();

}  // namespace raystep::inspect
