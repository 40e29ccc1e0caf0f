// Reading a large ray tree keeps memory near the size of what is read, not of the parsed JSON
// document (a tree of a million rays once needed 7.4 GB). parse_tree turns each pixel into
// the model as soon as its object closes and drops its JSON; a tree written in another member
// order (pixels before the header) is still read, whole.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/paths.hpp"
#include "support/run.hpp"
#include "support/sanitizer.hpp"
#include "trace/tree_reader.hpp"

namespace raystep {
namespace {

// This process's peak resident memory since the last reset, in bytes (Linux /proc).
size_t peak_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoul(line.substr(6)) * 1024;
  }
  return 0;
}
bool reset_peak() { return static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5"); }

std::string traced_region(const std::string& name, const std::string& region) {
  // A folder per file: output_dir empties its folder, and ctest runs the tests of this file in
  // parallel processes, each of which calls this.
  const std::string path = test::output_dir("tree_reader_memory_" + name) + "/" + name;
  const auto r = test::run_command(test::bin_path("raystep") + " trace " +
                                   test::source_path("scenes/showcase.json") + " --region " +
                                   region + " -o " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(tree_reader_memory, a_large_tree_is_read_in_about_its_own_size) {
  // 48 x 48 pixels around the glass ball: about 12 MB of JSON.
  const std::string text = traced_region("region.json", "380,270,427,317");
  ASSERT_GT(text.size(), 5u << 20);
  if (!reset_peak()) GTEST_SKIP() << "cannot reset the peak memory counter here";
  // AddressSanitizer keeps freed memory in quarantine instead of reusing it, so the peak would
  // count every pixel's parsed values, freed or not: the bound holds for the ordinary build.
  if (test::kAddressSanitizer) GTEST_SKIP() << "the peak counts ASan's quarantine, not the reader";
  const size_t before = peak_bytes();
  const TreeFile t = parse_tree(text, "region.json");
  const size_t growth = peak_bytes() - before;
  EXPECT_EQ(t.pixels.size(), 48u * 48u);
  // The whole parsed document alone takes about 7 times the text.
  EXPECT_LT(growth, 2 * text.size())
      << "peak grew by " << (growth >> 20) << " MB for a " << (text.size() >> 20) << " MB tree";
}

TEST(tree_reader_memory, pixels_before_the_header_are_read_too) {
  const std::string text = traced_region("small.json", "400,300,401,301");
  const auto doc = nlohmann::ordered_json::parse(text);
  nlohmann::ordered_json reordered;
  reordered["pixels"] = doc["pixels"];
  for (const auto& [key, value] : doc.items()) {
    if (key != "pixels") reordered[key] = value;
  }
  const TreeFile streamed = parse_tree(text, "small.json");
  const TreeFile whole = parse_tree(reordered.dump(), "reordered.json");
  ASSERT_EQ(whole.pixels.size(), 4u);
  ASSERT_EQ(streamed.pixels.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(whole.pixels[i].x, streamed.pixels[i].x);
    EXPECT_EQ(whole.pixels[i].samples[0].rays.size(), streamed.pixels[i].samples[0].rays.size());
    EXPECT_EQ(whole.pixels[i].value, streamed.pixels[i].value);
  }
  EXPECT_EQ(whole.spheres.size(), streamed.spheres.size());
}

}  // namespace
}  // namespace raystep
