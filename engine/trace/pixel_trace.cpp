#include "trace/pixel_trace.hpp"

#include <array>

namespace raystep {

TracedPixel trace_pixel(const Tracer& tracer, int x, int y, bool antialias,
                        RayTreeRecorder& recorder, RayCounts& counts) {
  TracedPixel p;
  p.x = x;
  p.y = y;
  const SamplePoints points = Tracer::sample_points(x, y, antialias);
  std::array<Color, 4> colors;
  for (int i = 0; i < points.count; ++i) {
    colors[i] = tracer.sample(points.points[i].x, points.points[i].y, counts, &recorder);
    p.samples.push_back(recorder.take());
  }
  p.value = Tracer::combine(colors.data(), points.count);
  return p;
}

Sample to_sample(const RayTree& tree, const Scene& scene) {
  Sample s;
  s.point = tree.point;
  s.color = tree.rays.empty() ? Color(0.0) : tree.root().result.color;
  s.rays = tree.rays;
  for (const RayNode& n : tree.rays) {
    s.frames.push_back(n.start.frame.elements());
    std::array<Vec3, 3> corners{Vec3(0.0), Vec3(0.0), Vec3(0.0)};
    if (n.surface) {
      for (int k = 0; k < 3; ++k) corners[k] = scene.vertex(n.surface->triangle, k);
    }
    s.vertices.push_back(corners);
  }
  return s;
}

PixelTree to_pixel_tree(const TracedPixel& pixel, const Scene& scene) {
  PixelTree p;
  p.x = pixel.x;
  p.y = pixel.y;
  p.value = pixel.value;
  for (const RayTree& tree : pixel.samples) p.samples.push_back(to_sample(tree, scene));
  return p;
}

}  // namespace raystep
