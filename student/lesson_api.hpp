#pragma once
// What a lesson's student.cpp includes: the engine's types (vectors, frames, rays, the camera,
// materials, lights, hits), the plug-in points it fills (plugins/plug_ins.hpp), and the two
// words a lesson file uses besides its own code:
//
//   not_written_yet();   the body of a function you have not written: raystep-student then
//                        uses the engine's own function in its place, and says so once;
//   RAYSTEP_PLUG_IN(p)   the block at the end of the file that plugs your functions in:
//                          RAYSTEP_PLUG_IN(p) { p.primary_ray = primary_ray; }
//
// Your file is compiled on its own, into a plug-in that raystep-student loads
// (scripts/lesson.sh NN builds it). A mistake in it never breaks the engine, the other lessons
// or the test suite. You may call any engine function; to build on what you wrote in an earlier
// lesson, call it through `plugged::` (plugged::refract runs your refract when you wrote it).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "core/frame.hpp"
#include "core/ray.hpp"
#include "plugins/plug_ins.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"

namespace raystep::student {

// Thrown by a function that is not written yet (raystep-student catches it when it loads your
// plug-in, before anything is rendered).
struct NotWrittenYet {};
[[noreturn]] inline void not_written_yet() { throw NotWrittenYet{}; }

}  // namespace raystep::student

// The entry point raystep-student looks for in a plug-in. `variant` names one of several sets
// of functions in one plug-in (the test suite's classic mistakes); a lesson file ignores it.
#define RAYSTEP_PLUG_IN(p) \
  extern "C" void raystep_plug_in(raystep::PlugIns& p, [[maybe_unused]] const char* raystep_variant)
