// What changes with the pixel, the selection and the filters: the drawing is made again from
// the tree and handed to the actors, and each layer is shown or hidden (keys 1 to 9).
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

void InspectorWindow::Impl::rebuild() {
  const PixelTree& p = pixel();
  lengths = lengths_for(p, scene);
  full_drawing = draw_pixel(p, scene, Filter{}, lengths);
  drawing = draw_pixel(p, scene, filter, lengths);
  if (selected) {
    // The selected ray stays drawn (and pickable) when the filter hides its kind or generation.
    const bool drawn = std::any_of(drawing.segments.begin(), drawing.segments.end(),
                                   [&](const Segment& s) { return s.node == *selected; });
    if (!drawn) {
      for (const Segment& s : full_drawing.segments) {
        if (s.node == *selected) drawing.segments.push_back(s);
      }
      for (const HitPoint& h : full_drawing.hits) {
        if (h.node == *selected) drawing.hits.push_back(h);
      }
      for (const BlockerPoint& b : full_drawing.blockers) {
        if (b.node == *selected) drawing.blockers.push_back(b);
      }
    }
  }
  set_input(rays, rays_polydata(drawing, p));
  set_input(hits, hits_polydata(drawing, p));
  set_input(blockers, blockers_polydata(drawing));
  normal_glyph->SetInputData(hits_polydata(drawing, p));
  // Arrows sized for the whole tree would fill a close-up: with a focus, for what it frames.
  const double framed = focus_extent();
  normal_glyph->SetScaleFactor(std::min(
      std::clamp(0.1 * lengths.miss, 0.004 * scene_size, 0.04 * scene_size), 0.06 * framed));
  end_glyph->SetInputData(open_ends_polydata(drawing, p));
  end_glyph->SetScaleFactor(std::min(0.035 * lengths.miss, 0.05 * framed));

  // The selection's halo: its segments and hit point.
  Drawing sel;
  if (selected) {
    for (const Segment& s : full_drawing.segments) {
      if (s.node == *selected) sel.segments.push_back(s);
    }
    for (const HitPoint& h : full_drawing.hits) {
      if (h.node == *selected) sel.hits.push_back(h);
    }
  }
  set_input(selection, rays_polydata(sel, p));
  set_input(selected_hit, hits_polydata(sel, p));
  if (overlay) {
    overlay->update(scene, filter, lengths,
                    std::clamp(0.025 * lengths.miss, 0.003 * scene_size, 0.02 * scene_size),
                    comparing_this_pixel());
  }

  update_region();  // a region's bundle (view_region.cpp)
  rebuild_spheres();
  update_marker();
  update_legend();
  update_texts();
  layout();  // the legend's height follows its entries
  apply_visibility();
}

// The comparison is of one pixel: after a click traced another, it is not drawn.
bool InspectorWindow::Impl::comparing_this_pixel() const {
  return opt.compare && pixel().x == opt.compare->x && pixel().y == opt.compare->y;
}

// What the view is fitted to: the rays of both trees.
Drawing InspectorWindow::Impl::fitted_drawing() const {
  // A region shown whole is fitted whole (its segments: the fit looks at nothing else).
  Drawing d = showing_whole() ? Drawing{region->all.segments, {}, {}} : full_drawing;
  if (overlay) {
    const auto& more = overlay->drawing().segments;
    d.segments.insert(d.segments.end(), more.begin(), more.end());
  }
  return d;
}

void InspectorWindow::Impl::rebuild_spheres() {
  const PixelTree& p = pixel();
  // A region with no pixel chosen: its thousands of rays test most of the tree's upper levels,
  // a cloud that hides the rays and costs seconds to draw; the tested spheres are the chosen
  // pixel's (key s still shows a level of the whole tree).
  std::vector<SphereVisit> visits = showing_whole() && !pixel_chosen
                                        ? std::vector<SphereVisit>{}
                                        : sphere_visits(p, filter, selected);
  auto split = [&](int want) {
    std::vector<SphereVisit> out;
    std::set<uint32_t> seen;
    if (spheres == SphereMode::all) {
      std::map<uint32_t, int> state;
      for (const auto& v : visits)
        state[v.sphere] = std::max(state.count(v.sphere) ? state[v.sphere] : 0, v.hit ? 1 : 0);
      for (uint32_t i = 0; i < tree.spheres.size(); ++i) {
        if (tree.spheres[i].level != sphere_level) continue;
        auto it = state.find(i);
        const int s = it == state.end() ? -1 : it->second;
        if (s == want) out.push_back({i, s == 1, NodeRef{-1, -1}});
      }
      return out;
    }
    // Tested: each sphere once, hit if any shown ray hit it.
    std::set<uint32_t> hit_any;
    for (const auto& v : visits) {
      if (v.hit) hit_any.insert(v.sphere);
    }
    for (const auto& v : visits) {
      const int s = hit_any.count(v.sphere) ? 1 : 0;
      // The root holds the whole scene and every ray tests it first: drawn only by level (s).
      if (v.sphere < tree.spheres.size() && tree.spheres[v.sphere].level == 0) continue;
      if (s == want && seen.insert(v.sphere).second) out.push_back({v.sphere, s == 1, v.node});
    }
    return out;
  };
  if (spheres == SphereMode::none || tree.spheres.empty()) {
    for (auto* a : {spheres_hit.Get(), spheres_miss.Get(), spheres_untested.Get()})
      set_input(a, vtkNew<vtkPolyData>().Get());
    return;
  }
  set_input(spheres_hit, sphere_surfaces(sphere_centers(tree, split(1)), 12));
  set_input(spheres_miss, sphere_surfaces(sphere_centers(tree, split(0)), 5));
  if (spheres == SphereMode::all) {
    set_input(spheres_untested, sphere_surfaces(sphere_centers(tree, split(-1)), 6));
  } else {
    set_input(spheres_untested, vtkNew<vtkPolyData>().Get());
  }
}

void InspectorWindow::Impl::update_marker() {
  if (!marker) return;
  if (showing_whole() && !pixel_chosen) return region_marker();  // the region's outline
  const PixelTree& p = pixel();
  const double W = tree.camera.width, H = tree.camera.height;
  const double cx = p.x + 0.5, cy = H - (p.y + 0.5);
  const double r = std::max(0.5, 0.012 * W), gap = r * 1.2, len = r * 3.5;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  auto seg = [&](double x0, double y0, double x1, double y1) {
    const vtkIdType ids[2] = {pts->InsertNextPoint(x0, y0, 0.5), pts->InsertNextPoint(x1, y1, 0.5)};
    lines->InsertNextCell(2, ids);
  };
  seg(cx - r, cy - r, cx + r, cy - r);
  seg(cx + r, cy - r, cx + r, cy + r);
  seg(cx + r, cy + r, cx - r, cy + r);
  seg(cx - r, cy + r, cx - r, cy - r);
  seg(cx - len, cy, cx - gap, cy);
  seg(cx + gap, cy, cx + len, cy);
  seg(cx, cy - len, cx, cy - gap);
  seg(cx, cy + gap, cx, cy + len);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  set_input(marker, pd);
}

void InspectorWindow::Impl::apply_visibility() {
  meshes->SetVisibility(shown[kMeshes]);
  rays->SetVisibility(shown[kRays]);
  selection->SetVisibility(shown[kRays] || shown[kHits]);
  open_ends->SetVisibility(shown[kRays]);
  blockers->SetVisibility(shown[kRays]);
  hits->SetVisibility(shown[kHits]);
  selected_hit->SetVisibility(shown[kHits]);
  normals->SetVisibility(shown[kNormals]);
  for (auto* a : {spheres_hit.Get(), spheres_miss.Get(), spheres_untested.Get()})
    a->SetVisibility(shown[kSpheres]);
  for (auto& p : light_props) p->SetVisibility(shown[kLights]);
  for (auto& p : camera_props) p->SetVisibility(shown[kCamera]);
  if (screen_image) screen_image->SetVisibility(shown[kCamera] && view != ViewPreset::camera);
  legend->SetVisibility(overlay_on(Overlay::legend));
  text->SetVisibility(panel_on);
  status->SetVisibility(status_on);
  if (overlay) overlay->set_visibility(show_compare && shown[kRays], show_compare && shown[kHits]);
  const bool image_on = shown[kImage] && image.width() > 0;
  panel->SetDraw(image_on);
  caption->SetVisibility(image_on);
  region_visibility();
}

}  // namespace raystep::inspect
