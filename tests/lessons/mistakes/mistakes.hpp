#pragma once
// The classic mistakes of the lessons, each written as a student would write it, in one plug-in
// (lesson-mistakes) that raystep-student loads as `--plug-in PATH:NAME`. The suite
// (tests/lessons/student_build_test.cpp) runs every one listed in mistakes.tsv: the lesson's
// check must fail with the mistake's hint, and the mistake must change the picture (or, where a
// mistake cannot change it, the ray tree).
#include <functional>
#include <map>
#include <string>

#include "student/lesson_api.hpp"

namespace raystep::mistakes {

using Install = void (*)(PlugIns& p);
std::map<std::string, Install>& registry();

struct Registrar {
  Registrar(const char* name, Install install) { registry()[name] = install; }
};

}  // namespace raystep::mistakes

// RAYSTEP_MISTAKE(name) { p.slot = wrong_function; }
#define RAYSTEP_MISTAKE(name)                                                        \
  static void install_##name(raystep::PlugIns& p);                                   \
  static const raystep::mistakes::Registrar registrar_##name(#name, install_##name); \
  static void install_##name(raystep::PlugIns& p)
