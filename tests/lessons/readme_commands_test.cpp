// Every command in a lesson's README must work as it stands (LESSON.md): this test finds the
// `./build/bin/raystep ...` lines in each README's code blocks and runs them from the
// repository's root, with the binaries of this build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> commands_in(const fs::path& readme) {
  std::ifstream in(readme);
  std::vector<std::string> out;
  bool in_block = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      continue;
    }
    // raystep and raystep-student, not raystep-bench (a benchmark) or raystep-inspect (a window)
    if (in_block && (line.rfind("./build/bin/raystep ", 0) == 0 ||
                     line.rfind("./build/bin/raystep-student ", 0) == 0))
      out.push_back(line);
  }
  return out;
}

TEST(lessons, readme_commands_run) {
  const fs::path root = test::source_path("");
  int lessons = 0, commands = 0;
  for (const auto& entry : fs::directory_iterator(root / "lessons")) {
    const fs::path readme = entry.path() / "README.md";
    if (!fs::exists(readme)) continue;
    ++lessons;
    for (std::string cmd : commands_in(readme)) {
      ++commands;
      cmd.replace(0, std::string("./build/bin").size(), RAYSTEP_BIN_DIR);
      // The plug-ins the lessons name (the engine's functions, the classic mistakes) are built
      // with the suite; this build's folder stands in for build/.
      for (size_t at; (at = cmd.find(" build/lessons/")) != std::string::npos;)
        cmd.replace(at, std::string(" build/lessons").size(),
                    std::string(" ") + RAYSTEP_PLUG_IN_DIR);
      const auto r = test::run_command("cd '" + root.string() + "' && mkdir -p out && " + cmd);
      // A lesson may show a check failing on purpose (a classic mistake): that exits 1, as it
      // should.
      const bool shows_a_failing_check = cmd.find("raystep-student") != std::string::npos &&
                                         cmd.find(" check ") != std::string::npos;
      if (shows_a_failing_check) {
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << readme << ": " << cmd << "\n"
                                                          << r.output;
      } else {
        EXPECT_EQ(r.exit_code, 0) << readme << ": " << cmd << "\n" << r.output;
      }
    }
  }
  EXPECT_GE(lessons, 2);
  EXPECT_GE(commands, lessons);
}

}  // namespace
}  // namespace raystep
