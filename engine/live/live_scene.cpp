#include "live/live_scene.hpp"

#include <optional>
#include <stdexcept>

#include "accel/bvh.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"

namespace raystep {

namespace {

// What an accelerator was built for: its kind, and for the two that test triangles themselves
// (brute force and the sphere tree) the stage's triangle test, and for the sphere tree the order
// of its children (accel/factory.hpp). The BVH and Embree have their own test.
struct AccelKey {
  AccelKind kind = AccelKind::bvh;
  TriangleTest test = TriangleTest::frame;
  bool nearest_first = true;
  bool operator==(const AccelKey&) const = default;
};

AccelKey accel_key(const RenderOptions& o) {
  AccelKey k;
  k.kind = resolve_accel(o);
  const bool tests_triangles = k.kind == AccelKind::brute || k.kind == AccelKind::spheres;
  if (tests_triangles) k.test = Tracer::triangle_test_for(o.stage);
  if (k.kind == AccelKind::spheres) k.nearest_first = o.sphere_tree_nearest_first;
  return k;
}

// An object move changes where triangles are, not which: the same triangles in the same order
// (each with its corners and material), so a BVH over them can be refitted (Bvh::refit) instead
// of built again. A move can still change the list: a scale that makes a triangle degenerate
// drops it.
bool same_triangles(const Scene& a, const Scene& b) {
  if (a.triangles.size() != b.triangles.size()) return false;
  for (size_t i = 0; i < a.triangles.size(); ++i) {
    if (a.triangles[i].v != b.triangles[i].v || a.triangles[i].material != b.triangles[i].material)
      return false;
  }
  return true;
}

// A refitted tree keeps the shape that suited the old places; after this many refits in a row
// the next object move builds it anew, so that a long session's renders do not slow down.
constexpr int kRefitsBeforeBuild = 8;

// The camera, lights, background and ambient light of a description, through build_scene itself
// (so its checks and messages hold), without the objects: what a camera move or a light edit
// changes, at the cost of a few lights.
Scene camera_and_lights(const SceneDescription& d) {
  SceneDescription shallow;
  shallow.file = d.file;
  shallow.camera = d.camera;
  shallow.background = d.background;
  shallow.ambient = d.ambient;
  shallow.lights = d.lights;
  shallow.scene_move = d.scene_move;
  return build_scene(shallow);
}

// The one field a move of a single key sets, or -1 for a move of none or several.
int single_field(const SceneMoves& m) {
  const bool set[] = {
      m.scale != 1.0,          m.rotate_x != 0,   m.rotate_y != 0,    m.rotate_z != 0,
      m.translate.size() == 3, m.turn_right != 0, m.turn_up != 0,     m.roll != 0,
      m.move_right != 0,       m.move_up != 0,    m.move_forward != 0};
  int field = -1;
  for (int i = 0; i < int(std::size(set)); ++i) {
    if (!set[i]) continue;
    if (field >= 0) return -1;
    field = i;
  }
  return field;
}

// Two presses of one key: the sum of their moves (scale: the product), as one SceneMoves.
std::optional<SceneMoves> summed(const SceneMoves& run, const SceneMoves& next) {
  const int field = single_field(next);
  if (field < 0 || field != single_field(run) || run.objects != next.objects ||
      run.move_lights != next.move_lights)
    return std::nullopt;
  SceneMoves s = run;
  s.scale *= next.scale;
  s.rotate_x += next.rotate_x;
  s.rotate_y += next.rotate_y;
  s.rotate_z += next.rotate_z;
  if (next.translate.size() == 3) {
    for (int k = 0; k < 3; ++k) s.translate[k] += next.translate[k];
  }
  s.turn_right += next.turn_right;
  s.turn_up += next.turn_up;
  s.roll += next.roll;
  s.move_right += next.move_right;
  s.move_up += next.move_up;
  s.move_forward += next.move_forward;
  return s;
}

}  // namespace

struct LiveScene::State {
  SceneDescription description;
  RenderOptions options;
  // What changed since the last prepare().
  bool camera = true, objects = true, lights = true, options_changed = true;
  // Built by prepare(). The scene keeps its address (the sampler holds a reference to it).
  std::unique_ptr<Scene> scene = std::make_unique<Scene>();
  std::unique_ptr<Accelerator> accel;
  AccelKey accel_built_for;
  std::unique_ptr<TextureSampler> sampler;
  std::vector<std::string> warnings;
  Builds builds;
  // A run of presses of one key: the description before the first, and their sum.
  struct Run {
    SceneDescription before;
    SceneMoves moves;
  };
  std::optional<Run> run;
};

LiveScene::LiveScene(SceneDescription description, RenderOptions options)
    : state_(std::make_unique<State>()) {
  state_->description = std::move(description);
  state_->options = options;
}

LiveScene::~LiveScene() = default;

SceneDescription& LiveScene::description() { return state_->description; }
RenderOptions& LiveScene::options() { return state_->options; }
const SceneDescription& LiveScene::description() const { return state_->description; }
const RenderOptions& LiveScene::options() const { return state_->options; }

void LiveScene::changed(Change what) {
  State& s = *state_;
  // An edit between two presses ends the run: the next press starts from the edited scene.
  s.run.reset();
  switch (what) {
    case Change::camera:
      s.camera = true;
      break;
    case Change::objects:
      s.objects = true;
      break;
    case Change::lights:
      s.lights = true;
      break;
    case Change::options:
      s.options_changed = true;
      break;
    case Change::everything:
      s.camera = s.objects = s.lights = s.options_changed = true;
      break;
  }
}

void LiveScene::prepare() {
  State& s = *state_;
  const AccelKey key = accel_key(s.options);
  if (s.objects) {
    // Everything: build_scene makes the camera and lights too. Built aside first, so that a
    // scene it refuses leaves the last good one in place.
    std::vector<std::string> warnings;
    Scene fresh = build_scene(s.description, &warnings);
    // The sampler's pyramids point into the scene's textures (shading/mip_pyramid.hpp): when
    // the new scene has the same texture files, it takes the old textures over, where they are
    // in memory, and the sampler stays; otherwise the sampler is built again.
    const auto paths = [](const Scene& scene) {
      std::vector<std::string> p;
      for (const auto& t : scene.textures) p.push_back(t.path);
      return p;
    };
    const bool same_textures = s.sampler && paths(fresh) == paths(*s.scene);
    if (same_textures) fresh.textures = std::move(s.scene->textures);
    // The BVH of the same triangles is refitted: a few milliseconds where a build of the
    // showcase takes 110-170 ms, most of an object move's wait (bench/README.md, "live").
    auto* bvh = dynamic_cast<Bvh*>(s.accel.get());
    const bool refit = bvh != nullptr && key == s.accel_built_for &&
                       bvh->stats().refits < kRefitsBeforeBuild && same_triangles(fresh, *s.scene);
    if (!refit) s.accel.reset();  // it searched the scene about to be replaced
    *s.scene = std::move(fresh);
    ++s.builds.scenes;
    for (const auto& o : s.description.objects)
      s.builds.imported_meshes += std::holds_alternative<MeshFile>(o.geometry);
    s.warnings = std::move(warnings);
    if (refit) {
      bvh->refit(*s.scene, s.options.threads);
      ++s.builds.refits;
    } else {
      s.accel = make_accelerator(*s.scene, s.options);
      s.accel_built_for = key;
      ++s.builds.accelerators;
    }
    if (!same_textures || s.sampler->filter() != s.options.texture_filter) {
      s.sampler = std::make_unique<TextureSampler>(*s.scene, s.options.texture_filter);
      ++s.builds.samplers;
    }
  } else {
    if (s.camera || s.lights) {
      Scene fresh = camera_and_lights(s.description);
      s.scene->camera = fresh.camera;
      s.scene->lights = std::move(fresh.lights);
      s.scene->background = fresh.background;
      s.scene->ambient = fresh.ambient;
    }
    if (s.options_changed || !s.accel) {
      if (!s.accel || key != s.accel_built_for) {
        s.accel = make_accelerator(*s.scene, s.options);
        s.accel_built_for = key;
        ++s.builds.accelerators;
      }
      if (!s.sampler || s.sampler->filter() != s.options.texture_filter) {
        s.sampler = std::make_unique<TextureSampler>(*s.scene, s.options.texture_filter);
        ++s.builds.samplers;
      }
    }
  }
  s.camera = s.objects = s.lights = s.options_changed = false;
}

const Scene& LiveScene::scene() const { return *state_->scene; }
const Accelerator& LiveScene::accelerator() const {
  if (!state_->accel) throw std::logic_error("LiveScene::accelerator before prepare()");
  return *state_->accel;
}
const TextureSampler& LiveScene::textures() const {
  if (!state_->sampler) throw std::logic_error("LiveScene::textures before prepare()");
  return *state_->sampler;
}
const std::vector<std::string>& LiveScene::warnings() const { return state_->warnings; }
const LiveScene::Builds& LiveScene::builds() const { return state_->builds; }

void LiveScene::move(const SceneMoves& moves) {
  State& s = *state_;
  if (!moves.moves_objects() && !moves.moves_camera()) return;
  // Presses of one key in a row: one apply_moves of their sum on the scene before the first,
  // so N presses give the description the flag of N steps gives (and a single transform step).
  std::optional<SceneMoves> sum;
  if (s.run) sum = summed(s.run->moves, moves);
  if (sum) {
    SceneDescription d = s.run->before;
    apply_moves(*sum, d);  // throws before anything changes
    s.description = std::move(d);
    s.run->moves = *sum;
  } else {
    SceneDescription d = s.description;
    apply_moves(moves, d);
    s.run = State::Run{std::move(s.description), moves};
    s.description = std::move(d);
  }
  if (moves.moves_camera()) s.camera = true;
  if (moves.moves_objects()) s.objects = true;  // and the lights with them: a full build
}

int LiveScene::add_light() {
  State& s = *state_;
  s.run.reset();
  LightDescription l;  // an omni light at the origin, intensity 1 (scene/light.hpp's defaults)
  for (int n = int(s.description.lights.size()) + 1;; ++n) {
    const std::string name = "light " + std::to_string(n);
    bool taken = false;
    for (const auto& other : s.description.lights) taken = taken || other.name == name;
    if (!taken) {
      l.name = name;
      break;
    }
  }
  s.description.lights.push_back(l);
  s.lights = true;
  return int(s.description.lights.size()) - 1;
}

void LiveScene::delete_light(int index) {
  State& s = *state_;
  if (index < 0 || index >= int(s.description.lights.size()))
    throw std::out_of_range("LiveScene::delete_light: no light " + std::to_string(index));
  s.run.reset();
  s.description.lights.erase(s.description.lights.begin() + index);
  s.lights = true;
}

}  // namespace raystep
