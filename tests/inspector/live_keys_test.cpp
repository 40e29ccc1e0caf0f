// The live window's keys and their documentation agree: the help (h) is made from the key table
// (inspector/live/live_keys.cpp), and docs/live.md's table must name the same keys, so that a
// key added to the program is a key the docs explain.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

TEST(LiveKeys, TheHelpAndDocsLiveListTheSameKeys) {
  REQUIRE_DISPLAY();
  const auto r =
      test::run_command(test::display_prefix() + test::inspect_program() + " --live " +
                        test::shell_quote(test::source_path("lessons/01-primary-rays/scene.json")) +
                        " --press h --print-panel");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The help's rows: after the blank line that ends the mouse's, each label is what comes before
  // the first run of two spaces.
  const std::string help = r.output.substr(r.output.find("--- help\n"));
  std::set<std::string> in_help;
  std::istringstream lines(help.substr(help.rfind("\n\n") + 2));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == ' ') continue;
    in_help.insert(line.substr(0, line.find("  ")));
  }
  // docs/live.md's key table: the rows whose first cell is one `code` span, under "## Keys".
  std::ifstream docs(test::source_path("docs/live.md"));
  std::set<std::string> in_docs;
  const std::regex row("^\\| `([^`]+)` \\|");
  bool in_keys = false;
  for (std::string line; std::getline(docs, line);) {
    if (line.rfind("## ", 0) == 0) in_keys = line == "## Keys";
    std::smatch m;
    if (in_keys && std::regex_search(line, m, row)) in_docs.insert(m[1]);
  }
  EXPECT_GE(in_help.size(), 30u) << help;
  EXPECT_EQ(in_help, in_docs) << help;
}

}  // namespace
}  // namespace raystep
