#pragma once
// The scene the tracer sees: every object's triangles placed in world space, sharing one
// vertex array, with the materials, lights, camera, background and ambient light Ia.
// It is built from a SceneDescription (scene/description.hpp) by build_scene().
#include <string>
#include <vector>

#include "core/image.hpp"
#include "optics/dispersion.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/material.hpp"
#include "scene/mesh.hpp"

namespace raystep {

// One object: a contiguous range of triangles with the optical properties of its interior
// (SPEC 1: the refraction index NPr and the attenuation coefficient nnn are per object), and
// its optional dispersion (optics/dispersion.hpp), anchored at refraction_index.
struct Object {
  std::string name;
  double refraction_index = 1.0;
  double attenuation = 0.0;  // delta in exp(-delta * d), per world unit
  // n(lambda) of the interior. build_scene sets it for every object: A = refraction_index and
  // B = 0 when the scene gives no "dispersion", so dispersion.index_at(nm) is then the plain
  // index at every wavelength.
  Dispersion dispersion;
  uint32_t first_triangle = 0;
  uint32_t triangle_count = 0;

  // The index at one wavelength; refraction_index itself for an object without dispersion,
  // even one made in code whose `dispersion` was left at its default.
  double index_at(double wavelength_nm) const {
    return dispersion.dispersive() ? dispersion.index_at(wavelength_nm) : refraction_index;
  }
};

struct Texture {
  // The resolved file path, for messages and ray trees; for a texture stored inside a mesh
  // file, "MESH (embedded texture N)".
  std::string path;
  Image image;  // the texels, for the nearest-texel filter
};

struct Scene {
  Camera camera;
  Color background{0.0};
  Color ambient{0.1};  // Ia
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Object> objects;
  std::vector<Vertex> vertices;
  // Empty, or one per vertex: the colours of mesh files that have them (a PLY's, say), which
  // multiply C (shading/vertex_color.hpp); white for the vertices of the other objects.
  std::vector<VertexColor> vertex_colors;
  std::vector<Triangle> triangles;

  Vec3 vertex(uint32_t triangle, int corner) const {
    return vertices[triangles[triangle].v[corner]].position;
  }
  // The unnormalised face normal (B - A) x (C - A): its direction follows the winding.
  Vec3 face_normal(uint32_t triangle) const;
};

}  // namespace raystep
