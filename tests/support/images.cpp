#include "support/images.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep::test {

ImageDifference compare_images(const Image& a, const Image& b, double tolerance,
                               const std::string& diff_path) {
  ImageDifference d;
  d.same_size = a.width() == b.width() && a.height() == b.height();
  if (!d.same_size) return d;
  Image diff(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Color delta = glm::abs(a.at(x, y) - b.at(x, y));
      const double m = std::max({delta.r, delta.g, delta.b});
      d.largest = std::max(d.largest, m);
      if (m > tolerance) ++d.pixels_over;
      diff.set(x, y, glm::min(delta * 4.0, Color(1.0)));
    }
  }
  if (d.pixels_over > 0 && !diff_path.empty()) write_image(diff_path, diff);
  return d;
}

int count_different(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return -1;
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Color p = a.at(x, y), q = b.at(x, y);
      n += std::memcmp(&p, &q, sizeof p) != 0;
    }
  }
  return n;
}

Image render_scene_file(const std::string& relative_path, const RenderOptions& options, int width,
                        int height) {
  SceneDescription d = load_scene_description(source_path(relative_path));
  if (width > 0) d.camera.width = width;
  if (height > 0) d.camera.height = height;
  const Scene scene = build_scene(d);
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  return render_image(scene, *accel, options, textures);
}

}  // namespace raystep::test
