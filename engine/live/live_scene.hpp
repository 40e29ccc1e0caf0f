#pragma once
// The state a live session edits (docs/live.md): the scene description and the render options,
// and what the tracer needs built from them -- the scene, the accelerator, the texture sampler --
// rebuilt only as far as a change needs: a camera turn or a light edit rebuilds no accelerator,
// so the first coarse pass after it comes at once; an object move rebuilds the scene and refits
// the BVH over its moved triangles (docs/architecture.md, "The live mode").
#include <memory>
#include <string>
#include <vector>

#include "accel/accelerator.hpp"
#include "render/options.hpp"
#include "scene/description.hpp"
#include "scene/moves.hpp"
#include "scene/scene.hpp"
#include "shading/texture.hpp"

namespace raystep {

class LiveScene {
 public:
  LiveScene(SceneDescription description, RenderOptions options);
  ~LiveScene();
  LiveScene(const LiveScene&) = delete;
  LiveScene& operator=(const LiveScene&) = delete;

  enum class Change { camera, objects, lights, options, everything };
  SceneDescription& description();  // edit, then call changed()
  RenderOptions& options();
  const SceneDescription& description() const;
  const RenderOptions& options() const;
  void changed(Change what);

  // Brings the scene, accelerator and texture sampler up to date, rebuilding only what the
  // changes since the last call need (a camera move rebuilds no accelerator; a light edit
  // neither; an object move rebuilds the scene and refits its BVH -- builds the accelerator
  // when it is not a BVH, the triangles changed, or after 8 refits in a row; an options change
  // rebuilds the accelerator only when the accelerator kind (resolved) changes -- or the triangle
  // test or sphere order it was built for --, the sampler when the texture filter changes). Throws
  // InputError as build_scene does; the scene, accelerator and sampler are then those of the
  // last prepare that succeeded, and the changes stay pending.
  void prepare();
  const Scene& scene() const;
  const Accelerator& accelerator() const;
  const TextureSampler& textures() const;
  // The warnings of the last scene build (build_scene's).
  const std::vector<std::string>& warnings() const;

  // The moves of the original program, each as one step of the given size (live_steps.hpp),
  // applied through apply_moves so that N presses equal the CLI flags with N times the step:
  // presses of one key in a row are summed (scale: multiplied) into one apply_moves on the
  // description as it stood before the first, so the scene holds one transform step, and
  // the camera one turn, for the run. Throws InputError for an unknown object name.
  void move(const SceneMoves& moves);  // camera and/or objects (and lights when moves.move_lights)

  // Lights: add one at the origin with intensity 1, as the original did (an omni light); returns
  // its index. delete_light throws std::out_of_range for an index it lacks.
  int add_light();
  void delete_light(int index);

  // How often each part was built, for tests and the live bench.
  struct Builds {
    int scenes = 0;
    int accelerators = 0;
    int refits = 0;  // object moves that refitted the BVH (Bvh::refit) instead of building one
    int samplers = 0;
    // Mesh files read: every scene build reads them again. Not cached: the bunny's import is
    // about 20 ms of an object move, its BVH's build 120 ms or more (bench/README.md, "live").
    int imported_meshes = 0;
  };
  const Builds& builds() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace raystep
