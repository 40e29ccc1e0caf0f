#include "view.hpp"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCoordinate.h>
#include <vtkGlyph3D.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLegendBoxActor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "compare_layer.hpp"
#include "core/error.hpp"
#include "core/temp_file.hpp"
#include "core/transfer_curve.hpp"
#include "layers.hpp"
#include "scene_link.hpp"

namespace raystep::inspect {

namespace {

constexpr double kPickTolerance = 8.0;  // pixels

enum Layer {
  kMeshes,
  kRays,
  kHits,
  kNormals,
  kSpheres,
  kLights,
  kCamera,
  kLegend,
  kImage,
  kLayerCount
};
const char* const kLayerNames[kLayerCount] = {
    "meshes", "rays", "hit points", "normals", "spheres", "lights", "camera", "legend", "image"};

void set_color(vtkProperty* p, const Color& c) { p->SetColor(c.r, c.g, c.b); }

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

// A short thick bar: the legend scales a symbol to its box, and a bare line would sit on its floor.
vtkSmartPointer<vtkPolyData> line_symbol() {
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, -0.12, 0);
  p->InsertNextPoint(1, -0.12, 0);
  p->InsertNextPoint(1, 0.12, 0);
  p->InsertNextPoint(0, 0.12, 0);
  vtkNew<vtkCellArray> c;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  c->InsertNextCell(4, ids);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  pd->SetPolys(c);
  return pd;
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

std::string fmt(const char* format, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// Plain window pixels with y down, for what a person or a test reads off a screenshot.
struct ScreenPoint {
  double x = 0, y = 0, depth = 0;
};

}  // namespace

namespace {

class InspectorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static InspectorStyle* New();
  vtkTypeMacro(InspectorStyle, vtkInteractorStyleTrackballCamera)

      InspectorWindow::Impl* owner = nullptr;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnKeyPress() override;
  void OnChar() override {}  // VTK's own keys (w, s, 3, f, ...) stay off: h lists ours

 private:
  int down_[2] = {0, 0};
  bool on_image_ = false;
};
vtkStandardNewMacro(InspectorStyle);

}  // namespace

struct InspectorWindow::Impl {
  TreeFile& tree;
  Scene& scene;
  PixelTracer& tracer;
  Image image;
  int pixel_index = 0;
  ViewOptions opt;

  Filter filter;
  std::optional<NodeRef> selected;
  std::array<bool, kLayerCount> shown{};
  SphereMode spheres = SphereMode::tested;
  int sphere_level = 1;
  ViewPreset view = ViewPreset::fit;
  bool help = false;
  int screenshots = 0;
  bool show_compare = true;  // key 0

  std::unique_ptr<CompareOverlay> overlay;  // --compare

  Drawing drawing, full_drawing;
  Lengths lengths;
  double scene_size = 1;

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> main;
  vtkNew<vtkRenderer> panel;  // the rendered image, layer 1
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;

  vtkSmartPointer<vtkActor> meshes, rays, selection, hits, selected_hit, normals, blockers,
      open_ends;
  vtkSmartPointer<vtkActor> spheres_hit, spheres_miss, spheres_untested;
  vtkSmartPointer<vtkActor> camera_lines, eye, screen_image;
  std::vector<vtkSmartPointer<vtkProp>> light_props;
  std::vector<vtkSmartPointer<vtkProp>> camera_props;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkTextActor> text, status, help_text, caption;
  vtkNew<vtkImageActor> image_actor;
  vtkSmartPointer<vtkImageData> image_data;
  vtkSmartPointer<vtkActor> marker;
  vtkNew<vtkGlyph3D> normal_glyph, end_glyph;

  Impl(TreeFile& t, Scene& s, PixelTracer& p, const Image& img, int index, const ViewOptions& o)
      : tree(t), scene(s), tracer(p), image(img), pixel_index(index), opt(o) {
    filter = o.filter;
    selected = o.select;
    spheres = o.spheres;
    sphere_level = o.sphere_level;
    view = o.view;
    shown.fill(true);
    shown[kImage] = o.show_image && image.width() > 0;
    if (tree.spheres.empty()) shown[kSpheres] = false;
    Vec3 lo(1e300), hi(-1e300);
    for (const Vertex& v : scene.vertices) {
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
    scene_size = scene.vertices.empty() ? 1.0 : std::max(1e-6, glm::length(hi - lo));
    build();
  }

  PixelTree& pixel() { return tree.pixels[pixel_index]; }
  const PixelTree& pixel() const { return tree.pixels[pixel_index]; }

  int font_size(double scale = 1.0) const {
    const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
    return std::max(10,
                    static_cast<int>(std::lround(scale * std::clamp(size[1] / 58.0, 11.0, 17.0))));
  }

  // ---- building ----------------------------------------------------------------------------

  void build() {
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
    main->SetUseDepthPeeling(1);
    main->SetMaximumNumberOfPeels(6);
    main->SetOcclusionRatio(0.05);
    main->UseFXAAOn();

    panel->SetLayer(1);
    panel->SetPreserveColorBuffer(0);
    panel->SetInteractive(0);
    panel->SetBackground(0.02, 0.02, 0.03);

    build_meshes();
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
  }

  void build_meshes() {
    meshes = actor_for(mesh_polydata(scene), true);
    meshes->GetProperty()->SetOpacity(opt.opacity);
    meshes->GetProperty()->SetInterpolationToPhong();
    meshes->GetProperty()->SetSpecular(0.15);
    meshes->GetProperty()->SetAmbient(0.25);
    meshes->GetProperty()->SetDiffuse(0.75);
    meshes->GetProperty()->BackfaceCullingOff();
    meshes->PickableOff();
    main->AddActor(meshes);
  }

  void build_rays() {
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

  void build_camera() {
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

  void build_lights() {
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

  void build_legend() {
    struct Entry {
      vtkSmartPointer<vtkPolyData> symbol;
      std::string label;
      Color color;
    };
    std::vector<Entry> entries = {
        {line_symbol(), "primary ray", palette::style(Style::primary)},
        {line_symbol(), "reflected ray", palette::style(Style::reflected)},
        {line_symbol(), "refracted ray", palette::style(Style::refracted)},
        {line_symbol(), "shadow feeler, reaches light", palette::style(Style::shadow)},
        {line_symbol(), "shadow feeler, to its blocker", palette::style(Style::blocked)},
        {disc_symbol(true), "hit point", palette::kHit},
        {arrow_symbol(), "shading normal", palette::kNormal},
    };
    if (overlay) {
      const auto more = overlay->legend_entries();
      entries.insert(entries.begin(), more.size(), Entry{});
      for (size_t i = 0; i < more.size(); ++i)
        entries[i] = {more[i].symbol, more[i].label, more[i].color};
    }
    if (!tree.spheres.empty()) {
      entries.push_back({disc_symbol(false), "sphere tested: hit", palette::kSphereHit});
      entries.push_back({disc_symbol(false), "sphere tested: missed", palette::kSphereMiss});
    }
    legend->SetNumberOfEntries(static_cast<int>(entries.size()));
    for (size_t i = 0; i < entries.size(); ++i) {
      double c[3] = {entries[i].color.r, entries[i].color.g, entries[i].color.b};
      legend->SetEntry(static_cast<int>(i), entries[i].symbol, entries[i].label.c_str(), c);
    }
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

  void build_texts() {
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

  vtkSmartPointer<vtkImageData> image_as_vtk() {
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

  void build_image() {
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

  // ---- what changes with the pixel, the selection and the filters --------------------------

  void rebuild() {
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
    normal_glyph->SetScaleFactor(
        std::clamp(0.1 * lengths.miss, 0.004 * scene_size, 0.04 * scene_size));
    end_glyph->SetInputData(open_ends_polydata(drawing, p));
    end_glyph->SetScaleFactor(0.035 * lengths.miss);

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

    rebuild_spheres();
    update_marker();
    update_texts();
    apply_visibility();
  }

  // The comparison is of one pixel: after a click traced another, it is not drawn.
  bool comparing_this_pixel() const {
    return opt.compare && pixel().x == opt.compare->x && pixel().y == opt.compare->y;
  }

  // What the view is fitted to: the rays of both trees.
  Drawing fitted_drawing() const {
    Drawing d = full_drawing;
    if (overlay) {
      const auto& more = overlay->drawing().segments;
      d.segments.insert(d.segments.end(), more.begin(), more.end());
    }
    return d;
  }

  void rebuild_spheres() {
    const PixelTree& p = pixel();
    std::vector<SphereVisit> visits = sphere_visits(p, filter, selected);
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

  void update_marker() {
    if (!marker) return;
    const PixelTree& p = pixel();
    const double W = tree.camera.width, H = tree.camera.height;
    const double cx = p.x + 0.5, cy = H - (p.y + 0.5);
    const double r = std::max(0.5, 0.012 * W), gap = r * 1.2, len = r * 3.5;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    auto seg = [&](double x0, double y0, double x1, double y1) {
      const vtkIdType ids[2] = {pts->InsertNextPoint(x0, y0, 0.5),
                                pts->InsertNextPoint(x1, y1, 0.5)};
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

  std::string filter_string() const {
    std::string s;
    s += filter.generation < 0 ? "all generations"
                               : "generation " + std::to_string(filter.generation);
    s += ", ";
    s += filter.kind < 0 ? "all kinds"
                         : std::string(ray_kind_name(static_cast<RayKind>(filter.kind))) + " rays";
    if (pixel().samples.size() > 1)
      s += filter.sample < 0 ? ", all samples" : ", sample " + std::to_string(filter.sample);
    return s;
  }

  void update_texts() {
    text->SetInput(panel_string().c_str());
    std::string st = std::filesystem::path(tree.path).filename().string() + "  pixel " +
                     std::to_string(pixel().x) + "," + std::to_string(pixel().y) + "\nview " +
                     name_in(kViewPresetNames, view) + ", " + filter_string();
    if (!tree.spheres.empty()) {
      st += "\nspheres: ";
      st += spheres == SphereMode::tested ? "tested by the rays shown"
            : spheres == SphereMode::all  ? "level " + std::to_string(sphere_level) + " of the tree"
                                          : "off";
    }
    st += "\nopacity " + fmt("%.2f", meshes->GetProperty()->GetOpacity(), 0) + "   h: keys";
    status->SetInput(st.c_str());
    help_text->SetVisibility(help);
  }

  std::string panel_string() const {
    const std::string compared = overlay && show_compare ? overlay->summary() : "";
    if (selected) {
      const std::string d = describe_node(tree, pixel(), *selected);
      if (!d.empty()) return compared + d;
    }
    return compared + describe_pixel(tree, pixel(), filter);
  }

  void apply_visibility() {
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
    legend->SetVisibility(shown[kLegend]);
    if (overlay)
      overlay->set_visibility(show_compare && shown[kRays], show_compare && shown[kHits]);
    const bool image_on = shown[kImage] && image.width() > 0;
    panel->SetDraw(image_on);
    caption->SetVisibility(image_on);
  }

  // ---- layout and views --------------------------------------------------------------------

  std::array<int, 4> image_rect() const {  // x0, y0, x1, y1 in display pixels (y up)
    const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
    const int W = size[0], H = size[1];
    const int margin = std::max(6, W / 160);
    int w = std::min(static_cast<int>(0.3 * W), std::max(tree.camera.width, 160));
    int h = static_cast<int>(std::lround(double(w) * tree.camera.height / tree.camera.width));
    if (h > 0.45 * H) {
      h = static_cast<int>(0.45 * H);
      w = static_cast<int>(std::lround(double(h) * tree.camera.width / tree.camera.height));
    }
    return {W - margin - w, margin, W - margin, margin + h};
  }

  void layout() {
    const int* size = window->GetSize();
    const int W = size[0], H = size[1];
    const int fs = font_size();
    text->GetTextProperty()->SetFontSize(fs);
    status->GetTextProperty()->SetFontSize(fs);
    help_text->GetTextProperty()->SetFontSize(font_size(1.1));
    caption->GetTextProperty()->SetFontSize(font_size(0.9));
    text->SetDisplayPosition(10, H - 10);
    status->SetDisplayPosition(W - 10, H - 10);
    // The help is a left-aligned block, centred as a whole.
    double box[4] = {0, 0, 0, 0};
    help_text->SetDisplayPosition(0, H / 2);
    help_text->GetBoundingBox(main, box);
    help_text->SetDisplayPosition(std::max(0, static_cast<int>((W - (box[1] - box[0])) / 2)),
                                  H / 2);
    const auto r = image_rect();
    panel->SetViewport(double(r[0]) / W, double(r[1]) / H, double(r[2]) / W, double(r[3]) / H);
    caption->SetDisplayPosition(r[2], r[3] + 4);
    const int lw = std::clamp(W / 5, 200, 300),
              lh = static_cast<int>(legend->GetNumberOfEntries() * fs * 1.45);
    legend->GetPositionCoordinate()->SetValue(8, 8);
    legend->GetPosition2Coordinate()->SetValue(lw, lh);
  }

  void set_view(ViewPreset preset) {
    view = preset;
    vtkCamera* cam = main->GetActiveCamera();
    const Camera& c = tree.camera;
    const Vec3 eye = c.position, fwd = glm::normalize(c.forward), up = glm::normalize(c.up);
    const Vec3 right = glm::normalize(glm::cross(fwd, up));
    const Vec3 world_up = std::abs(up.y) >= 0.5 ? Vec3(0, up.y > 0 ? 1 : -1, 0) : up;
    cam->ParallelProjectionOff();
    if (preset == ViewPreset::camera) {
      const double screen_h = c.screen_width * c.height / c.width;
      cam->SetPosition(eye.x, eye.y, eye.z);
      const Vec3 f = eye + fwd * c.screen_distance;
      cam->SetFocalPoint(f.x, f.y, f.z);
      cam->SetViewUp(up.x, up.y, up.z);
      cam->SetViewAngle(std::min(
          170.0, 2.0 * std::atan(0.5 * screen_h / c.screen_distance) * 180.0 / M_PI * 1.06));
      main->ResetCameraClippingRange();
      apply_visibility();
      update_texts();
      return;
    }
    Vec3 dir, view_up = world_up;
    if (preset == ViewPreset::top) {
      dir = -world_up;
      Vec3 ahead = fwd - glm::dot(fwd, world_up) * world_up;
      view_up = glm::length(ahead) > 1e-6 ? glm::normalize(ahead) : right;
    } else if (preset == ViewPreset::side) {
      dir = -right;
    } else {
      const double az = 40 * M_PI / 180, el = 28 * M_PI / 180;
      Vec3 d = glm::normalize(fwd * std::cos(az) + right * std::sin(az));
      dir = glm::normalize(d * std::cos(el) - world_up * std::sin(el));
    }
    const auto b = bounds_of(fitted_drawing(), c, true);
    const Vec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    const Vec3 from = centre - dir;
    cam->SetFocalPoint(centre.x, centre.y, centre.z);
    cam->SetPosition(from.x, from.y, from.z);
    cam->SetViewUp(view_up.x, view_up.y, view_up.z);
    cam->SetViewAngle(30);
    double bb[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
    main->ResetCamera(bb);
    fit_points(0.8);
    main->ResetCameraClippingRange();
    apply_visibility();
    update_texts();
  }

  // Zooms so that the rays' ends and the camera fill `fraction` of the window around its centre
  // (ResetCamera fits a bounding sphere, which leaves long thin trees small).
  void fit_points(double fraction) {
    std::vector<Vec3> points{tree.camera.position};
    for (const Segment& s : fitted_drawing().segments) {
      points.push_back(s.a);
      points.push_back(s.b);
    }
    const int* size = window->GetSize();
    double largest = 0;
    for (const Vec3& p : points) {
      auto q = project(p);
      if (!q) return;
      largest = std::max({largest, std::abs(q->x - 0.5 * size[0]) / (0.5 * size[0]),
                          std::abs(q->y - 0.5 * size[1]) / (0.5 * size[1])});
    }
    if (largest > 1e-9) main->GetActiveCamera()->Zoom(fraction / largest);
  }

  // ---- projection and picking --------------------------------------------------------------

  // World point -> window pixel (x right, y down); nullopt behind the eye.
  std::optional<ScreenPoint> project(const Vec3& p) {
    const int* size = window->GetSize();
    vtkMatrix4x4* m = main->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        main->GetTiledAspectRatio(), -1, 1);
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    if (out[3] <= 1e-12) return std::nullopt;
    ScreenPoint s;
    s.x = (out[0] / out[3] + 1.0) * 0.5 * size[0];
    s.y = size[1] - (out[1] / out[3] + 1.0) * 0.5 * size[1];
    s.depth = out[2] / out[3];
    return s;
  }

  // The part of a segment in front of the near plane, projected.
  std::optional<std::pair<ScreenPoint, ScreenPoint>> project_segment(Vec3 a, Vec3 b) {
    vtkMatrix4x4* m = main->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        main->GetTiledAspectRatio(), -1, 1);
    auto clip_d = [&](const Vec3& p) {
      const double in[4] = {p.x, p.y, p.z, 1.0};
      double out[4];
      m->MultiplyPoint(in, out);
      return out[2] + out[3];  // >= 0 in front of the near plane
    };
    const double da = clip_d(a), db = clip_d(b);
    if (da < 0 && db < 0) return std::nullopt;
    if (da < 0) a = a + (b - a) * (da / (da - db)) * 1.000001;
    if (db < 0) b = b + (a - b) * (db / (db - da)) * 1.000001;
    auto pa = project(a), pb = project(b);
    if (!pa || !pb) return std::nullopt;
    return std::make_pair(*pa, *pb);
  }

  std::vector<OnScreen> on_screen() {
    std::vector<OnScreen> items;
    if (shown[kRays]) {
      for (const Segment& s : drawing.segments) {
        auto p = project_segment(s.a, s.b);
        if (!p) continue;
        items.push_back({s.node, false, p->first.x, p->first.y, p->second.x, p->second.y,
                         std::min(p->first.depth, p->second.depth)});
      }
    }
    if (shown[kHits]) {
      for (const HitPoint& h : drawing.hits) {
        auto p = project(h.point);
        if (!p) continue;
        items.push_back({h.node, true, p->x, p->y, p->x, p->y, p->depth});
      }
    }
    return items;
  }

  bool on_image(double x_down, double y_down) const {
    if (!(shown[kImage] && image.width() > 0)) return false;
    const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
    const auto r = image_rect();
    const double y_up = size[1] - y_down;
    return x_down >= r[0] && x_down < r[2] && y_up >= r[1] && y_up < r[3];
  }

  std::string click(double x, double y) {
    const int* size = window->GetSize();
    if (on_image(x, y)) {
      panel->SetDisplayPoint(x, size[1] - 1 - y, 0);
      panel->DisplayToWorld();
      double w[4];
      panel->GetWorldPoint(w);
      if (w[3] != 0) {
        for (int k = 0; k < 3; ++k) w[k] /= w[3];
      }
      const int px = static_cast<int>(std::floor(w[0]));
      const int py = static_cast<int>(std::floor(tree.camera.height - w[1]));
      if (px < 0 || py < 0 || px >= tree.camera.width || py >= tree.camera.height)
        return "clicked beside the image";
      return trace_pixel(px, py);
    }
    const auto picked = pick_on_screen(on_screen(), x, y, kPickTolerance);
    selected = picked;
    rebuild();
    if (!picked) return "picked nothing";
    const RayNode& n = pixel().samples[picked->sample].rays[picked->id];
    return "picked ray " + std::to_string(picked->id) + " (sample " +
           std::to_string(picked->sample) + "): " + ray_kind_name(n.start.kind);
  }

  std::string trace_pixel(int x, int y) {
    tree.pixels.push_back(tracer.trace(x, y));
    pixel_index = static_cast<int>(tree.pixels.size()) - 1;
    selected.reset();
    filter.sample = -1;
    rebuild();
    size_t rays_count = 0;
    for (const Sample& s : pixel().samples) rays_count += s.rays.size();
    return "traced pixel " + std::to_string(x) + "," + std::to_string(y) + ": " +
           std::to_string(rays_count) + " rays";
  }

  std::string describe_screen() {
    main->ResetCameraClippingRange();
    std::string out;
    char line[256];
    for (const OnScreen& s : on_screen()) {
      const RayNode& n = pixel().samples[s.node.sample].rays[s.node.id];
      if (s.point) {
        std::snprintf(line, sizeof line, "hit %d %d %.2f %.2f\n", s.node.sample, s.node.id, s.x0,
                      s.y0);
      } else {
        std::snprintf(line, sizeof line, "segment %d %d %s %.2f %.2f %.2f %.2f\n", s.node.sample,
                      s.node.id, ray_kind_name(n.start.kind), s.x0, s.y0, s.x1, s.y1);
      }
      out += line;
    }
    // Segments' styles (a blocked feeler is red up to its blocker) in drawing order.
    for (const Segment& s : drawing.segments) {
      auto p = project_segment(s.a, s.b);
      if (!p || !shown[kRays]) continue;
      std::snprintf(line, sizeof line, "style %d %d %s %.2f %.2f %.2f %.2f\n", s.node.sample,
                    s.node.id, style_name(s.style), p->first.x, p->first.y, p->second.x,
                    p->second.y);
      out += line;
    }
    if (overlay && show_compare) out += describe_compare_screen();
    if (shown[kImage] && image.width() > 0) {
      // Where the image's corners are drawn (the panel leaves a thin frame around it).
      const int* size = window->GetSize();
      double corner[2][2];
      const double world[2][2] = {{0.0, double(tree.camera.height)},
                                  {double(tree.camera.width), 0.0}};
      for (int c = 0; c < 2; ++c) {
        panel->SetWorldPoint(world[c][0], world[c][1], 0, 1);
        panel->WorldToDisplay();
        double d[3];
        panel->GetDisplayPoint(d);
        corner[c][0] = d[0];
        corner[c][1] = size[1] - 1 - d[1];
      }
      std::snprintf(line, sizeof line, "image %.2f %.2f %.2f %.2f %d %d\n", corner[0][0],
                    corner[0][1], corner[1][0], corner[1][1], tree.camera.width,
                    tree.camera.height);
      out += line;
    }
    return out;
  }

  // The compared tree: "compare segment SAMPLE ID KIND x0 y0 x1 y1" per segment drawn, and
  // "compare first SAMPLE ID" for the highlighted ray.
  std::string describe_compare_screen() {
    std::string out;
    char line[256];
    const PixelTree& p = opt.compare->pixel();
    if (shown[kRays]) {
      for (const Segment& s : overlay->drawing().segments) {
        auto q = project_segment(s.a, s.b);
        if (!q) continue;
        std::snprintf(line, sizeof line, "compare segment %d %d %s %.2f %.2f %.2f %.2f\n",
                      s.node.sample, s.node.id,
                      ray_kind_name(p.samples[s.node.sample].rays[s.node.id].start.kind),
                      q->first.x, q->first.y, q->second.x, q->second.y);
        out += line;
      }
    }
    if (const auto f = overlay->highlighted()) {
      std::snprintf(line, sizeof line, "compare first %d %d\n", f->sample, f->id);
      out += line;
    }
    return out;
  }

  // ---- keys --------------------------------------------------------------------------------

  static std::string help_string() {
    return "raystep-inspect: keys and mouse\n"
           "\n"
           "left drag: turn   shift+left / middle drag: pan   wheel / right drag: zoom\n"
           "click a ray or hit point: select it and show its recorded fields\n"
           "click a pixel of the rendered image: trace it with the engine and show its tree\n"
           "\n"
           "p / Up    parent              c / Down   first child\n"
           "n / Right next sibling        b / Left   previous sibling\n"
           "Tab       next ray            Esc        back to the pixel's summary\n"
           "g         generation: all, 0, 1, ...\n"
           "k         kind: all, primary, reflected, refracted, shadow\n"
           "a         sample (with --aa): all, 0 to 3\n"
           "1 to 9    layers: 1 meshes  2 rays  3 hit points  4 normals  5 spheres\n"
           "                  6 lights  7 camera  8 legend  9 image\n"
           "0         the compared tree (--compare): shown, hidden\n"
           "s         spheres: tested by the rays shown, all (one level), none\n"
           "[ and ]   sphere level down and up\n"
           "+ and -   mesh opacity\n"
           "v         view: camera, top, side, fit      r  fit this view again\n"
           "x         save a screenshot (raystep-inspect-N.png)\n"
           "h         this help                         q  quit";
  }

  void select(std::optional<NodeRef> r) {
    selected = r;
    rebuild();
  }

  void step(const std::string& how) {
    const PixelTree& p = pixel();
    if (!selected) {
      select(NodeRef{filter.sample < 0 ? 0 : filter.sample, 0});
      return;
    }
    const Sample& s = p.samples[selected->sample];
    const RayNode& n = s.rays[selected->id];
    if (how == "parent") {
      if (n.start.parent >= 0) select(NodeRef{selected->sample, n.start.parent});
    } else if (how == "child") {
      if (!n.children.empty()) select(NodeRef{selected->sample, n.children.front()});
    } else if (how == "next" || how == "previous") {
      if (n.start.parent < 0) return;
      const auto& sib = s.rays[n.start.parent].children;
      auto it = std::find(sib.begin(), sib.end(), n.id);
      if (it == sib.end()) return;
      const long i = it - sib.begin() + (how == "next" ? 1 : -1);
      if (i >= 0 && i < static_cast<long>(sib.size())) select(NodeRef{selected->sample, sib[i]});
    } else if (how == "tab") {
      NodeRef r = *selected;
      if (++r.id >= static_cast<int>(s.rays.size())) {
        r.id = 0;
        r.sample = (r.sample + 1) % static_cast<int>(p.samples.size());
      }
      select(r);
    }
  }

  int max_generation() {
    int m = 0;
    for (const Sample& s : pixel().samples)
      for (const RayNode& n : s.rays) m = std::max(m, n.start.generation);
    return m;
  }

  void key(const std::string& k) {
    if (k == "h" || k == "H" || k == "question") {
      help = !help;
    } else if (k == "q" || k == "Q") {
      if (interactor) interactor->TerminateApp();
      return;
    } else if (k == "p" || k == "Up") {
      step("parent");
    } else if (k == "c" || k == "Down") {
      step("child");
    } else if (k == "n" || k == "Right") {
      step("next");
    } else if (k == "b" || k == "Left") {
      step("previous");
    } else if (k == "Tab") {
      step("tab");
    } else if (k == "Escape") {
      select(std::nullopt);
    } else if (k == "g") {
      filter.generation = filter.generation >= max_generation() ? -1 : filter.generation + 1;
      rebuild();
    } else if (k == "k") {
      filter.kind = filter.kind >= 3 ? -1 : filter.kind + 1;
      rebuild();
    } else if (k == "a") {
      const int n = static_cast<int>(pixel().samples.size());
      filter.sample = n <= 1 || filter.sample >= n - 1 ? -1 : filter.sample + 1;
      rebuild();
    } else if (k == "0") {
      show_compare = !show_compare;
      rebuild();
    } else if (k.size() == 1 && k[0] >= '1' && k[0] <= '9') {
      const int layer = k[0] - '1';
      shown[layer] = !shown[layer];
      if (layer == kImage && image.width() <= 0) shown[layer] = false;
      rebuild();
    } else if (k == "s") {
      spheres = spheres == SphereMode::tested ? SphereMode::all
                : spheres == SphereMode::all  ? SphereMode::none
                                              : SphereMode::tested;
      if (spheres != SphereMode::none) shown[kSpheres] = !tree.spheres.empty();
      rebuild();
    } else if (k == "bracketleft" || k == "bracketright") {
      const int top = max_sphere_level(tree);
      sphere_level = std::clamp(sphere_level + (k == "bracketright" ? 1 : -1), 0, std::max(0, top));
      if (spheres != SphereMode::all) spheres = SphereMode::all;
      rebuild();
    } else if (k == "plus" || k == "equal" || k == "KP_Add" || k == "minus" || k == "KP_Subtract" ||
               k == "underscore") {
      const double step = (k == "plus" || k == "equal" || k == "KP_Add") ? 0.1 : -0.1;
      meshes->GetProperty()->SetOpacity(
          std::clamp(meshes->GetProperty()->GetOpacity() + step, 0.0, 1.0));
      update_texts();
    } else if (k == "v") {
      set_view(static_cast<ViewPreset>((static_cast<int>(view) + 1) % 4));
    } else if (k == "r") {
      set_view(view);
    } else if (k == "x") {
      const std::string name = "raystep-inspect-" + std::to_string(++screenshots) + ".png";
      write_png(name);
      std::cout << "wrote " << name << std::endl;
    } else {
      return;
    }
    update_texts();
    if (interactor) window->Render();  // headless (--press), the next screenshot renders
  }

  void write_png(const std::string& path) {
    main->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    // Written beside its name and renamed when complete: a failed write leaves nothing behind.
    TempFile file(path);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.path().c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(file.path())) {
      throw InputError(path, "", "a PNG file that can be written", "an error while writing it");
    }
    file.commit();
  }

  void on_resize() { layout(); }
};

namespace {

void InspectorStyle::OnLeftButtonDown() {
  const int* pos = GetInteractor()->GetEventPosition();
  down_[0] = pos[0];
  down_[1] = pos[1];
  const int* size = GetInteractor()->GetRenderWindow()->GetSize();
  on_image_ = owner && owner->on_image(pos[0], size[1] - 1 - pos[1]);
  if (!on_image_) vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
}

void InspectorStyle::OnLeftButtonUp() {
  if (!on_image_) vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
  const int* pos = GetInteractor()->GetEventPosition();
  if (owner && std::abs(pos[0] - down_[0]) + std::abs(pos[1] - down_[1]) <= 3) {
    const int* size = GetInteractor()->GetRenderWindow()->GetSize();
    std::cout << owner->click(pos[0], size[1] - 1 - pos[1]) << std::endl;
    GetInteractor()->GetRenderWindow()->Render();
  }
  on_image_ = false;
}

void InspectorStyle::OnKeyPress() {
  if (owner) owner->key(GetInteractor()->GetKeySym() ? GetInteractor()->GetKeySym() : "");
}

}  // namespace

InspectorWindow::InspectorWindow(TreeFile& tree, Scene& scene, PixelTracer& tracer,
                                 const Image& image, int pixel_index, const ViewOptions& options)
    : impl_(std::make_unique<Impl>(tree, scene, tracer, image, pixel_index, options)) {}

InspectorWindow::~InspectorWindow() = default;

void InspectorWindow::render() {
  impl_->main->ResetCameraClippingRange();
  impl_->window->Render();
}

void InspectorWindow::screenshot(const std::string& path) { impl_->write_png(path); }

std::string InspectorWindow::click(double x, double y) { return impl_->click(x, y); }

void InspectorWindow::press(const std::string& key) { impl_->key(key); }

std::string InspectorWindow::describe_screen() { return impl_->describe_screen(); }

std::string InspectorWindow::panel_text() const { return impl_->panel_string(); }
std::string InspectorWindow::help_text() const {
  return impl_->help ? Impl::help_string() : std::string();
}

void InspectorWindow::run() {
  Impl& m = *impl_;
  m.interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  m.interactor->SetRenderWindow(m.window);
  vtkNew<InspectorStyle> style;
  style->owner = &m;
  m.interactor->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> resize;
  resize->SetClientData(&m);
  resize->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { static_cast<Impl*>(data)->on_resize(); });
  m.window->AddObserver(vtkCommand::WindowResizeEvent, resize);
  m.interactor->Initialize();
  m.layout();
  m.window->Render();
  m.interactor->Start();
}

}  // namespace raystep::inspect
