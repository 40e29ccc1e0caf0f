// Ctrl-C during a BVH build: the build of millions of triangles takes seconds, and a run must
// stop at once (core/interrupt.hpp). The build reads the flag as it splits its nodes and throws;
// the command line then exits as interrupted (130), not as bad input.
#include <gtest/gtest.h>

#include <stdexcept>

#include "accel/bvh.hpp"
#include "core/interrupt.hpp"
#include "support/random_triangles.hpp"

namespace raystep {
namespace {

TEST(bvh_interrupt, a_build_stops_when_ctrl_c_was_pressed) {
  const Scene scene = test::random_triangles_scene(2000, 4, -1.5, -0.5, 40, 30);
  EXPECT_NO_THROW(Bvh(scene, 1));
  const bool before = request_interrupt();
  EXPECT_THROW(Bvh(scene, 1), std::runtime_error);
  EXPECT_THROW(Bvh(scene, 0), std::runtime_error);  // with every thread too
  // The flag is the process's: put it back as it was, for the tests that run after this one
  // in the same process.
  if (!before) const_cast<std::atomic<bool>*>(interrupt_flag())->store(false);
  EXPECT_NO_THROW(Bvh(scene, 1));
}

}  // namespace
}  // namespace raystep
