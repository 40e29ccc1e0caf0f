#include "region_layers.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace raystep::inspect {

namespace {

// `count` cells of `size` consecutive points each (0 1 | 2 3 | ... for lines), made at once.
vtkSmartPointer<vtkCellArray> consecutive_cells(vtkIdType count, vtkIdType size) {
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(count + 1);
  connectivity->SetNumberOfValues(count * size);
  for (vtkIdType i = 0; i <= count; ++i) offsets->SetValue(i, i * size);
  for (vtkIdType i = 0; i < count * size; ++i) connectivity->SetValue(i, i);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkIntArray> int_array(const char* name, vtkIdType count) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(count);
  return a;
}

std::array<unsigned char, 3> bytes_of(const Color& c) {
  auto byte = [](double x) {
    return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  return {byte(c.r), byte(c.g), byte(c.b)};
}

vtkSmartPointer<vtkUnsignedCharArray> color_array(vtkIdType count) {
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName("colors");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(count);
  return a;
}

void set_point(vtkPoints* p, vtkIdType i, const Vec3& v) { p->SetPoint(i, v.x, v.y, v.z); }

// Vertex cells at the given points, with each one's pixel, sample and node.
template <class Item>
vtkSmartPointer<vtkPolyData> vertices(const std::vector<Item>& items,
                                      const std::vector<int32_t>& pixel_of,
                                      const std::vector<uint32_t>& which) {
  const auto n = static_cast<vtkIdType>(which.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  auto pixel = int_array("pixel", n), sample = int_array("sample", n), node = int_array("node", n);
  for (vtkIdType i = 0; i < n; ++i) {
    const Item& it = items[which[i]];
    set_point(points, i, it.point);
    pixel->SetValue(i, pixel_of[which[i]]);
    sample->SetValue(i, it.node.sample);
    node->SetValue(i, it.node.id);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(consecutive_cells(n, 1));
  for (auto* a : {pixel.Get(), sample.Get(), node.Get()}) pd->GetPointData()->AddArray(a);
  return pd;
}

}  // namespace

vtkSmartPointer<vtkPolyData> region_rays_polydata(const RegionBundle& b,
                                                  const std::vector<uint32_t>& segments) {
  const auto n = static_cast<vtkIdType>(segments.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2 * n);
  // The ray's identity only: the rest of what a ray is, the panel reads from the tree.
  auto pixel = int_array("pixel", n), sample = int_array("sample", n), node = int_array("node", n);
  auto colors = color_array(n);
  std::array<std::array<unsigned char, 3>, kStyleCount> style_bytes;
  for (int s = 0; s < kStyleCount; ++s) style_bytes[s] = bytes_of(palette::style(Style(s)));
  for (vtkIdType i = 0; i < n; ++i) {
    const Segment& s = b.all.segments[segments[i]];
    const int p = b.segment_pixel[segments[i]];
    set_point(points, 2 * i, s.a);
    set_point(points, 2 * i + 1, s.b);
    pixel->SetValue(i, p);
    sample->SetValue(i, s.node.sample);
    node->SetValue(i, s.node.id);
    colors->SetTypedTuple(i, style_bytes[static_cast<int>(s.style)].data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(consecutive_cells(n, 2));
  for (auto* a : {pixel.Get(), sample.Get(), node.Get()}) pd->GetCellData()->AddArray(a);
  pd->GetCellData()->SetScalars(colors);
  return pd;
}

vtkSmartPointer<vtkPolyData> region_hits_polydata(const RegionBundle& b,
                                                  const std::vector<uint32_t>& hits) {
  return vertices(b.all.hits, b.hit_pixel, hits);
}

vtkSmartPointer<vtkPolyData> region_normals_polydata(const RegionBundle& b,
                                                     const std::vector<uint32_t>& hits,
                                                     double length) {
  const auto n = static_cast<vtkIdType>(hits.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2 * n);
  for (vtkIdType i = 0; i < n; ++i) {
    const HitPoint& h = b.all.hits[hits[i]];
    set_point(points, 2 * i, h.point);
    set_point(points, 2 * i + 1, h.point + length * h.normal);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(consecutive_cells(n, 2));
  return pd;
}

vtkSmartPointer<vtkPolyData> region_blockers_polydata(const RegionBundle& b,
                                                      const std::vector<uint32_t>& blockers) {
  return vertices(b.all.blockers, b.blocker_pixel, blockers);
}

vtkSmartPointer<vtkPolyData> region_open_ends_polydata(const RegionBundle& b,
                                                       const std::vector<uint32_t>& segments) {
  std::vector<uint32_t> open;
  for (uint32_t i : segments) {
    if (b.all.segments[i].open) open.push_back(i);
  }
  const auto n = static_cast<vtkIdType>(open.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> direction;
  direction->SetName("direction");
  direction->SetNumberOfComponents(3);
  direction->SetNumberOfTuples(n);
  auto colors = color_array(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const Segment& s = b.all.segments[open[i]];
    set_point(points, i, s.b);
    const Vec3 d = s.b - s.a;
    const double l = glm::length(d);
    const Vec3 u = l > 0 ? d / l : Vec3(0, 0, 1);
    direction->SetTuple3(i, u.x, u.y, u.z);
    colors->SetTypedTuple(i, bytes_of(palette::style(s.style)).data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(consecutive_cells(n, 1));
  pd->GetPointData()->SetVectors(direction);
  pd->GetPointData()->SetScalars(colors);
  return pd;
}

}  // namespace raystep::inspect
