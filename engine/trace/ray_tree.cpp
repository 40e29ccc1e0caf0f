#include "trace/ray_tree.hpp"

namespace raystep {

RayTree RayTreeRecorder::take() {
  RayTree out = std::move(tree_);
  tree_ = RayTree{};
  open_.clear();
  if (!out.rays.empty()) out.point = out.rays.front().start.pixel;
  return out;
}

int RayTreeRecorder::begin_ray(const RayStart& start) {
  const int id = static_cast<int>(tree_.rays.size());
  RayNode node;
  node.id = id;
  node.start = start;
  tree_.rays.push_back(std::move(node));
  if (start.parent >= 0) tree_.rays[start.parent].children.push_back(id);
  open_.push_back(id);
  return id;
}

void RayTreeRecorder::surface(int ray, const SurfaceRecord& s) { tree_.rays[ray].surface = s; }
void RayTreeRecorder::secondary(int ray, const SecondaryRecord& s) {
  tree_.rays[ray].secondary = s;
}
void RayTreeRecorder::light(int ray, const LightRecord& l) { tree_.rays[ray].lights.push_back(l); }

void RayTreeRecorder::end_ray(int ray, const RayResult& r) {
  tree_.rays[ray].result = r;
  if (!open_.empty() && open_.back() == ray) open_.pop_back();
}

void RayTreeRecorder::sphere_tested(uint32_t node, bool hit) {
  if (!open_.empty()) tree_.rays[open_.back()].spheres_tested.push_back({node, hit});
}

void RayTreeRecorder::triangles_tested(uint32_t count) {
  if (!open_.empty()) tree_.rays[open_.back()].triangles_tested += count;
}

}  // namespace raystep
