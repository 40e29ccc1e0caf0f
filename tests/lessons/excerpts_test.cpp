// The pages quote the engine, so the pages must follow the engine (LESSON.md, section 6). For
// every lessons/*/README.md and docs/*.md:
//   - code is cited by function name, never by line number (no `file.cpp:42`), since line
//     numbers go stale silently;
//   - every ```cpp block whose preceding non-empty line names a file of engine/, student/, cli/
//     or inspector/ in backticks still stands in that file: each non-empty line of the block,
//     trimmed, occurs in the file, in the same order (lines of just `...` or `// ...` mark an
//     elision and are skipped).
// One test per page, so that a stale excerpt names its page and does not hide the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// The pages the test reads, relative to the repository's root, sorted.
std::vector<std::string> pages() {
  const fs::path root = test::source_path("");
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(root / "lessons")) {
    if (fs::exists(entry.path() / "README.md"))
      out.push_back("lessons/" + entry.path().filename().string() + "/README.md");
  }
  for (const auto& entry : fs::directory_iterator(root / "docs")) {
    if (entry.path().extension() == ".md")
      out.push_back("docs/" + entry.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A ```cpp block of a page and the source files named in backticks on the line before it.
struct Excerpt {
  int first_line = 0;  // of the block's first code line, 1-based, for the failure message
  std::vector<std::string> sources;
  std::vector<std::string> code;
};

// The files of engine/, student/, cli/ or inspector/ that a line names in backticks (a line
// number after the name, which the other test forbids, is left out here).
std::vector<std::string> sources_named_in(const std::string& line) {
  static const std::regex named("`((engine|student|cli|inspector)/[^`\\s:]+)(:[0-9]+)?`");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), named);
       it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

std::vector<Excerpt> engine_excerpts_of(const std::vector<std::string>& page) {
  std::vector<Excerpt> out;
  std::string last_text_line;  // the last non-empty line outside a code block
  for (size_t i = 0; i < page.size(); ++i) {
    const std::string line = trimmed(page[i]);
    if (line.rfind("```", 0) != 0) {
      if (!line.empty()) last_text_line = line;
      continue;
    }
    const bool is_cpp = line == "```cpp";
    Excerpt e;
    e.first_line = int(i) + 2;
    e.sources = sources_named_in(last_text_line);
    for (++i; i < page.size() && trimmed(page[i]).rfind("```", 0) != 0; ++i)
      e.code.push_back(page[i]);
    last_text_line =
        "```";  // a block right after a block is not introduced by the text before both
    if (is_cpp && !e.sources.empty()) out.push_back(e);
  }
  return out;
}

bool is_elision(const std::string& line) { return line == "..." || line == "// ..."; }

// The first line of the excerpt that does not stand in `source` (in order), if any.
std::optional<std::string> first_line_not_standing(const Excerpt& e, const std::string& source) {
  size_t at = 0;
  for (const std::string& raw : e.code) {
    const std::string line = trimmed(raw);
    if (line.empty() || is_elision(line)) continue;
    const size_t found = source.find(line, at);
    if (found == std::string::npos) return line;
    at = found + line.size();
  }
  return std::nullopt;
}

class Page : public testing::TestWithParam<std::string> {};

TEST_P(Page, cites_code_by_name_not_by_line_number) {
  const std::vector<std::string> page = lines_of(read_text(test::source_path(GetParam())));
  static const std::regex line_number("\\.(cpp|hpp):[0-9]+");
  for (size_t i = 0; i < page.size(); ++i) {
    EXPECT_FALSE(std::regex_search(page[i], line_number))
        << GetParam() << ", line " << i + 1
        << " cites code by line number (cite the function instead):\n  " << page[i];
  }
}

TEST_P(Page, excerpts_stand_in_the_source) {
  const std::vector<std::string> page = lines_of(read_text(test::source_path(GetParam())));
  for (const Excerpt& e : engine_excerpts_of(page)) {
    std::string failures;
    bool stands = false;
    for (const std::string& name : e.sources) {
      const fs::path file = test::source_path(name);
      if (!fs::is_regular_file(file)) {
        failures += "\n  " + name + ": no such file";
        continue;
      }
      const auto missing = first_line_not_standing(e, read_text(file));
      if (!missing) {
        stands = true;
        break;
      }
      failures += "\n  " + name + ": no longer has (in this order) the line\n      " + *missing;
    }
    EXPECT_TRUE(stands) << GetParam() << ": the excerpt starting at line " << e.first_line
                        << " no longer stands in the file it quotes:" << failures;
  }
}

std::string test_name_of(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(excerpts, Page, testing::ValuesIn(pages()), test_name_of);

// The parser itself: a page's excerpt is found, checked in order, and elisions are skipped.
TEST(excerpts, checker_finds_a_stale_line) {
  const std::vector<std::string> page = {
      "From `engine/render/sample_points.cpp`, `pixel_sample_points`:",
      "",
      "```cpp",
      "int f() {",
      "  // ...",
      "  return 1;",
      "}",
      "```",
      "```cpp",
      "not introduced",
      "```"};
  const auto excerpts = engine_excerpts_of(page);
  ASSERT_EQ(excerpts.size(), 1u);
  EXPECT_EQ(excerpts[0].sources, std::vector<std::string>{"engine/render/sample_points.cpp"});
  EXPECT_FALSE(first_line_not_standing(excerpts[0], "int f() {\n  int x;\n  return 1;\n}\n"));
  EXPECT_EQ(first_line_not_standing(excerpts[0], "int f() {\n  return 2;\n}\n"), "return 1;");
  EXPECT_EQ(first_line_not_standing(excerpts[0], "  return 1;\nint f() {\n}\n"),
            "return 1;");  // order
}

}  // namespace
}  // namespace raystep
