// Every lesson's checks, in lesson order (`raystep-student check NN`).
#include "student/check.hpp"

namespace raystep::student {

std::vector<SlotVerdict> check_lesson_01(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_02(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_03(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_04(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_05(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_06(const PlugIns& yours);
std::vector<SlotVerdict> check_lesson_07(const PlugIns& yours);

const std::vector<LessonChecks>& all_lesson_checks() {
  static const std::vector<LessonChecks> lessons = {
      {1, "Primary rays", check_lesson_01}, {2, "Local ray frames", check_lesson_02},
      {3, "Reflection", check_lesson_03},   {4, "Refraction", check_lesson_04},
      {5, "Shading", check_lesson_05},      {6, "Shadows", check_lesson_06},
      {7, "Hierarchies", check_lesson_07},
  };
  return lessons;
}

}  // namespace raystep::student
