// The key table (inspector/view_keys.cpp) and the help written from it: each row is one line of
// the help, every key the table handles is named there, and no key is handled twice.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "view_impl.hpp"

namespace raystep::inspect {
namespace {

TEST(InspectKeys, TheHelpHasOneLinePerRowOfTheTableAndNoOther) {
  const std::string help = InspectorWindow::Impl::help_string();
  // The key lines follow the mouse lines and an empty line; a line that starts with spaces
  // carries on the row above it.
  std::istringstream in(help.substr(help.rfind("\n\n") + 2));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(" ", 0) == 0) {
      ASSERT_FALSE(rows.empty()) << line;
      continue;
    }
    rows.push_back(line);
  }
  const auto& table = key_table();
  ASSERT_EQ(rows.size(), table.size()) << help;
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(rows[i].rfind(table[i].label + " ", 0), 0u) << rows[i];
    EXPECT_NE(rows[i].find(table[i].does.substr(0, table[i].does.find('\n'))), std::string::npos)
        << rows[i];
  }
}

TEST(InspectKeys, EveryKeyIsHandledByOneRowAndHasAnAction) {
  std::map<std::string, std::string> row_of;
  for (const KeyBinding& b : key_table()) {
    EXPECT_NE(b.act, nullptr) << b.label;
    EXPECT_FALSE(b.keys.empty()) << b.label;
    for (const std::string& k : b.keys) {
      EXPECT_TRUE(row_of.emplace(k, b.label).second)
          << "key " << k << " is in both \"" << row_of[k] << "\" and \"" << b.label << "\"";
    }
  }
  // The keys the docs and the tests rely on.
  for (const char* k : {"h", "q", "x", "f", "z", "Z", "t", "u", "T", "U", "L", "I", "1", "9"})
    EXPECT_TRUE(row_of.count(k)) << k;
}

}  // namespace
}  // namespace raystep::inspect
