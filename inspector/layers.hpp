#pragma once
// The drawing (drawing.hpp) as VTK poly data: one builder per layer. The window (view.hpp)
// maps them to actors; the export (export_vtp.hpp) writes the same data as .vtp files.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

#include "drawing.hpp"

namespace raystep::inspect {

// Rays as line cells. Cell data: node, sample, kind (RayKind), generation, style (Style),
// open (1: hit nothing), and "colors" (RGB bytes).
vtkSmartPointer<vtkPolyData> rays_polydata(const Drawing& d, const PixelTree& pixel);
// Hit points as vertex cells. Point data: node, sample, object, "normal" (the shading normal,
// also the Normals), "colors".
vtkSmartPointer<vtkPolyData> hits_polydata(const Drawing& d, const PixelTree& pixel);
// Where feelers met blockers, as vertex cells. Point data: node, sample, triangle.
vtkSmartPointer<vtkPolyData> blockers_polydata(const Drawing& d);
// The ends of the rays that hit nothing, with their directions (for the arrowheads).
vtkSmartPointer<vtkPolyData> open_ends_polydata(const Drawing& d, const PixelTree& pixel);

// The scene's triangles, shared vertices, vertex normals. Cell data: object, material, "colors"
// (the material's colour).
vtkSmartPointer<vtkPolyData> mesh_polydata(const Scene& scene);
// The same triangles in pieces of at most `max_triangles`, in order, each with only the vertices
// its triangles use: drawn one piece at a time, a software renderer holds one piece's triangles
// binned at once, not the whole scene's (view_build.cpp, build_meshes).
std::vector<vtkSmartPointer<vtkPolyData>> mesh_pieces(const Scene& scene, size_t max_triangles);

// One test of a bounding sphere by a ray.
struct SphereVisit {
  uint32_t sphere = 0;
  bool hit = false;
  NodeRef node;
};
// The tests made by `only` when given, else by every ray the filter lets through.
std::vector<SphereVisit> sphere_visits(const PixelTree& pixel, const Filter& filter,
                                       std::optional<NodeRef> only);
// Sphere centres as vertex cells, with point data radius (the scalars), sphere, level, hit,
// node, sample (-1 when not a visit).
vtkSmartPointer<vtkPolyData> sphere_centers(const TreeFile& tree,
                                            const std::vector<SphereVisit>& visits);
// The spheres of one level of the tree, each marked hit (1), missed (0) or untested (-1) by
// `visits`.
vtkSmartPointer<vtkPolyData> sphere_level_centers(const TreeFile& tree, int level,
                                                  const std::vector<SphereVisit>& visits);
// Centres made into sphere surfaces (the arrays carried to every point of each sphere).
vtkSmartPointer<vtkPolyData> sphere_surfaces(vtkPolyData* centers, int resolution);
int max_sphere_level(const TreeFile& tree);

// The camera: the eye (a vertex), the four edges from it to the screen's corners and the
// screen's outline (lines). Cell data "part": 0 eye, 1 frustum, 2 screen.
vtkSmartPointer<vtkPolyData> camera_polydata(const Camera& c);
// The screen's corners: bottom-left, bottom-right, top-left (for the image on it).
std::array<Vec3, 3> screen_corners(const Camera& c);

// Lights as vertex cells with point data index, type (0 omni, 1 spot, 2 spot_falloff), cone
// (degrees) and direction.
vtkSmartPointer<vtkPolyData> lights_polydata(const TreeFile& tree);
// A spot's cone: apex at the light, opening along its direction with its half-angle, `length` long.
vtkSmartPointer<vtkPolyData> spot_cone(const Light& light, double length);

// A ray drawing's bounds (with the camera's eye and screen), for fitting the view.
std::array<double, 6> bounds_of(const Drawing& d, const Camera& c, bool with_camera);

// A legend symbol: a bar from x 0 to 1, `half_height` above and below its middle. The legend
// scales a symbol to its box, and a bare line would sit on the box's floor.
vtkSmartPointer<vtkPolyData> bar_symbol(double half_height);

}  // namespace raystep::inspect
