// The live window's keys and their documentation agree: the help (h) is made from the key table
// (inspector/live/live_keys.cpp), and docs/live.md's table must name the same keys, so that a
// key added to the program is a key the docs explain.
#include <gtest/gtest.h>

#include <set>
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
  const std::string help = r.output.substr(r.output.find("--- help\n"));
  const auto in_help = test::keys_in_help(r.output);
  const auto in_docs = test::keys_in_docs("docs/live.md", "## Keys");
  EXPECT_GE(in_help.size(), 30u) << help;
  EXPECT_EQ(in_help, in_docs) << help;
}

}  // namespace
}  // namespace raystep
