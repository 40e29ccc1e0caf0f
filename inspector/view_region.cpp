// A tree of several pixels shown whole: every pixel's rays at once, drawn by a few actors made
// from the bundle (region_bundle.hpp, region_layers.hpp); the chosen pixel is drawn as a pixel
// alone is, over a halo, in front of the bundle, whose other rays step back to one dim colour.
// Choosing a pixel (a click, keys . and ,) changes only that pixel's layers; the bundle's are made
// again only when a filter changes. Key w shows the chosen pixel alone and back; Esc goes back to
// no pixel chosen.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "region_layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

constexpr double kPickTolerance = 8.0;  // pixels, as a click on one pixel's rays

bool same_filter(const Filter& a, const Filter& b) {
  return a.generation == b.generation && a.kind == b.kind && a.sample == b.sample;
}

// World to window pixels (x right, y down) with the camera's matrix taken once: a region has
// hundreds of thousands of segments, and asking the camera for it per point costs more than the
// projection. The same arithmetic as Impl::project and Impl::project_segment.
struct Projector {
  double m[16];
  double width, height;
  Projector(vtkRenderer* r, vtkRenderWindow* w) {
    vtkMatrix4x4* c = r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        r->GetTiledAspectRatio(), -1, 1);
    for (int i = 0; i < 16; ++i) m[i] = c->GetElement(i / 4, i % 4);
    width = w->GetSize()[0];
    height = w->GetSize()[1];
  }
  void clip(const Vec3& p, double out[4]) const {
    for (int i = 0; i < 4; ++i)
      out[i] = m[4 * i] * p.x + m[4 * i + 1] * p.y + m[4 * i + 2] * p.z + m[4 * i + 3];
  }
  std::optional<ScreenPoint> point(const Vec3& p) const {
    double c[4];
    clip(p, c);
    if (c[3] <= 1e-12) return std::nullopt;
    return ScreenPoint{(c[0] / c[3] + 1.0) * 0.5 * width,
                       height - (c[1] / c[3] + 1.0) * 0.5 * height, c[2] / c[3]};
  }
  // The part of the segment in front of the near plane.
  std::optional<std::pair<ScreenPoint, ScreenPoint>> segment(Vec3 a, Vec3 b) const {
    double ca[4], cb[4];
    clip(a, ca);
    clip(b, cb);
    const double da = ca[2] + ca[3], db = cb[2] + cb[3];
    if (da < 0 && db < 0) return std::nullopt;
    if (da < 0) a = a + (b - a) * (da / (da - db)) * 1.000001;
    if (db < 0) b = b + (a - b) * (db / (db - da)) * 1.000001;
    auto pa = point(a), pb = point(b);
    if (!pa || !pb) return std::nullopt;
    return std::make_pair(*pa, *pb);
  }
};

std::string pixel_xy(const PixelTree& p) { return std::to_string(p.x) + "," + std::to_string(p.y); }

}  // namespace

bool InspectorWindow::Impl::showing_whole() const {
  return whole && region && pixel_index < region->pixel_count;
}

void InspectorWindow::Impl::build_region() {
  // The file's pixels come first; one traced here (--trace-pixel) is after them, shown alone.
  int count = 0;
  while (count < static_cast<int>(tree.pixels.size()) && !tree.pixels[count].traced_here) ++count;
  if (count < 2) return;
  region = std::make_unique<RegionBundle>(draw_region(tree, scene, count));
  whole = true;
  // --pixel-index, --select, --focus and --compare (of one pixel) name a pixel: it starts chosen.
  pixel_chosen = opt.choose_pixel || selected.has_value() || focus.has_value() || opt.compare;

  region_rays = actor_for(vtkNew<vtkPolyData>().Get(), true);
  region_rays->GetProperty()->SetLineWidth(2.0);
  region_rays->GetProperty()->LightingOff();
  main->AddActor(region_rays);

  // The chosen pixel in front of the bundle: a renderer of its own over the view, with the
  // view's camera, that clears the depth, so that the pixel's rays show wherever thousands of
  // its neighbours lie in front of it (see-through lines would take a minute to draw). Its
  // halo, the selected ray's, its rays and hits, as the pixel's own layers draw them.
  window->SetNumberOfLayers(3);
  region_front->SetLayer(2);
  region_front->SetPreserveDepthBuffer(0);
  region_front->SetInteractive(0);
  region_front->SetActiveCamera(main->GetActiveCamera());
  window->AddRenderer(region_front);
  region_halo = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_halo->GetProperty(), {1.0, 0.95, 0.70});
  region_halo->GetProperty()->SetLineWidth(8);
  region_front_selection = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_front_selection->GetProperty(), palette::kSelection);
  region_front_selection->GetProperty()->SetLineWidth(11);
  region_front_rays = actor_for(vtkNew<vtkPolyData>().Get(), true);
  region_front_rays->GetProperty()->SetLineWidth(3.5);
  region_front_hits = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_front_hits->GetProperty(), palette::kHit);
  region_front_hits->GetProperty()->SetRenderPointsAsSpheres(true);
  region_front_hits->GetProperty()->SetPointSize(11);
  for (vtkActor* a : {region_halo.Get(), region_front_selection.Get(), region_front_rays.Get(),
                      region_front_hits.Get()}) {
    a->GetProperty()->LightingOff();
    a->PickableOff();
    region_front->AddActor(a);
  }

  region_hits = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_hits->GetProperty(), palette::kHit);
  region_hits->GetProperty()->SetRenderPointsAsSpheres(true);
  region_hits->GetProperty()->SetPointSize(6);
  main->AddActor(region_hits);

  region_normals = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_normals->GetProperty(), palette::kNormal);
  region_normals->GetProperty()->SetLineWidth(1.5);
  region_normals->GetProperty()->LightingOff();
  main->AddActor(region_normals);

  region_blockers = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(region_blockers->GetProperty(), palette::style(Style::blocked) * 0.7);
  region_blockers->GetProperty()->SetRenderPointsAsSpheres(true);
  region_blockers->GetProperty()->SetPointSize(5);
  main->AddActor(region_blockers);

  // Coarser arrowheads than a pixel's: a region has thousands of rays that miss.
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(6);
  cone->SetHeight(1.0);
  cone->SetRadius(0.3);
  cone->SetCenter(0.5, 0, 0);
  region_end_glyph->SetSourceConnection(cone->GetOutputPort());
  region_end_glyph->SetVectorModeToUseVector();
  region_end_glyph->SetScaleModeToDataScalingOff();
  region_end_glyph->SetColorModeToColorByScalar();
  region_end_glyph->OrientOn();
  region_end_glyph->SetScaleFactor(0.025 * region->longest_miss);
  region_ends = actor_for_port(region_end_glyph->GetOutputPort(), true);
  region_ends->GetProperty()->LightingOff();
  main->AddActor(region_ends);
}

void InspectorWindow::Impl::update_region() {
  if (!region) return;
  if (!region_filter || !same_filter(*region_filter, filter)) {
    region_shown = region->shown(tree, filter);
    region_filter = filter;
    set_input(region_rays, region_rays_polydata(*region, region_shown.segments));
    set_input(region_hits, region_hits_polydata(*region, region_shown.hits));
    set_input(region_normals,
              region_normals_polydata(
                  *region, region_shown.hits,
                  std::clamp(0.05 * region->longest_miss, 0.002 * scene_size, 0.02 * scene_size)));
    set_input(region_blockers, region_blockers_polydata(*region, region_shown.blockers));
    region_end_glyph->SetInputData(region_open_ends_polydata(*region, region_shown.segments));
  }
  const bool chosen = showing_whole() && pixel_chosen;
  Drawing sel;  // the selected ray, as rebuild() draws its halo
  if (chosen && selected) {
    for (const Segment& seg : full_drawing.segments) {
      if (seg.node == *selected) sel.segments.push_back(seg);
    }
  }
  const auto empty = vtkSmartPointer<vtkPolyData>::New();
  set_input(region_halo, chosen ? rays_polydata(drawing, pixel()) : empty);
  set_input(region_front_selection, chosen ? rays_polydata(sel, pixel()) : empty);
  set_input(region_front_rays, chosen ? rays_polydata(drawing, pixel()) : empty);
  set_input(region_front_hits, chosen ? hits_polydata(drawing, pixel()) : empty);
  // With a pixel chosen the others step back to one dim colour, or its few rays would be lost
  // among thousands of the same colours; the mapper's switch, so no data is made again.
  for (vtkActor* a : {region_rays.Get(), region_ends.Get()}) {
    a->GetMapper()->SetScalarVisibility(!chosen);
    set_color(a->GetProperty(), palette::kSphereUntested);
  }
}

void InspectorWindow::Impl::region_visibility() {
  if (!region) return;
  const bool on = showing_whole();
  region_rays->SetVisibility(on && shown[kRays]);
  region_ends->SetVisibility(on && shown[kRays]);
  region_blockers->SetVisibility(on && shown[kRays]);
  region_halo->SetVisibility(on && pixel_chosen && shown[kRays]);
  region_front_selection->SetVisibility(on && pixel_chosen && (shown[kRays] || shown[kHits]));
  region_front_rays->SetVisibility(on && pixel_chosen && shown[kRays]);
  region_front_hits->SetVisibility(on && pixel_chosen && shown[kHits]);
  region_hits->SetVisibility(on && shown[kHits]);
  region_normals->SetVisibility(on && shown[kNormals]);
  if (on && !pixel_chosen) {
    // No pixel chosen: the one-pixel layers have nothing to add to the bundle.
    for (vtkActor* a : {rays.Get(), selection.Get(), open_ends.Get(), blockers.Get(), hits.Get(),
                        selected_hit.Get(), normals.Get()})
      a->SetVisibility(false);
  }
}

void InspectorWindow::Impl::step_pixel(int by) {
  if (!region) return;
  const int n = region->pixel_count;
  if (pixel_index >= n || (showing_whole() && !pixel_chosen)) {
    pixel_index = by > 0 ? 0 : n - 1;  // from nothing chosen: the first, or the last
  } else {
    pixel_index = ((pixel_index + by) % n + n) % n;
  }
  pixel_chosen = true;
  selected.reset();
  focus.reset();  // a ray of the pixel before
  if (filter.sample >= static_cast<int>(pixel().samples.size())) filter.sample = -1;
  rebuild();
}

void InspectorWindow::Impl::toggle_whole() {
  if (!region) return;
  if (pixel_index >= region->pixel_count) {
    // A pixel traced here: back to the file's bundle, nothing chosen.
    pixel_index = 0;
    whole = true;
    pixel_chosen = false;
    selected.reset();
    focus.reset();
  } else {
    whole = !whole;
    pixel_chosen = true;  // shown alone, or still chosen in the bundle
  }
  rebuild();
  set_view(view);  // the fit frames what is shown now
}

bool InspectorWindow::Impl::unchoose_pixel() {
  if (!showing_whole() || !pixel_chosen || selected) return false;
  pixel_chosen = false;
  focus.reset();
  rebuild();
  return true;
}

std::string InspectorWindow::Impl::click_region(double x, double y) {
  const Projector project_with(main, window);
  std::vector<BundleOnScreen> items;
  if (shown[kRays]) {
    for (uint32_t i : region_shown.segments) {
      const Segment& s = region->all.segments[i];
      const auto p = project_with.segment(s.a, s.b);
      if (!p) continue;
      items.push_back({{s.node, false, p->first.x, p->first.y, p->second.x, p->second.y,
                        std::min(p->first.depth, p->second.depth)},
                       region->segment_pixel[i]});
    }
  }
  if (shown[kHits]) {
    for (uint32_t i : region_shown.hits) {
      const HitPoint& h = region->all.hits[i];
      const auto p = project_with.point(h.point);
      if (!p) continue;
      items.push_back({{h.node, true, p->x, p->y, p->x, p->y, p->depth}, region->hit_pixel[i]});
    }
  }
  // The chosen pixel's own items: its selected ray stays drawn when a filter hides its kind.
  if (pixel_chosen) {
    for (const OnScreen& o : on_screen()) items.push_back({o, pixel_index});
  }
  const auto picked = pick_in_bundle(items, x, y, kPickTolerance,
                                     pixel_chosen ? std::optional<int>(pixel_index) : std::nullopt);
  if (!picked) {
    selected.reset();
    rebuild();
    return "picked nothing";
  }
  // The first click on a pixel's ray chooses the pixel (the panel shows its tree); a click on
  // a ray of the chosen pixel selects the ray (the panel shows its fields).
  const bool choose = !pixel_chosen || picked->pixel != pixel_index;
  if (choose) {
    pixel_index = picked->pixel;
    pixel_chosen = true;
    selected.reset();
    focus.reset();
  } else {
    selected = picked->node;
  }
  rebuild();
  const RayNode& n = pixel().samples[picked->node.sample].rays[picked->node.id];
  return "picked pixel " + pixel_xy(pixel()) + " (" + std::to_string(pixel_index + 1) + " of " +
         std::to_string(region->pixel_count) + "), ray " + std::to_string(picked->node.id) +
         " (sample " + std::to_string(picked->node.sample) + "): " + ray_kind_name(n.start.kind) +
         (choose ? "; the pixel chosen" : "; the ray selected");
}

std::string InspectorWindow::Impl::describe_region_screen() {
  const Projector project_with(main, window);
  std::string out;
  char line[320];
  if (shown[kRays]) {
    for (uint32_t i : region_shown.segments) {
      const Segment& s = region->all.segments[i];
      const auto p = project_with.segment(s.a, s.b);
      if (!p) continue;
      const PixelTree& px = tree.pixels[region->segment_pixel[i]];
      std::snprintf(line, sizeof line, "segment %d %d %s %.2f %.2f %.2f %.2f pixel %d,%d\n",
                    s.node.sample, s.node.id,
                    ray_kind_name(px.samples[s.node.sample].rays[s.node.id].start.kind), p->first.x,
                    p->first.y, p->second.x, p->second.y, px.x, px.y);
      out += line;
      std::snprintf(line, sizeof line, "style %d %d %s %.2f %.2f %.2f %.2f pixel %d,%d\n",
                    s.node.sample, s.node.id, style_name(s.style), p->first.x, p->first.y,
                    p->second.x, p->second.y, px.x, px.y);
      out += line;
    }
  }
  if (shown[kHits]) {
    for (uint32_t i : region_shown.hits) {
      const HitPoint& h = region->all.hits[i];
      const auto p = project_with.point(h.point);
      if (!p) continue;
      const PixelTree& px = tree.pixels[region->hit_pixel[i]];
      std::snprintf(line, sizeof line, "hit %d %d %.2f %.2f pixel %d,%d\n", h.node.sample,
                    h.node.id, p->x, p->y, px.x, px.y);
      out += line;
    }
  }
  if (pixel_chosen) out += "chosen pixel " + pixel_xy(pixel()) + "\n";
  return out;
}

void InspectorWindow::Impl::region_marker() {
  const RegionExtent e = region_extent(tree, region->pixel_count);
  // In the image panel's units: the traced image's pixels, y up.
  const double H = tree.camera.height, pad = std::max(0.5, 0.006 * tree.camera.width);
  const double x0 = e.x0 - pad, x1 = e.x1 + 1 + pad, y0 = H - (e.y1 + 1) - pad, y1 = H - e.y0 + pad;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  const double corners[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  std::vector<vtkIdType> ids;
  for (const auto& c : corners) ids.push_back(pts->InsertNextPoint(c[0], c[1], 0.5));
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  set_input(marker, pd);
}

std::string InspectorWindow::Impl::region_panel() const {
  return describe_region(tree, *region, filter);
}

std::string InspectorWindow::Impl::region_status() const {
  const std::string of = " of " + std::to_string(region->pixel_count);
  if (!showing_whole()) {
    return pixel_index < region->pixel_count
               ? "  pixel " + pixel_xy(pixel()) + " alone (" + std::to_string(pixel_index + 1) +
                     of + ", w: all)"
               : "  pixel " + pixel_xy(pixel()) + " (traced here; w: the " +
                     std::to_string(region->pixel_count) + " pixels)";
  }
  if (!pixel_chosen) return "  all " + std::to_string(region->pixel_count) + " pixels";
  return "  all " + std::to_string(region->pixel_count) + " pixels, pixel " + pixel_xy(pixel()) +
         " chosen (" + std::to_string(pixel_index + 1) + of + ")";
}

}  // namespace raystep::inspect
