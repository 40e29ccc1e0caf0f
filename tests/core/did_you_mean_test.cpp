// "Did you mean ...?" (core/did_you_mean.hpp): the distance, and which candidate is suggested.
#include "core/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace raystep {
namespace {

TEST(did_you_mean, edit_distance_counts_insertions_deletions_substitutions_and_swaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("omni", "omni"), 0u);
  EXPECT_EQ(edit_distance("", "spot"), 4u);
  EXPECT_EQ(edit_distance("spot", ""), 4u);
  EXPECT_EQ(edit_distance("shadws", "shadows"), 1u);    // a letter left out
  EXPECT_EQ(edit_distance("shadowss", "shadows"), 1u);  // one too many
  EXPECT_EQ(edit_distance("shadaws", "shadows"), 1u);   // one wrong
  EXPECT_EQ(edit_distance("sahdows", "shadows"), 1u);   // two swapped
  EXPECT_EQ(edit_distance("Omni", "omni"), 0u);         // case does not count
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("spot", "omni"), 4u);
  // Symmetric.
  EXPECT_EQ(edit_distance("depth", "dpth"), edit_distance("dpth", "depth"));
}

TEST(did_you_mean, suggests_the_nearest_close_candidate) {
  const std::vector<std::string> stages = {"primary", "frames",  "reflection", "refraction",
                                           "shading", "shadows", "hierarchies"};
  EXPECT_EQ(did_you_mean("shadws", stages), "shadows");
  EXPECT_EQ(did_you_mean("refletion", stages), "reflection");
  EXPECT_EQ(did_you_mean("hierarchy", stages), "hierarchies");
  EXPECT_EQ(did_you_mean("Primary", stages), "primary");
  // The start of one name only.
  EXPECT_EQ(did_you_mean("hier", stages), "hierarchies");
  // Too far from everything, or the start of two names: nothing.
  EXPECT_EQ(did_you_mean("bouncing", stages), std::nullopt);
  EXPECT_EQ(did_you_mean("shad", stages), std::nullopt);
  EXPECT_EQ(did_you_mean("", stages), std::nullopt);
  // A word that is a candidate needs no suggestion.
  EXPECT_EQ(did_you_mean("shadows", stages), std::nullopt);
  EXPECT_EQ(did_you_mean("x", {}), std::nullopt);
}

TEST(did_you_mean, a_short_word_allows_one_slip_only) {
  const std::vector<std::string> kinds = {"omni", "spot", "spot_falloff"};
  EXPECT_EQ(did_you_mean("spto", kinds), "spot");
  EXPECT_EQ(did_you_mean("omi", kinds), "omni");
  EXPECT_EQ(did_you_mean("spot-falloff", kinds), "spot_falloff");
  EXPECT_EQ(did_you_mean("area", kinds), std::nullopt);
  EXPECT_EQ(did_you_mean("sun", kinds), std::nullopt);
  // Option names, as the command line compares them (without their dashes).
  EXPECT_EQ(did_you_mean("dpth", {"depth", "width", "height", "stage"}), "depth");
  EXPECT_EQ(did_you_mean("transp", {"threads", "transparency", "texture-filter"}), "transparency");
}

}  // namespace
}  // namespace raystep
