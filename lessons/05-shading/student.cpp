// Lesson 5: your shading. Write the five functions below, then run, from the repository's root,
//
//     ./scripts/lesson.sh 05
//
// which builds this file, checks your functions against the engine, renders the lesson's scene
// with your code (out/lesson-05-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// At every surface point the engine asks light_factor of each light, then light_terms of each
// light, and adds your terms to the ambient term Ka Ia C (which it computes itself). For a
// smooth triangle it asks interpolate_normal for the shading normal, and for a textured one
// interpolate_uv for the texture coordinates and, with --texture-filter nearest, nearest_texel.
// The lesson's README, section 2, derives what to compute.
#include "student/lesson_api.hpp"

namespace raystep::student {

// What ONE light adds at a surface point, by the Whitted model.
//   m:        the material (m.kd, m.ks, m.phong);
//   c:        the surface colour C at the point (the material's colour or its texel);
//   n:        the unit shading normal, turned towards the viewer;
//   mirror:   the unit mirror direction of the view ray (lesson 3's reflected direction);
//   to_light: the unit direction from the point to the light;
//   arriving: the light as it arrives at the point (its intensity times its light factor).
// Returns LightTerms{n_dot_l, cos_alpha, diffuse, specular}: n_dot_l is n . to_light as it is;
// cos_alpha is the cosine of the angle between to_light and the mirror direction, never below 0
// and 0 when the light is behind the surface; diffuse and specular are the two terms (colours).
LightTerms light_terms(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                       const Vec3& to_light, const Color& arriving) {
  (void)m;
  (void)c;
  (void)n;
  (void)mirror;
  (void)to_light;
  (void)arriving;
  not_written_yet();  // replace this line with your code
}

// The factor, between 0 and 1, by which a light's intensity is multiplied at `point` (world).
//   light.type:      LightType::omni, LightType::spot or LightType::spot_falloff;
//   light.position:  where the light is; light.direction: the unit axis of a spot's cone;
//   light.cone:      Lim, the cone's half-angle, in radians.
// A point at the light's own position gets 1.
double light_factor(const Light& light, const Vec3& point) {
  (void)light;
  (void)point;
  not_written_yet();  // replace this line with your code
}

// The shading normal at the point of barycentric coordinates (u, v) of a triangle A B C whose
// corners carry the unit normals na, nb, nc (the point is (1 - u - v) A + u B + v C).
// Returns a unit vector, or (0, 0, 0) when the blend of the three normals is zero.
Vec3 interpolate_normal(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  (void)na;
  (void)nb;
  (void)nc;
  (void)u;
  (void)v;
  not_written_yet();  // replace this line with your code
}

// The texture coordinates at the point (u, v) of the same triangle, whose corners carry the
// texture coordinates ta, tb, tc.
Vec2 interpolate_uv(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v) {
  (void)ta;
  (void)tb;
  (void)tc;
  (void)u;
  (void)v;
  not_written_yet();  // replace this line with your code
}

// The texel (column, row) that the nearest filter reads for texture coordinates uv in an image
// of width x height texels. Column 0 is the left edge, row 0 the TOP row of the image; uv.x runs
// left to right and uv.y bottom to top, and the texture repeats outside [0, 1). Both results
// stay inside the image.
std::pair<int, int> nearest_texel(int width, int height, const Vec2& uv) {
  (void)width;
  (void)height;
  (void)uv;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.light_terms = raystep::student::light_terms;
  p.light_factor = raystep::student::light_factor;
  p.interpolate_normal = raystep::student::interpolate_normal;
  p.interpolate_uv = raystep::student::interpolate_uv;
  p.nearest_texel = raystep::student::nearest_texel;
}
