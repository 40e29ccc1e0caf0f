// The reader fills each pixel straight from the parser's events (PixelFiller), and at anything
// it is not sure of reads the whole file again the careful way, which names the mistake. So a
// mistake in a pixel after others were read fast is still told at its JSON pointer, with what
// was expected and what was found, from JSON and CBOR alike; and a good file that the fast
// reader steps aside for (a member it does not know) reads back the same.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"
#include "trace/tree_reader.hpp"

namespace raystep {
namespace {

using json = nlohmann::ordered_json;

// Two pixels of lesson 1 (a floor and a ball), as the writer wrote them.
json traced_tree(const std::string& name) {
  const std::string path = test::output_dir("tree_reader_fast_path_" + name) + "/tree.json";
  const auto r = test::run_command(test::bin_path("raystep") + " trace " +
                                   test::source_path("lessons/01-primary-rays/scene.json") +
                                   " --pixel 3,3 --pixel 100,100 -o " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

// The InputError that reading `tree` gives, written as JSON and as CBOR (which must agree).
InputError error_of(const json& tree) {
  std::optional<InputError> from_json, from_cbor;
  try {
    parse_tree(tree.dump(), "bad.json");
  } catch (const InputError& e) {
    from_json = e;
  }
  const std::vector<uint8_t> cbor = json::to_cbor(tree);
  try {
    parse_tree(std::string(cbor.begin(), cbor.end()), "bad.json");
  } catch (const InputError& e) {
    from_cbor = e;
  }
  EXPECT_TRUE(from_json && from_cbor) << "a bad tree was read";
  if (!from_json || !from_cbor) return InputError("", "", "", "");
  EXPECT_EQ(from_json->place(), from_cbor->place());
  EXPECT_EQ(from_json->expected(), from_cbor->expected());
  EXPECT_EQ(from_json->found(), from_cbor->found());
  return *from_json;
}

TEST(tree_reader_fast_path, a_mistake_after_good_pixels_is_told_where_it_is) {
  const json good = traced_tree("mistakes");
  // A value out of range, in the second pixel: the first was read fast.
  json bad = good;
  bad["pixels"][1]["samples"][0]["rays"][0]["generation"] = -3;
  InputError e = error_of(bad);
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.place(), "/pixels/1/samples/0/rays/0/generation");
  EXPECT_EQ(e.expected(), "a whole number in [0, 1000000]");
  EXPECT_EQ(e.found(), "number -3");

  // A member missing: told at the object that lacks it.
  bad = good;
  bad["pixels"][1]["samples"][0]["rays"][0].erase("hit");
  e = error_of(bad);
  EXPECT_EQ(e.place(), "/pixels/1/samples/0/rays/0");
  EXPECT_EQ(e.expected(), "a member \"hit\"");
  EXPECT_EQ(e.found(), "none");

  // A reference to a ray that is not there: found only once the sample is whole.
  bad = good;
  bad["pixels"][1]["samples"][0]["rays"][0]["children"] = json::array({7});
  e = error_of(bad);
  EXPECT_EQ(e.place(), "/pixels/1/samples/0/rays/0/children/0");
  EXPECT_EQ(e.expected(), "the id of a ray whose parent is 0");

  // Fewer absorption factors than blockers, in a light term.
  bad = good;
  json& term = bad["pixels"][1]["samples"][0]["rays"][0]["lights"][0];
  term["blockers"] = json::array({0, 1});
  term["absorption"] = json::array({0.5});
  e = error_of(bad);
  EXPECT_EQ(e.place(), "/pixels/1/samples/0/rays/0/lights/0/absorption");
  EXPECT_EQ(e.expected(), "one absorption factor per blocker (2)");
  EXPECT_EQ(e.found(), "1 factors");
}

TEST(tree_reader_fast_path, a_good_tree_it_steps_aside_for_reads_the_same) {
  const json good = traced_tree("unknown_member");
  json odd = good;
  odd["pixels"][0]["samples"][0]["rays"][0]["note"] = "a member no reader knows";
  const TreeFile a = parse_tree(good.dump(), "good.json");
  const TreeFile b = parse_tree(odd.dump(), "odd.json");
  ASSERT_EQ(a.pixels.size(), 2u);
  ASSERT_EQ(b.pixels.size(), 2u);
  for (size_t p = 0; p < 2; ++p) {
    const auto& ra = a.pixels[p].samples[0].rays;
    const auto& rb = b.pixels[p].samples[0].rays;
    ASSERT_EQ(ra.size(), rb.size());
    EXPECT_EQ(a.pixels[p].where, b.pixels[p].where);
    for (size_t i = 0; i < ra.size(); ++i) {
      EXPECT_EQ(ra[i].result.color, rb[i].result.color);
      EXPECT_EQ(ra[i].start.ray.direction, rb[i].start.ray.direction);
      EXPECT_EQ(ra[i].spheres_tested, rb[i].spheres_tested);
      EXPECT_EQ(ra[i].lights.size(), rb[i].lights.size());
      EXPECT_EQ(ra[i].surface.has_value(), rb[i].surface.has_value());
    }
  }
  EXPECT_EQ(a.pixels[1].where, "/pixels/1");
}

}  // namespace
}  // namespace raystep
