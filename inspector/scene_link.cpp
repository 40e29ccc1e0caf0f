#include "scene_link.hpp"

#include <cmath>
#include <filesystem>

#include "accel/factory.hpp"
#include "core/error.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "shading/texture.hpp"
#include "trace/pixel_trace.hpp"
#include "trace/scene_reference.hpp"

namespace raystep::inspect {

namespace fs = std::filesystem;

std::string find_scene(const TreeFile& tree, const std::string& override_path) {
  if (!override_path.empty()) {
    if (!fs::is_regular_file(override_path)) {
      throw InputError("command line", "--scene", "a scene file that exists",
                       "\"" + override_path + "\"");
    }
    return override_path;
  }
  if (tree.scene.empty())
    throw InputError(tree.path, "/scene", "the scene file the tree was traced in", "\"\"");
  // Relative to the tree's folder, as `raystep trace` records it; trees written before it did
  // recorded the path as typed, relative to the folder raystep ran in.
  const std::string beside_tree = scene_path_from_tree(tree.scene, tree.path);
  if (fs::is_regular_file(beside_tree)) return beside_tree;
  if (fs::is_regular_file(tree.scene)) return tree.scene;
  throw InputError(tree.path, "/scene",
                   "a scene file that exists (relative to the tree's folder, or absolute; give it "
                   "with --scene)",
                   "\"" + tree.scene + "\", which is not there");
}

namespace {

std::string pointer_of_ray(const PixelTree& p, size_t sample, size_t ray) {
  return p.where + "/samples/" + std::to_string(sample) + "/rays/" + std::to_string(ray);
}

double largest_difference(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

}  // namespace

Scene load_scene_for(const TreeFile& tree, const std::string& scene_path,
                     std::vector<std::string>* warnings) {
  SceneDescription d = load_scene_description(scene_path, warnings);
  d.camera.width = tree.camera.width;
  d.camera.height = tree.camera.height;
  Scene scene = build_scene(d, warnings);
  scene.camera = tree.camera;

  const size_t triangles = scene.triangles.size();
  const std::string lacks =
      "a triangle of " + scene_path + " (0 to " + std::to_string(int64_t(triangles) - 1) + ")";
  bool warned_moved = false;
  // First the references: a tree naming a triangle the scene lacks was traced in another scene.
  for (const PixelTree& p : tree.pixels) {
    for (size_t s = 0; s < p.samples.size(); ++s) {
      const Sample& sample = p.samples[s];
      for (size_t r = 0; r < sample.rays.size(); ++r) {
        const RayNode& n = sample.rays[r];
        if (n.surface) {
          if (n.surface->triangle >= triangles) {
            throw InputError(tree.path, pointer_of_ray(p, s, r) + "/surface/triangle", lacks,
                             std::to_string(n.surface->triangle));
          }
          double moved = 0;
          for (int k = 0; k < 3; ++k) {
            moved = std::max(moved, largest_difference(scene.vertex(n.surface->triangle, k),
                                                       sample.vertices[r][k]));
          }
          if (moved > 1e-6 * (1.0 + glm::length(sample.vertices[r][0])) && !warned_moved &&
              warnings) {
            warnings->push_back(
                tree.path + ": at " + pointer_of_ray(p, s, r) + "/surface/vertices: triangle " +
                std::to_string(n.surface->triangle) + " is elsewhere in " + scene_path +
                " (moved by up to " + std::to_string(moved) +
                "; was the tree traced with object moves?); the rays are drawn as recorded");
            warned_moved = true;
          }
        }
        for (size_t l = 0; l < n.lights.size(); ++l) {
          const auto& b = n.lights[l].blockers;
          for (size_t k = 0; k < b.size(); ++k) {
            if (b[k] >= triangles) {
              throw InputError(tree.path,
                               pointer_of_ray(p, s, r) + "/lights/" + std::to_string(l) +
                                   "/blockers/" + std::to_string(k),
                               lacks, std::to_string(b[k]));
            }
          }
        }
      }
    }
  }
  if (tree.triangle_count != triangles) {
    throw InputError(tree.path, "/triangle_count",
                     "the " + std::to_string(triangles) + " triangles of " + scene_path +
                         " (is this the scene the tree was traced in?)",
                     std::to_string(tree.triangle_count));
  }
  if (tree.objects.size() != scene.objects.size()) {
    throw InputError(tree.path, "/objects",
                     "the " + std::to_string(scene.objects.size()) + " objects of " + scene_path,
                     std::to_string(tree.objects.size()) + " objects");
  }
  for (size_t i = 0; i < tree.objects.size(); ++i) {
    const TreeObject& a = tree.objects[i];
    const Object& b = scene.objects[i];
    if (a.first_triangle != b.first_triangle || a.triangle_count != b.triangle_count) {
      throw InputError(tree.path, "/objects/" + std::to_string(i),
                       "object \"" + b.name + "\" of " + scene_path + " (triangles " +
                           std::to_string(b.first_triangle) + " to " +
                           std::to_string(int64_t(b.first_triangle) + b.triangle_count - 1) + ")",
                       "\"" + a.name + "\" (triangles " + std::to_string(a.first_triangle) +
                           " to " +
                           std::to_string(int64_t(a.first_triangle) + a.triangle_count - 1) + ")");
    }
  }
  if (tree.lights.size() != scene.lights.size() && warnings) {
    warnings->push_back(tree.path + ": at /lights: " + std::to_string(tree.lights.size()) +
                        " lights, but " + scene_path + " has " +
                        std::to_string(scene.lights.size()) + "; the tree's are drawn");
  }
  if (tree.materials.size() != scene.materials.size() && warnings) {
    warnings->push_back(tree.path + ": at /materials: " + std::to_string(tree.materials.size()) +
                        " materials, but " + scene_path + " has " +
                        std::to_string(scene.materials.size()));
  }
  return scene;
}

PixelTracer::PixelTracer(Scene& scene, const TreeFile& tree)
    : scene_(scene), options_(tree.options) {}
PixelTracer::~PixelTracer() = default;

void PixelTracer::ensure_ready() {
  if (accel_) return;
  if (options_.accel == AccelKind::embree && !have_embree()) {
    // A tree traced with Embree, inspected in a build without it: the BVH finds the same hits.
    notes_.push_back(
        "the tree was traced with Embree, which this build of raystep-inspect "
        "lacks; using the BVH instead (it finds the same hits)");
    options_.accel = AccelKind::bvh;
  }
  accel_ = make_accelerator(scene_, options_);
  textures_ = std::make_unique<TextureSampler>(scene_, options_.texture_filter);
}

PixelTree PixelTracer::trace(int x, int y) {
  ensure_ready();
  const Tracer tracer(scene_, *accel_, options_, *textures_);
  RayTreeRecorder recorder;
  RayCounts counts;
  // The function `raystep trace` calls, so a click shows what the command would write.
  PixelTree p =
      to_pixel_tree(trace_pixel(tracer, x, y, options_.antialias, recorder, counts), scene_);
  p.traced_here = true;
  return p;
}

Image PixelTracer::preview(int max_width) {
  ensure_ready();
  const bool fast = options_.accel == AccelKind::bvh || options_.accel == AccelKind::embree;
  RenderOptions preview_options = options_;
  // A thumbnail at most 480 pixels wide: four samples a pixel (--aa) would quadruple its cost
  // for a difference too small to see at that size.
  preview_options.antialias = false;
  // The BVH is built for the preview and dropped after it: kept, it held 9 MB of the
  // inspector's peak for a picture made once (docs/inspector.md, what opening costs).
  std::unique_ptr<Accelerator> preview_accel;
  if (!fast) {
    preview_options.accel = AccelKind::bvh;
    preview_accel = make_accelerator(scene_, preview_options);
  }
  const Camera full = scene_.camera;
  const int w = std::max(1, std::min(full.width, max_width));
  const int h = std::max(1, static_cast<int>(std::lround(double(full.height) * w / full.width)));
  scene_.camera.width = w;
  scene_.camera.height = h;
  Image image;
  try {
    image = render_image(scene_, fast ? *accel_ : *preview_accel, preview_options, *textures_);
  } catch (...) {
    scene_.camera = full;
    throw;
  }
  scene_.camera = full;
  return image;
}

Image read_render(const std::string& path, const TreeFile& tree) {
  Image image = read_image(path);
  const double want = double(tree.camera.width) / tree.camera.height;
  const double have = double(image.width()) / image.height();
  if (std::abs(have / want - 1.0) > 0.02) {
    throw InputError(path, "",
                     "an image of the tree's shape (" + std::to_string(tree.camera.width) + "x" +
                         std::to_string(tree.camera.height) + " or a scaled copy)",
                     std::to_string(image.width()) + "x" + std::to_string(image.height()));
  }
  return image;
}

}  // namespace raystep::inspect
