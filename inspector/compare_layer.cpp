#include "compare_layer.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFollower.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "layers.hpp"

namespace raystep::inspect {

namespace {

void push_color(vtkUnsignedCharArray* a, const Color& c) {
  auto byte = [](double x) {
    return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
  };
  const unsigned char rgb[3] = {byte(c.r), byte(c.g), byte(c.b)};
  a->InsertNextTypedTuple(rgb);
}

vtkSmartPointer<vtkActor> unlit_actor(vtkPolyData* data, bool cell_colors) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  if (cell_colors) {
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  a->GetProperty()->LightingOff();
  a->PickableOff();
  return a;
}

void set_input(vtkActor* a, vtkPolyData* data) {
  vtkPolyDataMapper::SafeDownCast(a->GetMapper())->SetInputData(data);
}

// A unit circle's outline in the XY plane: a hit ring, and the legend's hollow marker.
vtkSmartPointer<vtkPolyData> ring(int sides) {
  vtkNew<vtkRegularPolygonSource> source;
  source->SetNumberOfSides(sides);
  source->SetRadius(1.0);
  source->GeneratePolygonOff();
  source->GeneratePolylineOn();
  source->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(source->GetOutput());
  return out;
}

// The legend scales a symbol to its box: a row of short bars reads as a dashed line.
vtkSmartPointer<vtkPolyData> dashed_symbol() {
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> c;
  for (int k = 0; k < 3; ++k) {
    const double x0 = k * 0.4, x1 = x0 + 0.22;
    const vtkIdType ids[4] = {p->InsertNextPoint(x0, -0.12, 0), p->InsertNextPoint(x1, -0.12, 0),
                              p->InsertNextPoint(x1, 0.12, 0), p->InsertNextPoint(x0, 0.12, 0)};
    c->InsertNextCell(4, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  pd->SetPolys(c);
  return pd;
}

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

vtkSmartPointer<vtkPolyData> dashed_lines(const std::vector<Segment>& segments, double period,
                                          double duty) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  for (const Segment& s : segments) {
    const double length = glm::length(s.b - s.a);
    if (!(length > 0) || !std::isfinite(length)) continue;
    // Whole periods, so that the dashes fit the segment from end to end.
    const int count = std::max(3, static_cast<int>(std::ceil(length / period - 1e-9)));
    const Color color = s.style == Style::blocked ? palette::kCompareBlocked : palette::kCompare;
    for (int k = 0; k < count; ++k) {
      const Vec3 a = s.a + (s.b - s.a) * (double(k) / count);
      const Vec3 b = s.a + (s.b - s.a) * ((k + duty) / count);
      const vtkIdType ids[2] = {points->InsertNextPoint(a.x, a.y, a.z),
                                points->InsertNextPoint(b.x, b.y, b.z)};
      lines->InsertNextCell(2, ids);
      push_color(colors, color);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetCellData()->SetScalars(colors);
  return pd;
}

struct CompareOverlay::Parts {
  const Comparison& comparison;
  std::string first_name;
  Drawing drawing;
  bool active = true, rays_on = true, hits_on = true;
  vtkSmartPointer<vtkActor> dashes, halo;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkPolyData> ring_shape = ring(28);
  std::vector<vtkSmartPointer<vtkFollower>> rings;

  Parts(const Comparison& c, std::string name) : comparison(c), first_name(std::move(name)) {
    dashes = unlit_actor(vtkNew<vtkPolyData>().Get(), true);
    dashes->GetProperty()->SetLineWidth(3.0);
    halo = unlit_actor(vtkNew<vtkPolyData>().Get(), false);
    halo->GetProperty()->SetColor(palette::kCompareFirst.r, palette::kCompareFirst.g,
                                  palette::kCompareFirst.b);
    halo->GetProperty()->SetLineWidth(12.0);
  }

  std::optional<NodeRef> first() const {
    if (!active || !comparison.difference.first) return std::nullopt;
    return comparison.difference.first->ray;
  }

  void clear_rings() {
    for (auto& r : rings) {
      if (renderer) renderer->RemoveActor(r);
    }
    rings.clear();
  }

  void add_ring(const HitPoint& h, double radius, bool highlighted) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(ring_shape);
    auto f = vtkSmartPointer<vtkFollower>::New();
    f->SetMapper(mapper);
    f->SetPosition(h.point.x, h.point.y, h.point.z);
    f->SetScale(radius);
    const Color c = highlighted ? palette::kCompareFirst : palette::kCompare;
    f->GetProperty()->SetColor(c.r, c.g, c.b);
    f->GetProperty()->SetLineWidth(highlighted ? 3.5 : 2.5);
    f->GetProperty()->LightingOff();
    f->PickableOff();
    f->SetVisibility(hits_on);
    if (renderer) {
      f->SetCamera(renderer->GetActiveCamera());
      renderer->AddActor(f);
    }
    rings.push_back(f);
  }
};

CompareOverlay::CompareOverlay(const Comparison& comparison, const std::string& first_name)
    : parts_(std::make_unique<Parts>(comparison, first_name)) {}
// The renderer may be gone by now: it drops its own actors.
CompareOverlay::~CompareOverlay() = default;

void CompareOverlay::add_under(vtkRenderer* renderer) {
  parts_->renderer = renderer;
  renderer->AddActor(parts_->halo);
}
void CompareOverlay::add_over(vtkRenderer* renderer) {
  parts_->renderer = renderer;
  renderer->AddActor(parts_->dashes);
}

void CompareOverlay::update(const Scene& scene, const Filter& filter, const Lengths& lengths,
                            double ring_radius, bool active) {
  Parts& p = *parts_;
  p.active = active;
  p.drawing = active ? draw_pixel(p.comparison.pixel(), scene, filter, lengths) : Drawing{};
  // Dashes about 2.5 % of the longest ray: a few dozen along a long ray, at least three on a short.
  set_input(p.dashes, dashed_lines(p.drawing.segments, 0.025 * lengths.miss, 0.6));
  Drawing first;
  if (const auto f = p.first()) {
    // Drawn even when the filter hides it: it is what the comparison is about.
    const Drawing all = draw_pixel(p.comparison.pixel(), scene, Filter{}, lengths);
    for (const Segment& s : all.segments) {
      if (s.node == *f) first.segments.push_back(s);
    }
  }
  set_input(p.halo, rays_polydata(first, p.comparison.pixel()));
  p.clear_rings();
  for (const HitPoint& h : p.drawing.hits)
    p.add_ring(h, ring_radius, p.first() && h.node == *p.first());
  set_visibility(p.rays_on, p.hits_on);
}

void CompareOverlay::set_visibility(bool rays, bool hits) {
  Parts& p = *parts_;
  p.rays_on = rays;
  p.hits_on = hits;
  p.dashes->SetVisibility(rays);
  p.halo->SetVisibility(rays || hits);
  for (auto& r : p.rings) r->SetVisibility(hits);
}

const Drawing& CompareOverlay::drawing() const { return parts_->drawing; }

std::optional<NodeRef> CompareOverlay::highlighted() const { return parts_->first(); }

std::vector<LegendEntry> CompareOverlay::legend_entries() const {
  const Parts& p = *parts_;
  const std::string label = p.comparison.label;
  std::vector<LegendEntry> out = {
      {bar_symbol(0.12), p.first_name + ": solid, by kind", palette::style(Style::primary)},
      {dashed_symbol(), label + " (" + file_name(p.comparison.tree.path) + "): dashed",
       palette::kCompare},
      {ring(16), label + ": hit point", palette::kCompare},
  };
  if (const auto& d = p.comparison.difference.first) {
    out.push_back({bar_symbol(0.3), label + ": ray " + std::to_string(d->ray.id) + " differs first",
                   palette::kCompareFirst});
  }
  return out;
}

std::string CompareOverlay::summary() const {
  const Parts& p = *parts_;
  std::string out = "compared with " + p.comparison.label + " (" +
                    file_name(p.comparison.tree.path) + ", dashed orange):\n";
  if (!p.active) {
    return out + "  not this pixel: the comparison is of pixel " + std::to_string(p.comparison.x) +
           "," + std::to_string(p.comparison.y) + "\n";
  }
  for (const auto& o : p.comparison.options) out += "  " + o + "\n";
  return out +
         describe_difference(p.comparison.difference, p.comparison.label,
                             p.comparison.first_label) +
         "\n";
}

}  // namespace raystep::inspect
