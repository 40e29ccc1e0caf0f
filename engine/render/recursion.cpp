#include "render/recursion.hpp"

#include "plugins/plug_ins.hpp"

namespace raystep {

Frame child_frame(const Frame& parent, const Vec3& origin_in_frame,
                  const Vec3& direction_in_frame) {
  // Lesson 2's two functions, whoever wrote them: the local frame L, then L * M.
  return plugged::compose(plugged::from_ray(origin_in_frame, direction_in_frame), parent);
}

}  // namespace raystep
