// Building the window's actors, once: the meshes, the rays' layers, the camera, the lights,
// the legend, the texts and the image panel. What they show is filled in by rebuild()
// (view_layers.cpp).
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithmOutput.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkConeSource.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/transfer_curve.hpp"
#include "layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

// An actor for a mapper whose colours, when `colored`, are the RGB scalars of its cells
// (cell_data) or points (else); otherwise the actor's own colour.
vtkSmartPointer<vtkActor> actor_of(vtkPolyDataMapper* mapper, bool colored, bool cell_data) {
  if (colored) {
    if (cell_data)
      mapper->SetScalarModeToUseCellData();
    else
      mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  return a;
}

vtkSmartPointer<vtkPolyData> disc_symbol(bool filled) {
  vtkNew<vtkPoints> p;
  const int n = 16;
  for (int i = 0; i < n; ++i)
    p->InsertNextPoint(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0);
  vtkNew<vtkCellArray> c;
  std::vector<vtkIdType> ids(n);
  for (int i = 0; i < n; ++i) ids[i] = i;
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  if (filled) {
    c->InsertNextCell(n, ids.data());
    pd->SetPolys(c);
  } else {
    ids.push_back(0);
    c->InsertNextCell(n + 1, ids.data());
    pd->SetLines(c);
  }
  return pd;
}

vtkSmartPointer<vtkPolyData> arrow_symbol() {
  vtkNew<vtkPoints> p;
  for (const auto& xy :
       std::vector<std::array<double, 2>>{{0, 0}, {1, 0}, {0.7, 0.25}, {1, 0}, {0.7, -0.25}})
    p->InsertNextPoint(xy[0], xy[1], 0);
  vtkNew<vtkCellArray> l;
  const vtkIdType shaft[2] = {0, 1}, head[3] = {2, 3, 4};
  l->InsertNextCell(2, shaft);
  l->InsertNextCell(3, head);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  pd->SetLines(l);
  return pd;
}

// A headless run draws one frame, and on a machine with no GPU (xvfb-run) Mesa's software
// renderer, llvmpipe, draws it. It bins every primitive of the frame into screen tiles before it
// draws any, and with its rasterizer threads it bins the next batch while the last is drawn, so
// several batches are held at once; at the showcase's 64x64 region the bins reached 36 MB.
// LP_NUM_THREADS=0 (set here only when the user has not set it, before the first frame loads
// the driver) draws each batch as it is binned, and a glFinish before each mapper draws holds
// one actor's bins at a time: 15-20 MB less at the peak, the same picture (docs/inspector.md,
// what opening a big tree costs). A window that stays open keeps llvmpipe's threads.
void one_frame_in_software_threads() { setenv("LP_NUM_THREADS", "0", 0); }
void one_frame_in_software_finish(vtkRenderWindow* window) {
  vtkNew<vtkCallbackCommand> finish;
  finish->SetClientData(window);
  finish->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<vtkRenderWindow*>(data)->WaitForCompletion();
  });
  // A mapper's StartEvent comes as it is about to draw; renderers and actors made later (none
  // after build()) would draw unfinished, which only costs memory.
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem()) {
    vtkActorCollection* actors = r->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor()) {
      if (a->GetMapper()) a->GetMapper()->AddObserver(vtkCommand::StartEvent, finish);
    }
  }
}

}  // namespace

void set_color(vtkProperty* p, const Color& c) { p->SetColor(c.r, c.g, c.b); }

vtkSmartPointer<vtkActor> actor_for(vtkPolyData* data, bool cell_colors) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  return actor_of(mapper, cell_colors, true);
}

vtkSmartPointer<vtkActor> actor_for_port(vtkAlgorithmOutput* port, bool point_colors) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  return actor_of(mapper, point_colors, false);
}

void set_input(vtkActor* a, vtkPolyData* data) {
  vtkPolyDataMapper::SafeDownCast(a->GetMapper())->SetInputData(data);
}

InspectorWindow::Impl::Impl(TreeFile& t, Scene& s, PixelTracer& p, const Image& img, int index,
                            const ViewOptions& o)
    : tree(t), scene(s), tracer(p), image(img), pixel_index(index), opt(o) {
  filter = o.filter;
  selected = o.select;
  spheres = o.spheres;
  sphere_level = o.sphere_level;
  view = o.view;
  shown.fill(true);
  shown[kImage] = o.show_image && image.width() > 0;
  if (tree.spheres.empty()) shown[kSpheres] = false;
  panel_on = !o.hide[static_cast<int>(Overlay::panel)];
  status_on = !o.hide[static_cast<int>(Overlay::status)];
  if (o.hide[static_cast<int>(Overlay::legend)]) shown[kLegend] = false;
  if (o.hide[static_cast<int>(Overlay::image)]) shown[kImage] = false;
  focus = o.focus;
  Vec3 lo(1e300), hi(-1e300);
  for (const Vertex& v : scene.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  scene_size = scene.vertices.empty() ? 1.0 : std::max(1e-6, glm::length(hi - lo));
  build();
}

void InspectorWindow::Impl::build() {
  if (opt.offscreen) one_frame_in_software_threads();  // before anything loads the GL driver
  window->SetSize(opt.width, opt.height);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  window->SetNumberOfLayers(2);
  window->SetWindowName(("raystep-inspect: " + tree.path).c_str());
  if (opt.offscreen) window->SetOffScreenRendering(1);
  window->AddRenderer(main);
  window->AddRenderer(panel);

  main->SetBackground(palette::kBackgroundBottom.r, palette::kBackgroundBottom.g,
                      palette::kBackgroundBottom.b);
  main->SetBackground2(palette::kBackgroundTop.r, palette::kBackgroundTop.g,
                       palette::kBackgroundTop.b);
  main->GradientBackgroundOn();
  // Three layers of translucency are what the view has where it matters (a ray inside a
  // glass ball, inside its bounding sphere, seen through the floor): the screenshots of 3 and
  // of 6 peels are alike, and each peel is a whole pass of Mesa's software renderer.
  main->SetUseDepthPeeling(1);
  main->SetMaximumNumberOfPeels(3);
  main->SetOcclusionRatio(0.05);
  main->UseFXAAOn();

  panel->SetLayer(1);
  panel->SetPreserveColorBuffer(0);
  panel->SetInteractive(0);
  panel->SetBackground(0.02, 0.02, 0.03);

  build_meshes();
  build_region();  // a region's bundle under the shown pixel's rays (view_region.cpp)
  if (opt.compare) {
    overlay = std::make_unique<CompareOverlay>(
        *opt.compare, std::filesystem::path(tree.path).filename().string());
  }
  build_rays();
  build_camera();
  build_lights();
  build_legend();
  build_texts();
  build_image();
  rebuild();
  layout();
  set_view(view);
  if (opt.offscreen) one_frame_in_software_finish(window);
}

void InspectorWindow::Impl::build_meshes() {
  // In pieces: the meshes are drawn translucent, once per depth peel, and Mesa's software
  // renderer holds every triangle of a draw binned until it is drawn -- the showcase's 80,000
  // triangles took 24 MB at once; in pieces of 16,384, with a glFinish before each piece
  // (one_frame_in_software_finish), a fifth of it. Peeling composes the pieces as it did the
  // whole: the screenshots are the same, bit for bit.
  auto pieces = mesh_pieces(scene, 16384);
  if (pieces.empty()) pieces.push_back(vtkSmartPointer<vtkPolyData>::New());
  meshes = actor_for(pieces[0], true);
  for (size_t i = 1; i < pieces.size(); ++i) {
    mesh_pieces_after_first.push_back(actor_for(pieces[i], true));
    // One property: the opacity keys change every piece.
    mesh_pieces_after_first.back()->SetProperty(meshes->GetProperty());
  }
  // The other pieces follow the first's visibility (key 1) as it changes.
  vtkNew<vtkCallbackCommand> follow;
  follow->SetClientData(this);
  follow->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    const Impl& m = *static_cast<Impl*>(data);
    for (const auto& a : m.mesh_pieces_after_first) a->SetVisibility(m.meshes->GetVisibility());
  });
  meshes->AddObserver(vtkCommand::ModifiedEvent, follow);
  meshes->GetProperty()->SetOpacity(opt.opacity);
  meshes->GetProperty()->SetInterpolationToPhong();
  meshes->GetProperty()->SetSpecular(0.15);
  meshes->GetProperty()->SetAmbient(0.25);
  meshes->GetProperty()->SetDiffuse(0.75);
  meshes->GetProperty()->BackfaceCullingOff();
  meshes->PickableOff();
  main->AddActor(meshes);
  for (const auto& a : mesh_pieces_after_first) {
    a->PickableOff();
    main->AddActor(a);
  }
}

void InspectorWindow::Impl::build_rays() {
  // The compared tree's first differing ray, under everything: its halo.
  if (overlay) overlay->add_under(main);
  // The selection's halo first: the coloured lines drawn after it at the same depth win.
  selection = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(selection->GetProperty(), palette::kSelection);
  selection->GetProperty()->SetLineWidth(9);
  selection->GetProperty()->LightingOff();
  main->AddActor(selection);

  rays = actor_for(vtkNew<vtkPolyData>().Get(), true);
  rays->GetProperty()->SetLineWidth(3.5);
  rays->GetProperty()->LightingOff();
  main->AddActor(rays);

  selected_hit = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(selected_hit->GetProperty(), palette::kSelection);
  selected_hit->GetProperty()->SetRenderPointsAsSpheres(true);
  selected_hit->GetProperty()->SetPointSize(20);
  selected_hit->GetProperty()->LightingOff();
  main->AddActor(selected_hit);

  hits = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(hits->GetProperty(), palette::kHit);
  hits->GetProperty()->SetRenderPointsAsSpheres(true);
  hits->GetProperty()->SetPointSize(11);
  main->AddActor(hits);

  blockers = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(blockers->GetProperty(), palette::style(Style::blocked) * 0.7);
  blockers->GetProperty()->SetRenderPointsAsSpheres(true);
  blockers->GetProperty()->SetPointSize(9);
  main->AddActor(blockers);

  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipLength(0.3);
  arrow->SetTipRadius(0.09);
  arrow->SetShaftRadius(0.025);
  normal_glyph->SetSourceConnection(arrow->GetOutputPort());
  normal_glyph->SetVectorModeToUseVector();
  normal_glyph->SetScaleModeToDataScalingOff();
  normal_glyph->OrientOn();
  normals = actor_for_port(normal_glyph->GetOutputPort(), false);
  set_color(normals->GetProperty(), palette::kNormal);
  normals->GetProperty()->SetAmbient(0.5);
  main->AddActor(normals);

  vtkNew<vtkConeSource> cone;
  cone->SetResolution(20);
  cone->SetHeight(1.0);
  cone->SetRadius(0.3);
  cone->SetCenter(0.5, 0, 0);
  end_glyph->SetSourceConnection(cone->GetOutputPort());
  end_glyph->SetVectorModeToUseVector();
  end_glyph->SetScaleModeToDataScalingOff();
  end_glyph->SetColorModeToColorByScalar();
  end_glyph->OrientOn();
  open_ends = actor_for_port(end_glyph->GetOutputPort(), true);
  open_ends->GetProperty()->LightingOff();
  main->AddActor(open_ends);

  for (auto* a : {&spheres_hit, &spheres_miss, &spheres_untested}) {
    *a = actor_for(vtkNew<vtkPolyData>().Get(), false);
    (*a)->GetProperty()->SetRepresentationToWireframe();
    (*a)->GetProperty()->LightingOff();
    (*a)->GetProperty()->SetLineWidth(1.0);
    (*a)->PickableOff();
    main->AddActor(*a);
  }
  set_color(spheres_hit->GetProperty(), palette::kSphereHit);
  spheres_hit->GetProperty()->SetRepresentationToSurface();
  spheres_hit->GetProperty()->SetOpacity(0.16);
  set_color(spheres_miss->GetProperty(), palette::kSphereMiss);
  spheres_miss->GetProperty()->SetOpacity(0.35);
  set_color(spheres_untested->GetProperty(), palette::kSphereUntested);
  spheres_untested->GetProperty()->SetOpacity(0.18);
  // The compared tree's dashes and rings over the rays: where the trees agree, both show.
  if (overlay) overlay->add_over(main);
}

void InspectorWindow::Impl::build_camera() {
  const Camera& c = tree.camera;
  camera_lines = actor_for(camera_polydata(c), false);
  set_color(camera_lines->GetProperty(), palette::kCamera);
  camera_lines->GetProperty()->SetLineWidth(1.5);
  camera_lines->GetProperty()->SetRenderPointsAsSpheres(true);
  camera_lines->GetProperty()->SetPointSize(14);
  camera_lines->GetProperty()->LightingOff();
  camera_lines->PickableOff();
  main->AddActor(camera_lines);
  camera_props.push_back(camera_lines);

  if (image.width() > 0) {
    const auto corners = screen_corners(c);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(corners[0].x, corners[0].y, corners[0].z);
    plane->SetPoint1(corners[1].x, corners[1].y, corners[1].z);
    plane->SetPoint2(corners[2].x, corners[2].y, corners[2].z);
    vtkNew<vtkTexture> texture;
    texture->SetInputData(image_as_vtk());
    texture->InterpolateOff();
    screen_image = actor_for_port(plane->GetOutputPort(), false);
    screen_image->SetTexture(texture);
    screen_image->GetProperty()->LightingOff();
    screen_image->GetProperty()->SetOpacity(0.9);
    screen_image->PickableOff();
    main->AddActor(screen_image);
    camera_props.push_back(screen_image);
  }

  vtkNew<vtkBillboardTextActor3D> label;
  label->SetInput("camera");
  label->SetPosition(c.position.x, c.position.y, c.position.z);
  label->SetDisplayOffset(8, 8);
  label->GetTextProperty()->SetFontSize(font_size(0.9));
  label->GetTextProperty()->SetColor(palette::kCamera.r, palette::kCamera.g, palette::kCamera.b);
  main->AddActor(label);
  camera_props.push_back(label);
}

void InspectorWindow::Impl::build_lights() {
  Vec3 centre(0.0);
  for (const Vertex& v : scene.vertices) centre += v.position;
  if (!scene.vertices.empty()) centre /= double(scene.vertices.size());
  for (size_t i = 0; i < tree.lights.size(); ++i) {
    const Light& l = tree.lights[i];
    const double m = std::max({l.intensity.r, l.intensity.g, l.intensity.b, 1e-6});
    const Color c = glm::mix(palette::kLight, l.intensity / m, 0.5);
    // The light itself, and a small star of rays around it.
    vtkNew<vtkPoints> p;
    vtkNew<vtkCellArray> verts, lines;
    const vtkIdType centre_id = p->InsertNextPoint(l.position.x, l.position.y, l.position.z);
    verts->InsertNextCell(1, &centre_id);
    const double star = 0.015 * scene_size;
    for (int k = 0; k < 3; ++k) {
      for (int sgn : {-1, 1}) {
        Vec3 e = l.position;
        e[k] += sgn * star;
        const vtkIdType ids[2] = {centre_id, p->InsertNextPoint(e.x, e.y, e.z)};
        lines->InsertNextCell(2, ids);
      }
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(p);
    pd->SetVerts(verts);
    pd->SetLines(lines);
    auto glyph = actor_for(pd, false);
    set_color(glyph->GetProperty(), c);
    glyph->GetProperty()->SetRenderPointsAsSpheres(true);
    glyph->GetProperty()->SetPointSize(16);
    glyph->GetProperty()->SetLineWidth(2);
    glyph->GetProperty()->LightingOff();
    glyph->PickableOff();
    main->AddActor(glyph);
    light_props.push_back(glyph);

    std::string name = "light " + std::to_string(i) + ": ";
    if (l.type == LightType::omni) {
      name += "omni";
    } else {
      const double length =
          std::clamp(0.6 * glm::length(centre - l.position), 0.05 * scene_size, 0.4 * scene_size);
      auto cone_data = spot_cone(l, length);
      auto surface = actor_for(cone_data, false);
      set_color(surface->GetProperty(), c);
      surface->GetProperty()->SetOpacity(0.13);
      surface->GetProperty()->LightingOff();
      surface->PickableOff();
      main->AddActor(surface);
      light_props.push_back(surface);
      auto edges = actor_for(cone_data, false);
      set_color(edges->GetProperty(), c);
      edges->GetProperty()->SetRepresentationToWireframe();
      edges->GetProperty()->SetOpacity(0.3);
      edges->GetProperty()->LightingOff();
      edges->PickableOff();
      main->AddActor(edges);
      light_props.push_back(edges);
      char cone[48];
      std::snprintf(cone, sizeof cone, " %.0f deg half-angle", l.cone * 180.0 / M_PI);
      name += (l.type == LightType::spot ? "spot" : "spot, falloff") + std::string(cone);
    }
    vtkNew<vtkBillboardTextActor3D> label;
    label->SetInput(name.c_str());
    label->SetPosition(l.position.x, l.position.y, l.position.z);
    label->SetDisplayOffset(10, 6);
    label->GetTextProperty()->SetFontSize(font_size(0.9));
    label->GetTextProperty()->SetColor(c.r, c.g, c.b);
    main->AddActor(label);
    light_props.push_back(label);
  }
}

void InspectorWindow::Impl::build_legend() {
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.0, 0.0, 0.0);
  legend->SetBackgroundOpacity(0.55);
  legend->BorderOff();
  legend->GetEntryTextProperty()->SetColor(0.9, 0.9, 0.9);
  legend->GetEntryTextProperty()->ShadowOff();
  legend->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  legend->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  legend->PickableOff();
  main->AddViewProp(legend);
}

// Only what this pixel's tree has: a legend of kinds the drawing lacks would only cover it.
void InspectorWindow::Impl::update_legend() {
  struct Entry {
    vtkSmartPointer<vtkPolyData> symbol;
    std::string label;
    Color color;
  };
  std::vector<Entry> entries;
  if (overlay && comparing_this_pixel()) {
    for (const auto& e : overlay->legend_entries()) entries.push_back({e.symbol, e.label, e.color});
  }
  const auto has_style = [&](Style s) {
    if (showing_whole()) return region->has_style[static_cast<int>(s)];
    return std::any_of(full_drawing.segments.begin(), full_drawing.segments.end(),
                       [s](const Segment& seg) { return seg.style == s; });
  };
  const std::pair<Style, const char*> rays_of[] = {
      {Style::primary, "primary ray"},
      {Style::reflected, "reflected ray"},
      {Style::refracted, "refracted ray"},
      {Style::shadow, "shadow feeler, reaches light"},
      {Style::blocked, "shadow feeler, to its blocker"},
  };
  for (const auto& [style, label] : rays_of) {
    if (has_style(style)) entries.push_back({bar_symbol(0.12), label, palette::style(style)});
  }
  if (!full_drawing.hits.empty() || (showing_whole() && !region->all.hits.empty())) {
    entries.push_back({disc_symbol(true), "hit point", palette::kHit});
    entries.push_back({arrow_symbol(), "shading normal", palette::kNormal});
  }
  // A region with no pixel chosen draws no tested spheres (view_layers.cpp, rebuild_spheres).
  const bool no_tested = showing_whole() && !pixel_chosen && spheres == SphereMode::tested;
  if (!tree.spheres.empty() && spheres != SphereMode::none && !no_tested) {
    entries.push_back({disc_symbol(false), "sphere tested: hit", palette::kSphereHit});
    entries.push_back({disc_symbol(false), "sphere tested: missed", palette::kSphereMiss});
  }
  legend_labels.clear();
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  for (size_t i = 0; i < entries.size(); ++i) {
    double c[3] = {entries[i].color.r, entries[i].color.g, entries[i].color.b};
    legend->SetEntry(static_cast<int>(i), entries[i].symbol, entries[i].label.c_str(), c);
    legend_labels.push_back(entries[i].label);
  }
}

void InspectorWindow::Impl::build_texts() {
  for (vtkTextActor* t : {text.Get(), status.Get(), help_text.Get(), caption.Get()}) {
    vtkTextProperty* p = t->GetTextProperty();
    p->SetFontFamilyToCourier();
    p->SetColor(0.93, 0.93, 0.93);
    p->SetBackgroundColor(0.0, 0.0, 0.0);
    p->SetBackgroundOpacity(0.55);
    p->ShadowOff();
    p->SetLineSpacing(1.05);
    t->PickableOff();
    main->AddViewProp(t);
  }
  text->GetTextProperty()->SetJustificationToLeft();
  text->GetTextProperty()->SetVerticalJustificationToTop();
  status->GetTextProperty()->SetJustificationToRight();
  status->GetTextProperty()->SetVerticalJustificationToTop();
  caption->GetTextProperty()->SetJustificationToRight();
  caption->GetTextProperty()->SetVerticalJustificationToBottom();
  caption->GetTextProperty()->SetBackgroundOpacity(0.0);
  help_text->GetTextProperty()->SetJustificationToLeft();
  help_text->GetTextProperty()->SetVerticalJustificationToCentered();
  help_text->GetTextProperty()->SetBackgroundOpacity(0.85);
  help_text->SetInput(help_string().c_str());
  caption->SetInput("the rendered image: click a pixel to trace it");
}

vtkSmartPointer<vtkImageData> InspectorWindow::Impl::image_as_vtk() {
  if (image_data) return image_data;
  const int w = image.width(), h = image.height();
  image_data = vtkSmartPointer<vtkImageData>::New();
  image_data->SetDimensions(w, h, 1);
  // World units of the panel are the traced image's pixels: x right, y up, (0,0) its bottom-left.
  const double sx = double(tree.camera.width) / w, sy = double(tree.camera.height) / h;
  image_data->SetSpacing(sx, sy, 1);
  image_data->SetOrigin(0.5 * sx, 0.5 * sy, 0);
  image_data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Color c = image.at(x, y);
      auto* px = static_cast<unsigned char*>(image_data->GetScalarPointer(x, h - 1 - y, 0));
      // The image is light; the screen wants sRGB codes, as an image file holds them.
      for (int k = 0; k < 3; ++k)
        px[k] = static_cast<unsigned char>(std::lround(srgb_encode(c[k]) * 255.0));
    }
  }
  return image_data;
}

void InspectorWindow::Impl::build_image() {
  if (image.width() <= 0) return;
  image_actor->GetMapper()->SetInputData(image_as_vtk());
  image_actor->InterpolateOff();
  image_actor->PickableOff();
  panel->AddActor(image_actor);
  marker = actor_for(vtkNew<vtkPolyData>().Get(), false);
  set_color(marker->GetProperty(), {1.0, 0.2, 0.2});
  marker->GetProperty()->SetLineWidth(2);
  marker->GetProperty()->LightingOff();
  panel->AddActor(marker);
  vtkCamera* cam = panel->GetActiveCamera();
  cam->ParallelProjectionOn();
  const double W = tree.camera.width, H = tree.camera.height;
  cam->SetFocalPoint(0.5 * W, 0.5 * H, 0);
  cam->SetPosition(0.5 * W, 0.5 * H, 10);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(0.5 * H * 1.02);
  panel->ResetCameraClippingRange(0, W, 0, H, -1, 1);
}

}  // namespace raystep::inspect
