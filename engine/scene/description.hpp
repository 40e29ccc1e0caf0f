#pragma once
// A scene as its file describes it (docs/scene-format.md): what a person wrote, before meshes
// are generated, imported, transformed and flattened into a Scene. Saving writes this back, so
// load -> save -> load -> save gives the same file, and an imported mesh stays a file name.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/named_values.hpp"
#include "optics/dispersion.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"

namespace raystep {

// One step of an object's placement, applied in the order written.
struct TransformStep {
  enum class Kind { scale, rotate_x, rotate_y, rotate_z, translate };
  Kind kind = Kind::translate;
  Vec3 value{0.0};       // scale factors or translation
  double degrees = 0.0;  // for rotations (scene files use degrees; the engine radians)
};
using Transform = std::vector<TransformStep>;

// The steps' names in a scene file's "transform" (each step is {"name": value}).
inline constexpr NameTable<TransformStep::Kind, 5> kTransformStepNames = {{
    {TransformStep::Kind::scale, "scale"},
    {TransformStep::Kind::rotate_x, "rotate_x"},
    {TransformStep::Kind::rotate_y, "rotate_y"},
    {TransformStep::Kind::rotate_z, "rotate_z"},
    {TransformStep::Kind::translate, "translate"},
}};

// The built-in parametric figures, made into triangle meshes (the original's menu of figures).
struct SphereShape {
  Vec3 center{0.0};
  double radius = 1.0;
  int subdivisions = 3;  // an icosahedron split this many times: 20 * 4^n triangles
};
struct BoxShape {
  Vec3 min{-0.5}, max{0.5};
};
struct PlaneShape {  // a square in the XZ plane at height y, facing +Y
  Vec3 center{0.0};
  double size = 10.0;
  int divisions = 1;             // cells per side
  std::string checker_material;  // when set, cells alternate with this material
};
struct CylinderShape {  // axis along +Y from base centre
  Vec3 base{0.0};
  double radius = 0.5, height = 1.0;
  int segments = 32;
  bool caps = true;
};
using Shape = std::variant<SphereShape, BoxShape, PlaneShape, CylinderShape>;

struct InlineMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // empty, or one per vertex
  std::vector<Vec2> uvs;      // empty, or one per vertex
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<std::string> triangle_materials;  // empty, or one material name per triangle
};

struct MeshFile {
  std::string path;  // as written; relative to the scene file's folder
};

// An object's optional "dispersion" as written: an Abbe number V_d, or Cauchy's B in um^2.
// Either is anchored at the object's refraction_index, taken as n_d (optics/dispersion.hpp).
struct DispersionDescription {
  enum class Kind { abbe, cauchy_b };
  Kind kind = Kind::abbe;
  double value = 0.0;
};

struct ObjectDescription {
  std::string name;
  std::variant<MeshFile, Shape, InlineMesh> geometry;
  // A name in SceneDescription::materials. "" only for a mesh file: its own materials are used
  // (scene/mesh_material.hpp), and a material named here always wins over them.
  std::string material;
  std::optional<bool> smooth;  // overrides the material's smooth flag for this object
  Transform transform;
  // None: 1, or, for an object taking a mesh file's materials (and giving no dispersion), the
  // IOR of the file's transparent materials.
  std::optional<double> refraction_index;
  double attenuation = 0.0;
  std::optional<DispersionDescription> dispersion;  // none: the same index at every wavelength

  bool uses_mesh_materials() const {
    return material.empty() && std::holds_alternative<MeshFile>(geometry);
  }
  double index() const { return refraction_index.value_or(1.0); }
};

// A camera as written: it looks at a point or along a direction.
// The original program's camera controls (SPEC 8): turns in degrees, moves in world units.
struct CameraMove {
  enum class Kind { turn_right, turn_up, roll, move_right, move_up, move_forward };
  Kind kind = Kind::turn_right;
  double amount = 0.0;
};

// The moves' names in a scene file's camera "moves" (each move is {"name": amount}).
inline constexpr NameTable<CameraMove::Kind, 6> kCameraMoveNames = {{
    {CameraMove::Kind::turn_right, "turn_right"},
    {CameraMove::Kind::turn_up, "turn_up"},
    {CameraMove::Kind::roll, "roll"},
    {CameraMove::Kind::move_right, "move_right"},
    {CameraMove::Kind::move_up, "move_up"},
    {CameraMove::Kind::move_forward, "move_forward"},
}};

struct CameraDescription {
  Vec3 position{0.0, 0.0, 5.0};
  std::optional<Vec3> look_at;
  std::optional<Vec3> direction;
  Vec3 up{0.0, 1.0, 0.0};
  double screen_distance = 1.0;
  double screen_width = 1.0;
  int width = 320, height = 240;
  std::vector<CameraMove> moves;  // applied in order after placing the camera
};

// The original's scene moves (SPEC 8): the whole scene rotated and moved about the world
// origin, after each object's own transform, optionally with the lights.
struct SceneMoveDescription {
  Transform transform;
  bool move_lights = false;
};

struct LightDescription {
  std::string name;
  Light light;  // angles in radians inside; the file gives the cone in degrees
};

struct MaterialDescription {
  Material material;    // material.texture is set when the scene is built
  std::string texture;  // image file, relative to the scene file's folder; "" = none
};

struct SceneDescription {
  std::string file;  // where it was loaded from ("" when built in memory): for messages and paths
  CameraDescription camera;
  Color background{0.0};
  Color ambient{0.1};
  std::vector<LightDescription> lights;
  std::vector<MaterialDescription> materials;
  std::vector<ObjectDescription> objects;
  SceneMoveDescription scene_move;
};

// The camera a description implies, its moves applied.
Camera make_camera(const CameraDescription& d);

// The index n(lambda) an object's description implies: its dispersion anchored at its
// refraction_index, or that index at every wavelength (B = 0) when it has none.
Dispersion make_dispersion(const ObjectDescription& d);

}  // namespace raystep
