#pragma once
// Comparing images with a tolerance, and rendering a scene in-process, for lesson and stage
// tests. On a failed comparison the difference image is written, so a person can look.
#include <string>

#include "core/image.hpp"
#include "render/options.hpp"

namespace raystep::test {

struct ImageDifference {
  bool same_size = false;
  int pixels_over = 0;   // pixels whose largest channel difference exceeds the tolerance
  double largest = 0.0;  // the largest channel difference
};

// Compares channel by channel; writes |a - b| scaled x4 to diff_path when any pixel is over.
ImageDifference compare_images(const Image& a, const Image& b, double tolerance,
                               const std::string& diff_path);

// How many pixels differ at all, bit for bit (their floats' bytes, so that even -0 against 0
// counts), for "equal pixel for pixel" checks; -1 when the sizes differ.
int count_different(const Image& a, const Image& b);

// Loads, builds and renders a scene file (path relative to the repository).
Image render_scene_file(const std::string& relative_path, const RenderOptions& options,
                        int width = 0, int height = 0);

}  // namespace raystep::test
