#include "layers.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkConeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace raystep::inspect {

namespace {

vtkSmartPointer<vtkIntArray> int_array(const char* name) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

vtkSmartPointer<vtkUnsignedCharArray> color_array() {
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName("colors");
  a->SetNumberOfComponents(3);
  return a;
}

void push_color(vtkUnsignedCharArray* a, const Color& c) {
  auto byte = [](double x) {
    return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  const unsigned char rgb[3] = {byte(c.r), byte(c.g), byte(c.b)};
  a->InsertNextTypedTuple(rgb);
}

vtkIdType add_point(vtkPoints* p, const Vec3& v) { return p->InsertNextPoint(v.x, v.y, v.z); }

const RayNode& node_of(const PixelTree& pixel, const NodeRef& r) {
  return pixel.samples[r.sample].rays[r.id];
}

}  // namespace

vtkSmartPointer<vtkPolyData> rays_polydata(const Drawing& d, const PixelTree& pixel) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  auto node = int_array("node"), sample = int_array("sample"), kind = int_array("kind"),
       generation = int_array("generation"), style = int_array("style"), open = int_array("open");
  auto colors = color_array();
  for (const Segment& s : d.segments) {
    const vtkIdType ids[2] = {add_point(points, s.a), add_point(points, s.b)};
    lines->InsertNextCell(2, ids);
    const RayNode& n = node_of(pixel, s.node);
    node->InsertNextValue(s.node.id);
    sample->InsertNextValue(s.node.sample);
    kind->InsertNextValue(static_cast<int>(n.start.kind));
    generation->InsertNextValue(n.start.generation);
    style->InsertNextValue(static_cast<int>(s.style));
    open->InsertNextValue(s.open ? 1 : 0);
    push_color(colors, palette::style(s.style));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  for (auto* a : {node.Get(), sample.Get(), kind.Get(), generation.Get(), style.Get(), open.Get()})
    pd->GetCellData()->AddArray(a);
  pd->GetCellData()->SetScalars(colors);
  return pd;
}

vtkSmartPointer<vtkPolyData> hits_polydata(const Drawing& d, const PixelTree& pixel) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  auto node = int_array("node"), sample = int_array("sample"), object = int_array("object");
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  auto colors = color_array();
  for (const HitPoint& h : d.hits) {
    const vtkIdType id = add_point(points, h.point);
    verts->InsertNextCell(1, &id);
    node->InsertNextValue(h.node.id);
    sample->InsertNextValue(h.node.sample);
    const RayNode& n = node_of(pixel, h.node);
    object->InsertNextValue(n.surface ? static_cast<int>(n.surface->object) : -1);
    normal->InsertNextTuple3(h.normal.x, h.normal.y, h.normal.z);
    push_color(colors, n.surface ? n.surface->color : palette::kHit);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(node);
  pd->GetPointData()->AddArray(sample);
  pd->GetPointData()->AddArray(object);
  pd->GetPointData()->SetNormals(normal);
  pd->GetPointData()->SetVectors(normal);
  pd->GetPointData()->AddArray(colors);
  return pd;
}

vtkSmartPointer<vtkPolyData> blockers_polydata(const Drawing& d) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  auto node = int_array("node"), sample = int_array("sample"), triangle = int_array("triangle");
  for (const BlockerPoint& b : d.blockers) {
    const vtkIdType id = add_point(points, b.point);
    verts->InsertNextCell(1, &id);
    node->InsertNextValue(b.node.id);
    sample->InsertNextValue(b.node.sample);
    triangle->InsertNextValue(static_cast<int>(b.triangle));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->GetPointData()->AddArray(node);
  pd->GetPointData()->AddArray(sample);
  pd->GetPointData()->AddArray(triangle);
  return pd;
}

vtkSmartPointer<vtkPolyData> open_ends_polydata(const Drawing& d, const PixelTree& pixel) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> direction;
  direction->SetName("direction");
  direction->SetNumberOfComponents(3);
  auto colors = color_array();
  for (const Segment& s : d.segments) {
    if (!s.open) continue;
    const vtkIdType id = add_point(points, s.b);
    verts->InsertNextCell(1, &id);
    const Vec3 dir = glm::normalize(node_of(pixel, s.node).start.ray.direction);
    direction->InsertNextTuple3(dir.x, dir.y, dir.z);
    push_color(colors, palette::style(s.style));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->GetPointData()->SetVectors(direction);
  pd->GetPointData()->SetScalars(colors);
  return pd;
}

vtkSmartPointer<vtkPolyData> mesh_polydata(const Scene& scene) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(scene.vertices.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("normal");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(scene.vertices.size()));
  for (size_t i = 0; i < scene.vertices.size(); ++i) {
    const Vertex& v = scene.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.position.x, v.position.y, v.position.z);
    normals->SetTuple3(static_cast<vtkIdType>(i), v.normal.x, v.normal.y, v.normal.z);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(static_cast<vtkIdType>(scene.triangles.size()), 3);
  auto object = int_array("object"), material = int_array("material");
  auto colors = color_array();
  for (const Triangle& t : scene.triangles) {
    const vtkIdType ids[3] = {t.v[0], t.v[1], t.v[2]};
    polys->InsertNextCell(3, ids);
    object->InsertNextValue(static_cast<int>(t.object));
    material->InsertNextValue(static_cast<int>(t.material));
    push_color(colors, t.material < scene.materials.size() ? scene.materials[t.material].color
                                                           : Color(0.8));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetPointData()->SetNormals(normals);
  pd->GetCellData()->AddArray(object);
  pd->GetCellData()->AddArray(material);
  pd->GetCellData()->SetScalars(colors);
  return pd;
}

std::vector<vtkSmartPointer<vtkPolyData>> mesh_pieces(const Scene& scene, size_t max_triangles) {
  std::vector<vtkSmartPointer<vtkPolyData>> out;
  const size_t n = scene.triangles.size();
  std::vector<vtkIdType> local(scene.vertices.size(), -1);  // scene vertex -> the piece's
  for (size_t first = 0; first < n; first += max_triangles) {
    const size_t end = std::min(n, first + max_triangles);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> normals;
    normals->SetName("normal");
    normals->SetNumberOfComponents(3);
    vtkNew<vtkCellArray> polys;
    polys->AllocateEstimate(static_cast<vtkIdType>(end - first), 3);
    auto object = int_array("object"), material = int_array("material");
    auto colors = color_array();
    std::vector<uint32_t> used;  // the scene vertices this piece numbered, to forget after it
    for (size_t i = first; i < end; ++i) {
      const Triangle& t = scene.triangles[i];
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k) {
        vtkIdType& id = local[t.v[k]];
        if (id < 0) {
          const Vertex& v = scene.vertices[t.v[k]];
          id = add_point(points, v.position);
          normals->InsertNextTuple3(v.normal.x, v.normal.y, v.normal.z);
          used.push_back(t.v[k]);
        }
        ids[k] = id;
      }
      polys->InsertNextCell(3, ids);
      object->InsertNextValue(static_cast<int>(t.object));
      material->InsertNextValue(static_cast<int>(t.material));
      push_color(colors, t.material < scene.materials.size() ? scene.materials[t.material].color
                                                             : Color(0.8));
    }
    for (uint32_t v : used) local[v] = -1;
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetPolys(polys);
    pd->GetPointData()->SetNormals(normals);
    pd->GetCellData()->AddArray(object);
    pd->GetCellData()->AddArray(material);
    pd->GetCellData()->SetScalars(colors);
    pd->Squeeze();
    out.push_back(pd);
  }
  return out;
}

std::vector<SphereVisit> sphere_visits(const PixelTree& pixel, const Filter& filter,
                                       std::optional<NodeRef> only) {
  std::vector<SphereVisit> out;
  for (int si = 0; si < static_cast<int>(pixel.samples.size()); ++si) {
    for (const RayNode& n : pixel.samples[si].rays) {
      if (only ? !(only->sample == si && only->id == n.id) : !filter.passes(si, n)) continue;
      for (const auto& [sphere, hit] : n.spheres_tested)
        out.push_back({sphere, hit, NodeRef{si, n.id}});
    }
  }
  return out;
}

namespace {

struct CenterArrays {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkSmartPointer<vtkDoubleArray> radius = vtkSmartPointer<vtkDoubleArray>::New();
  vtkSmartPointer<vtkIntArray> sphere = int_array("sphere"), level = int_array("level"),
                               hit = int_array("hit"), node = int_array("node"),
                               sample = int_array("sample");
  CenterArrays() { radius->SetName("radius"); }
  void add(const TreeSphere& s, uint32_t id, int hit_value, int node_id, int sample_id) {
    const vtkIdType p = add_point(points, s.center);
    verts->InsertNextCell(1, &p);
    radius->InsertNextValue(s.radius);
    sphere->InsertNextValue(static_cast<int>(id));
    level->InsertNextValue(s.level);
    hit->InsertNextValue(hit_value);
    node->InsertNextValue(node_id);
    sample->InsertNextValue(sample_id);
  }
  vtkSmartPointer<vtkPolyData> done() {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetVerts(verts);
    pd->GetPointData()->SetScalars(radius);
    for (auto* a : {sphere.Get(), level.Get(), hit.Get(), node.Get(), sample.Get()})
      pd->GetPointData()->AddArray(a);
    return pd;
  }
};

}  // namespace

vtkSmartPointer<vtkPolyData> sphere_centers(const TreeFile& tree,
                                            const std::vector<SphereVisit>& visits) {
  CenterArrays c;
  for (const SphereVisit& v : visits) {
    if (v.sphere < tree.spheres.size())
      c.add(tree.spheres[v.sphere], v.sphere, v.hit ? 1 : 0, v.node.id, v.node.sample);
  }
  return c.done();
}

vtkSmartPointer<vtkPolyData> sphere_level_centers(const TreeFile& tree, int level,
                                                  const std::vector<SphereVisit>& visits) {
  std::map<uint32_t, int> state;  // sphere -> 1 hit by some ray, 0 only missed
  for (const SphereVisit& v : visits)
    state[v.sphere] = std::max(state.count(v.sphere) ? state[v.sphere] : 0, v.hit ? 1 : 0);
  CenterArrays c;
  for (uint32_t i = 0; i < tree.spheres.size(); ++i) {
    if (tree.spheres[i].level != level) continue;
    auto it = state.find(i);
    c.add(tree.spheres[i], i, it == state.end() ? -1 : it->second, -1, -1);
  }
  return c.done();
}

vtkSmartPointer<vtkPolyData> sphere_surfaces(vtkPolyData* centers, int resolution) {
  vtkNew<vtkSphereSource> unit;
  unit->SetRadius(1.0);
  unit->SetThetaResolution(2 * resolution);
  unit->SetPhiResolution(resolution);
  vtkNew<vtkGlyph3D> glyph;
  glyph->SetSourceConnection(unit->GetOutputPort());
  glyph->SetInputData(centers);
  glyph->SetScaleModeToScaleByScalar();
  glyph->SetScaleFactor(1.0);
  glyph->OrientOff();
  glyph->SetColorModeToColorByScalar();
  glyph->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(glyph->GetOutput());
  return out;
}

int max_sphere_level(const TreeFile& tree) {
  int m = -1;
  for (const auto& s : tree.spheres) m = std::max(m, s.level);
  return m;
}

std::array<Vec3, 3> screen_corners(const Camera& c) {
  const Vec3 f = glm::normalize(c.forward), u = glm::normalize(c.up),
             r = glm::normalize(glm::cross(f, u));
  const double w = c.screen_width, h = c.screen_width * c.height / c.width;
  const Vec3 centre = c.position + c.screen_distance * f;
  return {centre - 0.5 * w * r - 0.5 * h * u, centre + 0.5 * w * r - 0.5 * h * u,
          centre - 0.5 * w * r + 0.5 * h * u};
}

vtkSmartPointer<vtkPolyData> camera_polydata(const Camera& c) {
  const auto [bl, br, tl] = screen_corners(c);
  const Vec3 tr = br + (tl - bl);
  vtkNew<vtkPoints> points;
  const vtkIdType eye = add_point(points, c.position);
  const vtkIdType corner[4] = {add_point(points, bl), add_point(points, br), add_point(points, tr),
                               add_point(points, tl)};
  vtkNew<vtkCellArray> verts, lines;
  verts->InsertNextCell(1, &eye);
  auto part = int_array("part");
  part->InsertNextValue(0);
  for (vtkIdType k : corner) {
    const vtkIdType ids[2] = {eye, k};
    lines->InsertNextCell(2, ids);
  }
  const vtkIdType loop[5] = {corner[0], corner[1], corner[2], corner[3], corner[0]};
  lines->InsertNextCell(5, loop);
  for (int k = 0; k < 4; ++k) part->InsertNextValue(1);
  part->InsertNextValue(2);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  pd->SetLines(lines);
  pd->GetCellData()->AddArray(part);  // verts first, then lines: the order VTK keeps cells in
  return pd;
}

vtkSmartPointer<vtkPolyData> lights_polydata(const TreeFile& tree) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  auto index = int_array("index"), type = int_array("type");
  vtkNew<vtkDoubleArray> cone, direction;
  cone->SetName("cone_degrees");
  direction->SetName("direction");
  direction->SetNumberOfComponents(3);
  auto colors = color_array();
  for (size_t i = 0; i < tree.lights.size(); ++i) {
    const Light& l = tree.lights[i];
    const vtkIdType p = add_point(points, l.position);
    verts->InsertNextCell(1, &p);
    index->InsertNextValue(static_cast<int>(i));
    type->InsertNextValue(static_cast<int>(l.type));
    cone->InsertNextValue(l.cone * 180.0 / M_PI);
    direction->InsertNextTuple3(l.direction.x, l.direction.y, l.direction.z);
    const double m = std::max({l.intensity.r, l.intensity.g, l.intensity.b, 1e-6});
    push_color(colors, l.intensity / m);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetVerts(verts);
  for (auto* a : {index.Get(), type.Get()}) pd->GetPointData()->AddArray(a);
  pd->GetPointData()->AddArray(cone);
  pd->GetPointData()->SetVectors(direction);
  pd->GetPointData()->SetScalars(colors);
  return pd;
}

vtkSmartPointer<vtkPolyData> spot_cone(const Light& light, double length) {
  const Vec3 dir = glm::normalize(light.direction);
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(48);
  cone->SetHeight(length);
  cone->SetRadius(length * std::tan(std::min(light.cone, 1.5)));
  // The source's tip points along its direction and its centre is the axis' midpoint: point it
  // back at the light so that the apex sits on the light and the cone opens along the beam.
  cone->SetDirection(-dir.x, -dir.y, -dir.z);
  const Vec3 centre = light.position + 0.5 * length * dir;
  cone->SetCenter(centre.x, centre.y, centre.z);
  cone->CappingOff();
  cone->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(cone->GetOutput());
  return out;
}

std::array<double, 6> bounds_of(const Drawing& d, const Camera& c, bool with_camera) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> b{inf, -inf, inf, -inf, inf, -inf};
  auto add = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], p[k]);
      b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
    }
  };
  for (const Segment& s : d.segments) {
    add(s.a);
    add(s.b);
  }
  if (with_camera || d.segments.empty()) {
    add(c.position);
    for (const Vec3& p : screen_corners(c)) add(p);
  }
  return b;
}

vtkSmartPointer<vtkPolyData> bar_symbol(double half_height) {
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> c;
  const vtkIdType ids[4] = {
      p->InsertNextPoint(0, -half_height, 0), p->InsertNextPoint(1, -half_height, 0),
      p->InsertNextPoint(1, half_height, 0), p->InsertNextPoint(0, half_height, 0)};
  c->InsertNextCell(4, ids);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  pd->SetPolys(c);
  return pd;
}

}  // namespace raystep::inspect
