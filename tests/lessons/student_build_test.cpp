// The student build (raystep-student and its plug-ins, lessons/README.md), checked three ways:
//  - with the engine's own functions plugged in as "the student's", it renders and traces every
//    lesson's scene exactly as raystep does, bit for bit, and every lesson's checks pass;
//  - each classic mistake of tests/lessons/mistakes/mistakes.tsv fails its lesson's check with
//    its hint, and changes the picture (or, where it cannot, the ray tree);
//  - a plug-in whose functions are stubs is reported as not written, and the engine stands in.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/image.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

struct Lesson {
  int number;
  const char* folder;
  const char* stage;
};
const Lesson kLessons[] = {
    {1, "01-primary-rays", "primary"},    {2, "02-local-frames", "frames"},
    {3, "03-reflection", "reflection"},   {4, "04-refraction", "refraction"},
    {5, "05-shading", "shading"},         {6, "06-shadows", "shadows"},
    {7, "07-hierarchies", "hierarchies"},
};

// Test names say which lesson, without gtest printing the structure's bytes.
void PrintTo(const Lesson& l, std::ostream* os) { *os << "lesson " << l.number; }

std::string plug_in(const std::string& name) {
  return std::string(RAYSTEP_PLUG_IN_DIR) + "/lib" + name + ".so";
}
std::string engine_as_student() { return "--plug-in " + shell_quote(plug_in("engine-as-student")); }
std::string mistake(const std::string& name) {
  return engine_as_student() + " --plug-in " + shell_quote(plug_in("lesson-mistakes") + ":" + name);
}
std::string student(const std::string& plug_ins) {
  return shell_quote(test::bin_path("raystep-student")) + " " + plug_ins;
}
std::string raystep() { return shell_quote(test::bin_path("raystep")); }
std::string scene_of(const Lesson& l) {
  return shell_quote(test::source_path(std::string("lessons/") + l.folder + "/scene.json"));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A ray tree's pixels, without the header (whose "command" names the program that wrote it).
std::string pixels_of(const std::string& tree_file) {
  const std::string text = read_file(tree_file);
  const size_t at = text.find("\"pixels\"");
  return at == std::string::npos ? "" : text.substr(at);
}

// Renders `l`'s scene at its stage with `program` to `out`; fails the test on a non-zero exit.
// A mistake may make impossible pixels (NaN, negative): raystep then still writes the image but
// exits 1, which `impossible_pixels_allowed` accepts.
void render(const std::string& program, const Lesson& l, const std::string& out,
            const std::string& extra = "", bool impossible_pixels_allowed = false) {
  const auto r = test::run_command(program + " render " + scene_of(l) + " --stage " + l.stage +
                                   " -q -o " + shell_quote(out) + " " + extra);
  if (impossible_pixels_allowed && r.exit_code == 1 &&
      r.output.find("came out NaN, infinite or negative") != std::string::npos && fs::exists(out)) {
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// raystep's picture of a lesson, made once per build of raystep and shared by the tests.
std::string engine_picture(const Lesson& l) {
  const fs::path dir = fs::path(RAYSTEP_TEST_OUTPUT_DIR) / "engine-pictures";
  fs::create_directories(dir);
  const fs::path picture = dir / (std::string(l.folder) + ".exr");
  const fs::path program = test::bin_path("raystep");
  const fs::path scene = test::source_path(std::string("lessons/") + l.folder + "/scene.json");
  if (!fs::exists(picture) || fs::last_write_time(picture) < fs::last_write_time(program) ||
      fs::last_write_time(picture) < fs::last_write_time(scene)) {
    render(raystep(), l,
           picture.string());  // written to a temporary file and renamed: safe in parallel
  }
  return picture.string();
}

void trace(const std::string& program, const Lesson& l, const std::string& pixel,
           const std::string& out, const std::string& extra = "") {
  const auto r = test::run_command(program + " trace " + scene_of(l) + " --stage " + l.stage +
                                   " --pixel " + pixel + " -o " + shell_quote(out) + " " + extra);
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// The pixels of a lesson's ray trees: the centre, and one the lesson's README traces.
std::vector<std::string> traced_pixels(const Lesson& l) {
  std::vector<std::string> pixels = {"160,120"};
  const std::string readme =
      read_file(test::source_path(std::string("lessons/") + l.folder + "/README.md"));
  const size_t at = readme.find("--pixel ");
  if (at != std::string::npos)
    pixels.push_back(readme.substr(at + 8, readme.find_first_of(" \n", at + 8) - at - 8));
  return pixels;
}

class EngineAsStudent : public ::testing::TestWithParam<Lesson> {};

TEST_P(EngineAsStudent, gives_raystep_images_and_trees_bit_for_bit) {
  const Lesson& l = GetParam();
  const std::string dir = test::output_dir(std::string("engine_as_student_") + l.folder);
  for (const std::string aa : {"", "--aa"}) {
    render(raystep(), l, dir + "/engine.exr", aa);
    render(student(engine_as_student()), l, dir + "/student.exr", aa);
    EXPECT_EQ(
        test::count_different(read_image(dir + "/student.exr"), read_image(dir + "/engine.exr")), 0)
        << "lesson " << l.number << " " << aa;
  }
  for (const std::string& pixel : traced_pixels(l)) {
    trace(raystep(), l, pixel, dir + "/engine.json");
    trace(student(engine_as_student()), l, pixel, dir + "/student.json");
    const std::string engine = pixels_of(dir + "/engine.json");
    ASSERT_FALSE(engine.empty());
    EXPECT_TRUE(engine == pixels_of(dir + "/student.json"))
        << "lesson " << l.number << ", pixel " << pixel;
  }
}

TEST_P(EngineAsStudent, passes_every_check) {
  const Lesson& l = GetParam();
  const auto r =
      test::run_command(student(engine_as_student()) + " check " + std::to_string(l.number));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 failed, 0 not written yet"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("FAILED"), std::string::npos) << r.output;
}

// Right code that is not the engine's (tests/lessons/written_by_a_student.cpp): every check passes
// and the picture is the engine's. Other arithmetic may round differently, so a pixel may differ
// in the last bits, and a ray exactly through a shared edge may find the other triangle.
TEST_P(EngineAsStudent, right_code_of_ones_own_passes_and_gives_the_engines_picture) {
  const Lesson& l = GetParam();
  const std::string yours = "--plug-in " + shell_quote(plug_in("written-by-a-student"));
  const auto r = test::run_command(student(yours) + " check " + std::to_string(l.number));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string dir = test::output_dir(std::string("written_by_a_student_") + l.folder);
  render(student(yours), l, dir + "/yours.exr");
  const Image engine = read_image(engine_picture(l));
  const auto d =
      test::compare_images(read_image(dir + "/yours.exr"), engine, 1e-6, dir + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_LE(d.pixels_over, engine.width() * engine.height() / 1000)
      << "lesson " << l.number << ": largest difference " << d.largest << "; see " << dir
      << "/difference.png";
}

INSTANTIATE_TEST_SUITE_P(lessons, EngineAsStudent, ::testing::ValuesIn(kLessons),
                         [](const auto& info) {
                           return std::string("lesson_0") + std::to_string(info.param.number);
                         });

// One row of mistakes.tsv.
struct Mistake {
  int lesson = 0;
  std::string name, hint, shows_in;
};

std::vector<Mistake> mistakes() {
  std::vector<Mistake> out;
  std::ifstream in(test::source_path("tests/lessons/mistakes/mistakes.tsv"));
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream s(line);
    Mistake m;
    std::string lesson;
    std::getline(s, lesson, '\t');
    std::getline(s, m.name, '\t');
    std::getline(s, m.hint, '\t');
    std::getline(s, m.shows_in, '\t');
    m.lesson = std::stoi(lesson);
    out.push_back(m);
  }
  return out;
}

void PrintTo(const Mistake& m, std::ostream* os) { *os << "lesson " << m.lesson << ", " << m.name; }

class ClassicMistake : public ::testing::TestWithParam<Mistake> {};

TEST_P(ClassicMistake, fails_its_check_with_its_hint_and_changes_what_is_seen) {
  const Mistake& m = GetParam();
  ASSERT_TRUE(m.shows_in == "image" || m.shows_in == "tree")
      << "mistakes.tsv: shows_in is image or tree";
  const Lesson& l = kLessons[m.lesson - 1];
  const auto check =
      test::run_command(student(mistake(m.name)) + " check " + std::to_string(m.lesson));
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("hint:       " + m.hint), std::string::npos)
      << "the hint should name the mistake (\"" << m.hint << "\"):\n"
      << check.output;

  const std::string dir = test::output_dir("mistake_" + m.name);
  if (m.shows_in == "image") {
    render(student(mistake(m.name)), l, dir + "/mistake.exr", "", true);
    EXPECT_GT(
        test::count_different(read_image(dir + "/mistake.exr"), read_image(engine_picture(l))), 0)
        << m.name << " should change the picture of lesson " << m.lesson;
  } else {
    bool differs = false;
    for (const std::string& pixel : traced_pixels(l)) {
      trace(raystep(), l, pixel, dir + "/engine.json");
      trace(student(mistake(m.name)), l, pixel, dir + "/mistake.json");
      const auto compare =
          test::run_command(student("") + " compare-trees " + shell_quote(dir + "/mistake.json") +
                            " " + shell_quote(dir + "/engine.json"));
      differs = differs || compare.exit_code == 1;
    }
    EXPECT_TRUE(differs) << m.name << " should change the ray tree of lesson " << m.lesson;
  }
}

INSTANTIATE_TEST_SUITE_P(lessons, ClassicMistake, ::testing::ValuesIn(mistakes()),
                         [](const auto& info) { return info.param.name; });

// A plug-in whose every function is a stub (the shape of a lesson's student.cpp as shipped).
TEST(StudentBuild, stubs_are_reported_not_written_and_the_engine_stands_in) {
  const auto check = test::run_command(
      student("--plug-in " + shell_quote(plug_in("lesson-mistakes") + ":all_stubs")) + " check 1");
  EXPECT_EQ(check.exit_code, 77) << check.output;
  EXPECT_NE(check.output.find("not written yet  primary_ray"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("not written yet, the engine's own stands in"), std::string::npos)
      << check.output;

  const std::string dir = test::output_dir("stub_plug_in");
  render(student("--plug-in " + shell_quote(plug_in("lesson-mistakes") + ":all_stubs")),
         kLessons[0], dir + "/stubs.exr");
  EXPECT_EQ(test::count_different(read_image(dir + "/stubs.exr"),
                                  read_image(engine_picture(kLessons[0]))),
            0);
}

// A mistake that makes impossible pixels (light taken away: negative values) gets the replay
// command, and it replays with the same plug-ins.
TEST(StudentBuild, impossible_pixels_print_a_replay_command_that_keeps_the_plug_ins) {
  const std::string dir = test::output_dir("replay");
  const auto r = test::run_command("cd " + shell_quote(dir) + " && " +
                                   student(mistake("n_dot_l_not_clamped")) + " render " +
                                   scene_of(kLessons[4]) + " --stage shading -q -o mistake.exr");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const size_t at = r.output.find("replay the first with:\n  ");
  ASSERT_NE(at, std::string::npos) << r.output;
  std::string replay = r.output.substr(at + 25);
  replay = replay.substr(0, replay.find('\n'));
  ASSERT_EQ(replay.rfind("raystep-student --plug-in ", 0), 0u) << replay;
  EXPECT_NE(replay.find(" trace "), std::string::npos) << replay;
  replay.replace(0, std::string("raystep-student").size(),
                 shell_quote(test::bin_path("raystep-student")));
  const auto again = test::run_command("cd " + shell_quote(dir) + " && " + replay);
  EXPECT_EQ(again.exit_code, 0) << replay << "\n" << again.output;
  EXPECT_TRUE(fs::exists(dir + "/pixel.json"));
}

TEST(StudentBuild, a_plug_in_that_cannot_be_loaded_is_bad_input) {
  const std::string dir = test::output_dir("bad_plug_in");
  std::ofstream(dir + "/not-a-library.so") << "hello";
  const auto r = test::run_command(student("--plug-in " + shell_quote(dir + "/not-a-library.so")) +
                                   " check 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not-a-library.so"), std::string::npos) << r.output;
  const auto missing =
      test::run_command(student("--plug-in " + shell_quote(dir + "/absent.so")) + " check 1");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
}

TEST(StudentBuild, tree_comparison_names_the_first_ray_and_field_that_differ) {
  const std::string dir = test::output_dir("tree_comparison");
  const Lesson& l = kLessons[3];  // refraction: a pixel of the glass ball has a deep tree
  const std::string pixel = traced_pixels(l).back();
  trace(raystep(), l, pixel, dir + "/engine.json");
  trace(student(mistake("swapped_indices")), l, pixel, dir + "/mistake.json");
  const auto same =
      test::run_command(student("") + " compare-trees " + shell_quote(dir + "/engine.json") + " " +
                        shell_quote(dir + "/engine.json"));
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("ray trees: equal"), std::string::npos);
  const auto differ =
      test::run_command(student("") + " compare-trees " + shell_quote(dir + "/mistake.json") + " " +
                        shell_quote(dir + "/engine.json"));
  EXPECT_EQ(differ.exit_code, 1) << differ.output;
  // A wrong Snell's law first shows in the glass's Fresnel split or the refracted ray, never in
  // the primary ray's own origin or direction.
  EXPECT_NE(differ.output.find("ray trees part at "), std::string::npos) << differ.output;
  EXPECT_EQ(differ.output.find("(primary), origin"), std::string::npos) << differ.output;
  EXPECT_EQ(differ.output.find("(primary), direction"), std::string::npos) << differ.output;
}

}  // namespace
}  // namespace raystep
