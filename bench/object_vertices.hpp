#pragma once
// An object's vertices renumbered from 0, as the scene exporters write them: POV-Ray's mesh2
// (raystep-pov-export) and Tachyon's VERTEXARRAY (raystep-tachyon-export) both index the
// vertices of one object, while raystep's Scene numbers every vertex of the scene together.
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "scene/scene.hpp"

namespace raystep::bench {

struct ObjectVertices {
  std::vector<uint32_t> order;         // the scene's vertex index of each local vertex
  std::map<uint32_t, uint32_t> local;  // scene vertex index -> local index
  std::set<uint32_t> materials;        // the materials the object's triangles use
};

inline ObjectVertices object_vertices(const Scene& scene, const Object& object) {
  ObjectVertices o;
  for (uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count; ++t) {
    for (uint32_t v : scene.triangles[t].v) {
      if (o.local.emplace(v, uint32_t(o.order.size())).second) o.order.push_back(v);
    }
    o.materials.insert(scene.triangles[t].material);
  }
  return o;
}

}  // namespace raystep::bench
