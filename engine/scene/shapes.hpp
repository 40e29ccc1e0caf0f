#pragma once
// The built-in parametric figures as triangle meshes. Each is closed where the figure is
// (sphere, box, capped cylinder) and vertices on shared edges have identical coordinates, so
// the tie rule of the triangle tests lets no ray slip through (lesson 2).
#include "scene/description.hpp"
#include "scene/mesh.hpp"

namespace raystep {

// Triangles use local material 0, except a checker plane's second colour, local material 1.
Mesh make_shape_mesh(const Shape& shape);

Mesh make_sphere(const SphereShape& s);  // subdivided icosahedron, radial normals
Mesh make_box(const BoxShape& b);        // 12 triangles, face normals
Mesh make_plane(const PlaneShape& p);    // a grid facing +Y
Mesh make_cylinder(const CylinderShape& c);

}  // namespace raystep
