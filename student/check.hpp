#pragma once
// The lessons' checks (`raystep-student check NN`, run by scripts/lesson.sh NN): each compares
// a student's plug-in points with the engine's own functions on many inputs and, at the first
// input where they part, says what went in, what came out of both, the difference, and -- when
// the wrong answer has the signature of a classic mistake -- a hint that names it.
//
// A lesson's checks live in student/checks/lesson_NN.cpp and are registered in
// student/checks/lessons.cpp. They call the student's function directly through its slot, and
// the engine's directly by name, with nothing installed: each idea is checked on its own.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accel/sphere_tree_rules.hpp"
#include "core/frame.hpp"
#include "geometry/triangle_hit.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {
struct Scene;
}

namespace raystep::student {

struct SlotVerdict {
  enum class State { not_written, passed, failed };
  std::string slot;  // the plug-in point, e.g. "primary_ray"
  State state = State::not_written;
  int inputs = 0;       // how many inputs were compared (passed)
  std::string message;  // failed: the input, yours, the engine's, the difference, the hint
};

// One lesson: the slots it owns, and the check of each.
struct LessonChecks {
  int lesson = 0;
  std::string title;
  std::vector<SlotVerdict> (*run)(const PlugIns& yours) = nullptr;
};
const std::vector<LessonChecks>& all_lesson_checks();

// Building verdicts.
SlotVerdict not_written(const std::string& slot);
SlotVerdict passed(const std::string& slot, int inputs);
// input: what went in, in words a student can replay ("pixel (0, 0) of lesson 1's camera").
// hint: the classic mistake the answer looks like, or "" when none is recognised.
SlotVerdict failed(const std::string& slot, const std::string& input, const std::string& yours,
                   const std::string& engine, const std::string& difference,
                   const std::string& hint);

// Numbers to 6 significant digits, as every message shows them.
std::string show(double x);
std::string show(const Vec2& v);
std::string show(const Vec3& v);
std::string show(const Frame& f);
std::string show(const std::optional<TriangleHit>& h);
std::string show(const BoundingSphere& s);
std::string show(bool b);

// Closeness: |a - b| <= tolerance * max(1, |a|, |b|) per component.
constexpr double kTolerance = 1e-9;
bool close(double a, double b, double tolerance = kTolerance);
bool close(const Vec2& a, const Vec2& b, double tolerance = kTolerance);
bool close(const Vec3& a, const Vec3& b, double tolerance = kTolerance);
bool close(const Frame& a, const Frame& b, double tolerance = kTolerance);
bool close(const std::optional<TriangleHit>& a, const std::optional<TriangleHit>& b,
           double tolerance = kTolerance);

// The difference, in words: "(0, 0.63, 0.08)" for vectors, "0.0123" for numbers.
std::string difference(double a, double b);
std::string difference(const Vec3& a, const Vec3& b);

// The scenes of the lessons, for inputs (loaded once, on first use).
const Scene& lesson_scene(int lesson);

}  // namespace raystep::student
