#pragma once
// Loads a student's compiled lessons (plug-ins: shared libraries with a raystep_plug_in entry
// point, student/lesson_api.hpp) and fills the engine's plug-in points with what they wrote.
#include <string>
#include <vector>

#include "plugins/plug_ins.hpp"

namespace raystep::student {

// What was loaded, slot by slot, for the one line raystep-student prints.
struct LoadReport {
  std::vector<std::string> yours;        // slots filled by a plug-in
  std::vector<std::string> not_written;  // slots whose function calls not_written_yet()
  std::vector<std::string>
      failed_to_probe;  // slots whose function threw something else: "slot: what"
};

// spec: "FILE" or "FILE:VARIANT". Later plug-ins fill slots over earlier ones. Throws
// InputError when a file cannot be loaded or has no raystep_plug_in.
LoadReport load_plug_ins(const std::vector<std::string>& specs, PlugIns& into);

// The names of the slots, in lesson order, with their lesson.
struct SlotInfo {
  const char* name;
  int lesson;
};
const std::vector<SlotInfo>& slot_infos();

// Whether a slot of `p` is filled, and empties it.
bool slot_filled(const PlugIns& p, const std::string& name);
void clear_slot(PlugIns& p, const std::string& name);

}  // namespace raystep::student
