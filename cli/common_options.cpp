#include "common_options.hpp"

#include <sys/resource.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "command_line_errors.hpp"
#include "core/error.hpp"
#include "render/material_warnings.hpp"
#include "scene/build.hpp"
#include "scene/limits.hpp"
#include "scene/scene_json.hpp"

namespace raystep::cli {

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("scene", o.scene_path, "Scene file (JSON, docs/scene-format.md)")->required();
  app.add_option("--stage", o.stage, "Features on, in lesson order")
      ->check(one_of(stage_names()))
      ->capture_default_str();
  app.add_option("--width", o.width, "Image width in pixels (default: the scene's)")
      ->check(CLI::Range(1, limits::kMaxImageSide));
  app.add_option("--height", o.height, "Image height in pixels (default: the scene's)")
      ->check(CLI::Range(1, limits::kMaxImageSide));
  app.add_option("--depth", o.depth, "Recursion depth: rays of this generation return Ia")
      ->check(CLI::Range(1, limits::kMaxDepth))
      ->capture_default_str();
  app.add_option("--min-weight", o.min_weight,
                 "Adaptive depth: rays that count for less than this in their pixel return Ia "
                 "(0: off)")
      ->check(finite_range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--transparency", o.transparency,
                 "Transparency model: simple (Kr, Kt of the triangle) or refraction (Fresnel)")
      ->check(one_of(transparency_names()))
      ->capture_default_str();
  app.add_flag("--no-shadows{true},--shadows{false}", o.no_shadows,
               "Shadow feelers off or on (on by default from stage shadows)");
  app.add_flag("--aa", o.aa, "Anti-aliasing: four rays per pixel at (i+-0.25, j+-0.25)");
  app.add_option("--threads", o.threads, "Threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--accel", o.accel, "Accelerator: " + joined(accel_names()))
      ->check(one_of(accel_names()))
      ->capture_default_str();
  app.add_option("--texture-filter", o.texture_filter, "nearest (the original's) or mipmap")
      ->check(one_of(texture_filter_names()))
      ->capture_default_str();
  app.add_option("--sphere-order", o.sphere_order,
                 "Sphere tree child order: original (as stored) or nearest-first")
      ->check(one_of(sphere_order_names()))
      ->capture_default_str();
  app.add_option("--screen-distance", o.screen_distance, "Camera-to-screen distance h")
      ->check(finite_range(1e-9, 1e6));
  add_move_options(app, o.moves);
}

namespace {
// The value an option's name means. The parser has checked the name (one_of), but
// CommonOptions filled in by code could still hold one that no value has.
template <class T>
T named(std::optional<T> value, const char* option, const std::string& name,
        const std::vector<std::string>& names) {
  if (!value) throw InputError("command line", option, "one of " + joined(names), name);
  return *value;
}
}  // namespace

RenderOptions to_render_options(const CommonOptions& o) {
  RenderOptions r;
  r.stage = named(parse_stage(o.stage), "--stage", o.stage, stage_names());
  r.depth = o.depth;
  r.min_weight = o.min_weight;
  r.transparency = named(parse_transparency(o.transparency), "--transparency", o.transparency,
                         transparency_names());
  r.shadows = !o.no_shadows;
  r.antialias = o.aa;
  r.threads = o.threads;
  r.texture_filter = named(parse_texture_filter(o.texture_filter), "--texture-filter",
                           o.texture_filter, texture_filter_names());
  r.sphere_tree_nearest_first = named(parse_sphere_order(o.sphere_order), "--sphere-order",
                                      o.sphere_order, sphere_order_names());
  r.accel = named(parse_accel(o.accel), "--accel", o.accel, accel_names());
  return r;
}

SceneDescription load_and_move(const CommonOptions& o) {
  std::vector<std::string> warnings;
  SceneDescription d = load_scene_description(o.scene_path, &warnings);
  // Materials that the chosen transparency model will show otherwise than their numbers ask.
  const RenderOptions chosen = to_render_options(o);
  for (auto& w : material_warnings(d, chosen.stage, chosen.transparency))
    warnings.push_back(std::move(w));
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  if (o.width > 0) d.camera.width = o.width;
  if (o.height > 0) d.camera.height = o.height;
  if (int64_t{d.camera.width} * d.camera.height > limits::kMaxImagePixels) {
    throw InputError("command line", "--width/--height",
                     "at most " + std::to_string(limits::kMaxImagePixels) + " pixels",
                     std::to_string(int64_t{d.camera.width} * d.camera.height));
  }
  if (o.screen_distance > 0) d.camera.screen_distance = o.screen_distance;
  apply_moves(o.moves, d);
  return d;
}

CLI::Validator finite_range(double min, double max) {
  std::ostringstream range;
  range << "from " << min << " to " << max;
  return CLI::Validator(
      [min, max, text = range.str()](std::string& input) -> std::string {
        double value = 0;
        // Written as "inside" rather than "not outside", so that NaN fails it.
        const bool inside = CLI::detail::lexical_cast(input, value) && value >= min && value <= max;
        return inside ? "" : "expected a number " + text + ", found " + input;
      },
      "NUMBER " + range.str());
}

int run_within_limits(const std::string& scene_path, const std::function<int()>& run) {
  const std::string lower = "; lower the image size, --depth, --threads or the scene's detail";
  try {
    return run();
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw InputError(scene_path, "", "a run that fits in " + memory_limit_text(),
                     "one that does not (out of memory)" + lower);
  } catch (const std::system_error& e) {
    // std::thread refuses a thread with EAGAIN when its stack finds no room (ulimit -v).
    if (e.code() != std::errc::resource_unavailable_try_again) throw;
    throw InputError(scene_path, "", "a run whose threads fit in " + memory_limit_text(),
                     std::string("a thread refused: ") + e.what() + lower);
  } catch (const std::runtime_error& e) {
    // TBB's thread pool says so in a runtime_error of its own ("pthread_create has failed: ").
    if (std::string_view(e.what()).rfind("pthread_create has failed", 0) != 0) throw;
    throw InputError(scene_path, "", "a run whose threads fit in " + memory_limit_text(),
                     std::string("a thread refused: ") + e.what() + lower);
  }
}

std::string memory_limit_text() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) {
    return "the memory of this machine";
  }
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << static_cast<double>(limit.rlim_cur) / (1024.0 * 1024.0 * 1024.0)
    << " GiB limit of ulimit -v";
  return "the " + s.str();
}

}  // namespace raystep::cli
