// raystep-student: raystep with the student's code plugged in (lessons/README.md).
//
//   raystep-student [--plug-in FILE[:VARIANT]]... render|trace ...   as raystep, with your code
//   raystep-student [--plug-in ...] check NN                          lesson NN's checks
//   raystep-student compare-images YOURS ENGINE ...                    your picture against the
//   engine's raystep-student compare-trees YOURS.json ENGINE.json               the first ray where
//   they part
//
// scripts/lesson.sh NN runs all of them in turn; this program is what it calls.
#include <iostream>
#include <memory>

#include "app.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "core/output_target.hpp"
#include "student/check.hpp"
#include "student/compare_images.hpp"
#include "student/compare_trees.hpp"
#include "student/plug_in_loader.hpp"

namespace raystep::student {

namespace {

constexpr int kExitNotWritten = 77;  // CTest's and Automake's "skipped"

struct Settings {
  std::vector<std::string> plug_ins;
  bool quiet_plug_ins = false;
  int lesson = 0;
  std::string yours, engine, diff, yours_png, engine_png;
  double tolerance = 1e-6;
};

// Says once which slots run the student's code and which stubs the engine stands in for.
void say_what_was_loaded(const LoadReport& r) {
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  if (!r.yours.empty()) std::cerr << "raystep-student: your code: " << list(r.yours) << "\n";
  if (!r.not_written.empty())
    std::cerr << "raystep-student: not written yet, the engine's own stands in: "
              << list(r.not_written) << "\n";
  for (const auto& f : r.failed_to_probe)
    std::cerr << "raystep-student: " << f << " (threw when called; the engine's own stands in)\n";
}

int run_check(const PlugIns& yours, int lesson) {
  const auto& all = all_lesson_checks();
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const LessonChecks& l) { return l.lesson == lesson; });
  if (it == all.end()) {
    throw InputError("command line", "check", "a lesson number from 1 to 7",
                     std::to_string(lesson));
  }
  char number[8];
  std::snprintf(number, sizeof number, "%02d", lesson);
  std::cout << "lesson " << number << " (" << it->title
            << "): checking your functions against the engine's\n";
  int failed = 0, not_written_count = 0, passed_count = 0;
  for (const SlotVerdict& v : it->run(yours)) {
    switch (v.state) {
      case SlotVerdict::State::passed:
        ++passed_count;
        std::cout << "  passed           " << v.slot << " (" << v.inputs << " inputs)\n";
        break;
      case SlotVerdict::State::not_written:
        ++not_written_count;
        std::cout << "  not written yet  " << v.slot << " (the engine's own stands in)\n";
        break;
      case SlotVerdict::State::failed: {
        ++failed;
        std::cout << "  FAILED           " << v.slot << "\n";
        std::string line;
        for (char c : v.message) {
          if (c == '\n') {
            std::cout << "      " << line << "\n";
            line.clear();
          } else {
            line += c;
          }
        }
        if (!line.empty()) std::cout << "      " << line << "\n";
        break;
      }
    }
  }
  std::cout << "lesson " << number << ": " << passed_count << " passed, " << failed << " failed, "
            << not_written_count << " not written yet\n";
  if (failed > 0) return 1;
  return not_written_count > 0 ? kExitNotWritten : 0;
}

int run_compare_images(const Settings& s) {
  // The pictures this writes may replace neither the two it reads nor each other.
  std::vector<RunFile> files = {{s.yours, "your picture"}, {s.engine, "the engine's picture"}};
  for (const auto& [option, path] : {std::pair<const char*, const std::string&>{"--diff", s.diff},
                                     {"--yours-png", s.yours_png},
                                     {"--engine-png", s.engine_png}}) {
    if (path.empty()) continue;
    check_output_target(option, path, files);
    files.push_back({path, std::string("the ") + option + " picture"});
  }
  const Image yours = read_image(s.yours), engine = read_image(s.engine);
  const PictureDifference d = compare_pictures(yours, engine, s.tolerance);
  if (!d.same_size) {
    std::cout << "pictures: different sizes: yours " << yours.width() << "x" << yours.height()
              << ", the engine's " << engine.width() << "x" << engine.height() << "\n";
    return 1;
  }
  if (!s.yours_png.empty()) write_image(s.yours_png, yours);
  if (!s.engine_png.empty()) write_image(s.engine_png, engine);
  if (d.differing == 0) {
    std::cout << "pictures: equal (no pixel differs by more than " << s.tolerance << ")\n";
    return 0;
  }
  if (!s.diff.empty()) write_image(s.diff, difference_picture(yours, engine, s.tolerance));
  std::cout << "pictures: " << d.differing << " of " << long(engine.width()) * engine.height()
            << " pixels differ; the largest difference is " << d.largest << " at pixel "
            << d.worst_x << "," << d.worst_y << "\n";
  std::cout << "worst pixel: " << d.worst_x << "," << d.worst_y << "\n";
  return 1;
}

int run_compare_trees(const Settings& s) {
  const auto parting = first_parting(s.yours, s.engine);
  if (!parting) {
    std::cout << "ray trees: equal\n";
    return 0;
  }
  std::cout << "ray trees part at " << parting->where << ": yours " << parting->yours
            << ", the engine's " << parting->engine << "\n";
  return 1;
}

}  // namespace

}  // namespace raystep::student

int main(int argc, char** argv) {
  using namespace raystep;
  using namespace raystep::student;
  auto settings = std::make_shared<Settings>();
  static PlugIns yours;  // lives as long as the process: the engine's plug-in table points here
  CLI::App* check = nullptr;
  cli::AppExtension ext;
  ext.extend = [&](CLI::App& app, std::map<std::string, std::function<int()>>& runners) {
    app.add_option("--plug-in", settings->plug_ins,
                   "A compiled lesson (FILE or FILE:VARIANT) whose functions replace the engine's; "
                   "repeatable")
        ->type_name("FILE");
    check = app.add_subcommand("check", "Check your functions of one lesson against the engine's");
    check->add_option("lesson", settings->lesson, "The lesson's number, 1 to 7")->required();
    runners["check"] = [settings] { return run_check(yours, settings->lesson); };

    CLI::App* images =
        app.add_subcommand("compare-images", "Compare your picture with the engine's");
    images->add_option("yours", settings->yours, "Your picture")->required();
    images->add_option("engine", settings->engine, "The engine's picture")->required();
    images->add_option("--diff", settings->diff,
                       "Write a difference picture here when they differ");
    images->add_option("--yours-png", settings->yours_png,
                       "Also save your picture here (e.g. as PNG)");
    images->add_option("--engine-png", settings->engine_png, "Also save the engine's picture here");
    images
        ->add_option("--tolerance", settings->tolerance,
                     "Largest channel difference that counts as equal")
        ->check(cli::finite_range(0.0, 1e30));
    runners["compare-images"] = [settings] { return run_compare_images(*settings); };

    CLI::App* trees = app.add_subcommand("compare-trees",
                                         "The first ray where your ray tree leaves the engine's");
    trees->add_option("yours", settings->yours, "Your ray tree (raystep-student trace)")
        ->required();
    trees->add_option("engine", settings->engine, "The engine's ray tree (raystep trace)")
        ->required();
    runners["compare-trees"] = [settings] { return run_compare_trees(*settings); };
  };
  ext.before_run = [&] {
    if (settings->plug_ins.empty()) return;
    const LoadReport report = load_plug_ins(settings->plug_ins, yours);
    say_what_was_loaded(report);
    // The checks call your functions one by one, with the engine's everywhere else; a render or
    // a trace runs all of them together.
    if (!check->parsed()) install_plug_ins(&yours);
  };
  return cli::run_app(argc, argv, "raystep-student",
                      "raystep-student: raystep with your code plugged in", ext);
}
