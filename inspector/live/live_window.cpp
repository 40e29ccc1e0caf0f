// The live window (live_window.hpp): the image, its passes, the texts, clicks and the loop. The
// render runs on the worker's thread (render_worker.hpp); this thread alone touches VTK, and
// changes the scene only while no render runs.
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyle.h>
#include <vtkObjectFactory.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "core/error.hpp"
#include "core/temp_file.hpp"
#include "core/transfer_curve.hpp"
#include "live/live_window_impl.hpp"
#include "window_png.hpp"

namespace raystep::inspect {

namespace {

// How often the loop looks for a new pass: 25 times a second, smooth enough for a coarse pass
// that takes a few milliseconds, and idle enough to leave the cores to the render.
constexpr int kPollMilliseconds = 40;

class LiveStyle : public vtkInteractorStyle {
 public:
  static LiveStyle* New();
  vtkTypeMacro(LiveStyle, vtkInteractorStyle)

      LiveWindow::Impl* owner = nullptr;

  void OnLeftButtonDown() override {
    const int* p = GetInteractor()->GetEventPosition();
    down_[0] = last_[0] = p[0];
    down_[1] = last_[1] = p[1];
    pressed_ = true;
    dragged_ = false;
  }
  // A drag up or down steps the light's chosen field, one step for every kDragPixels: the
  // intensity, the cone or the position follow the hand, and the image follows them.
  void OnMouseMove() override {
    if (!pressed_ || !owner) return;
    const int* p = GetInteractor()->GetEventPosition();
    if (std::abs(p[0] - down_[0]) + std::abs(p[1] - down_[1]) > 3) dragged_ = true;
    if (!dragged_) return;
    const int steps = (p[1] - last_[1]) / kDragPixels;
    if (steps == 0) return;
    last_[1] += steps * kDragPixels;
    owner->drag(steps);
  }
  void OnLeftButtonUp() override {
    pressed_ = false;
    const int* p = GetInteractor()->GetEventPosition();
    if (!owner || dragged_ || std::abs(p[0] - down_[0]) + std::abs(p[1] - down_[1]) > 3) return;
    const int* size = GetInteractor()->GetRenderWindow()->GetSize();
    try {  // nothing may escape into VTK's event loop
      std::cout << owner->click(p[0], size[1] - 1 - p[1]) << std::endl;
    } catch (const std::exception& e) {
      owner->note = std::string("error: ") + e.what();
      std::cerr << owner->note << std::endl;
    }
  }
  void OnKeyPress() override {
    if (owner && GetInteractor()->GetKeySym()) owner->key(GetInteractor()->GetKeySym());
  }
  // VTK's own keys (w wireframe, r reset, e and q exit, ...) stay off: h lists the live keys.
  void OnChar() override {}
  // The picture is an image, not a scene to turn: the mouse only clicks.
  void OnMouseWheelForward() override {}
  void OnMouseWheelBackward() override {}

 private:
  int down_[2] = {0, 0}, last_[2] = {0, 0};
  bool pressed_ = false, dragged_ = false;
};
vtkStandardNewMacro(LiveStyle);

void style_text(vtkTextActor* t, int size) {
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontFamilyToCourier();
  p->SetFontSize(size);
  p->SetColor(1, 1, 1);
  p->SetBackgroundColor(0, 0, 0);
  p->SetBackgroundOpacity(0.6);
}

}  // namespace

LiveWindow::Impl::Impl(LiveSession& s, const LiveWindowOptions& o) : session(s), opt(o) {
  const CameraDescription& c = session.description().camera;
  int w = opt.width, h = opt.height;
  if (w <= 0 || h <= 0) {
    // The image at a whole multiple of its size, as large as fits 1200x800.
    const int k = std::max(1, std::min(1200 / c.width, 800 / c.height));
    w = std::clamp(c.width * k, 400, 1280);
    h = std::clamp(c.height * k, 300, 800);
  }
  window->SetSize(w, h);
  window->SetWindowName("raystep-inspect --live");
  window->SetOffScreenRendering(opt.offscreen ? 1 : 0);
  window->AddRenderer(renderer);
  renderer->SetBackground(0.08, 0.08, 0.1);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  image_actor->InterpolateOff();  // the coarse passes' blocks stay blocks
  image_actor->VisibilityOff();   // until the first pass: VTK complains of an actor without input
  renderer->AddActor(image_actor);
  for (vtkTextActor* t : {status.Get(), panel.Get(), menu_text.Get(), note_text.Get()}) {
    style_text(t, 14);
    renderer->AddActor2D(t);
  }
  style_text(help_text, 13);
  help_text->GetTextProperty()->SetBackgroundOpacity(0.85);
  renderer->AddActor2D(help_text);
  status->GetTextProperty()->SetVerticalJustificationToTop();
  menu_text->GetTextProperty()->SetVerticalJustificationToTop();
  note_text->GetTextProperty()->SetJustificationToRight();
  help_text->GetTextProperty()->SetVerticalJustificationToCentered();

  vtkNew<vtkPolyDataMapper2D> lines;
  lines->SetInputData(light_lines);
  light_actor->SetMapper(lines);
  light_actor->GetProperty()->SetColor(1.0, 0.9, 0.3);
  light_actor->GetProperty()->SetLineWidth(2);
  light_actor->GetProperty()->SetPointSize(7);
  renderer->AddActor2D(light_actor);
  restart();
}

void LiveWindow::Impl::restart() {
  final = false;
  worker.start(session.live());
}

void LiveWindow::Impl::change(const std::function<void()>& edit) {
  worker.stop();
  try {
    edit();
    session.live().prepare();
  } catch (const std::exception& e) {  // InputError, or an accelerator this build lacks
    note = std::string("error: ") + e.what();
    std::cerr << note << std::endl;
  }
  restart();
}

void LiveWindow::Impl::upload(const ShownPass& pass) {
  const int w = pass.image.width(), h = pass.image.height();
  int dims[3] = {0, 0, 0};
  if (image_data) image_data->GetDimensions(dims);
  if (!image_data || dims[0] != w || dims[1] != h) {
    image_data = vtkSmartPointer<vtkImageData>::New();
    image_data->SetDimensions(w, h, 1);
    // World units are the image's pixels, x right and y up, (0, 0) its bottom-left corner.
    image_data->SetOrigin(0.5, 0.5, 0);
    image_data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    image_actor->SetInputData(image_data);
    image_actor->VisibilityOn();
  }
  for (int y = 0; y < h; ++y) {
    auto* row = static_cast<unsigned char*>(image_data->GetScalarPointer(0, h - 1 - y, 0));
    for (int x = 0; x < w; ++x) {
      const Color c = pass.image.at(x, y);
      // The image is light; the screen wants the codes a PNG of it holds (sRGB).
      for (int k = 0; k < 3; ++k)
        row[3 * x + k] = static_cast<unsigned char>(
            std::lround(srgb_encode(std::clamp(double(c[k]), 0.0, 1.0)) * 255.0));
    }
  }
  image_data->Modified();
  shown = pass;
}

bool LiveWindow::Impl::poll() {
  std::optional<ShownPass> pass = worker.take();
  if (const std::string e = worker.error(); !e.empty() && !worker.running()) note = "error: " + e;
  trees.reap();
  if (!pass) return false;
  upload(*pass);
  final = pass->last;
  if (final) {
    const std::vector<std::string> saves = std::move(image_saves);
    image_saves.clear();
    for (const auto& path : saves) {
      try {
        save_image_now("F3", path);
      } catch (const std::exception& e) {
        note = std::string("error: ") + e.what();
        std::cerr << note << std::endl;
      }
    }
  }
  layout();
  update_texts();
  window->Render();
  return true;
}

void LiveWindow::Impl::wait_final() {
  worker.wait();
  poll();
  if (!final) throw std::runtime_error("the render ended before its last pass: " + worker.error());
}

LiveWindow::Impl::Fit LiveWindow::Impl::fit() const {
  const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
  const double W = shown ? shown->image.width() : session.description().camera.width;
  const double H = shown ? shown->image.height() : session.description().camera.height;
  Fit f;
  f.scale = std::min(size[0] / W, size[1] / H);
  f.x0 = 0.5 * (size[0] - W * f.scale);
  f.y0 = 0.5 * (size[1] - H * f.scale);
  return f;
}

void LiveWindow::Impl::layout() {
  const int* size = window->GetSize();
  const Fit f = fit();
  const double W = shown ? shown->image.width() : session.description().camera.width;
  const double H = shown ? shown->image.height() : session.description().camera.height;
  vtkCamera* cam = renderer->GetActiveCamera();
  // The window's centre on the image's centre; the parallel scale is half the window's height
  // in image pixels.
  const double cx = W / 2 + (size[0] / 2.0 - (f.x0 + W * f.scale / 2)) / f.scale;
  const double cy = H / 2 + (size[1] / 2.0 - (f.y0 + H * f.scale / 2)) / f.scale;
  cam->SetFocalPoint(cx, cy, 0);
  cam->SetPosition(cx, cy, 10);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(size[1] / (2.0 * f.scale));
  renderer->ResetCameraClippingRange();
  // The texts as they are now, then placed by their sizes: the status line top left, the menu
  // under it on the right, the light panel bottom left, the note bottom right, the help centred.
  update_texts();
  double status_size[2] = {0, 0}, menu_size[2] = {0, 0}, help_size[2] = {0, 0};
  status->GetSize(renderer, status_size);
  menu_text->GetSize(renderer, menu_size);
  help_text->GetSize(renderer, help_size);
  status->SetDisplayPosition(8, size[1] - 8);
  panel->SetDisplayPosition(8, 8);
  menu_text->SetDisplayPosition(std::max(8, static_cast<int>(size[0] - 8 - menu_size[0])),
                                std::max(8, static_cast<int>(size[1] - 16 - status_size[1])));
  note_text->SetDisplayPosition(size[0] - 8, 8);
  help_text->SetDisplayPosition(std::max(8, static_cast<int>((size[0] - help_size[0]) / 2)),
                                size[1] / 2);
  update_light_overlay();
}

std::string LiveWindow::Impl::pass_text() const {
  if (!shown) return "rendering ...";
  char text[96];
  if (final) {
    std::snprintf(text, sizeof text, "final %dx%d, %.2f s", shown->image.width(),
                  shown->image.height(), shown->seconds);
  } else {
    std::snprintf(text, sizeof text, "pass of %dx%d blocks, %.2f s ...", shown->block, shown->block,
                  shown->seconds);
  }
  return text;
}

void LiveWindow::Impl::update_texts() {
  status->SetInput((session.status() + "\n" + pass_text()).c_str());
  panel->SetInput(session.light_panel().text(session.description()).c_str());
  panel->SetVisibility(light_panel);
  menu_text->SetInput(session.menu().text().c_str());
  menu_text->SetVisibility(menu);
  help_text->SetInput(help_string().c_str());
  help_text->SetVisibility(help);
  note_text->SetInput(note.c_str());
  note_text->SetVisibility(!note.empty());
}

std::string LiveWindow::Impl::click(double x_down, double y_down) {
  const int* size = window->GetSize();
  const Fit f = fit();
  const CameraDescription& c = session.description().camera;
  const double W = shown ? shown->image.width() : c.width;
  const double H = shown ? shown->image.height() : c.height;
  const double top = size[1] - (f.y0 + H * f.scale);
  const double ix = (x_down - f.x0) / f.scale, iy = (y_down - top) / f.scale;
  if (ix < 0 || iy < 0 || ix >= W || iy >= H) {
    note = "clicked outside the image";
    update_texts();
    window->Render();
    return note;
  }
  // In the camera's pixels (the shown pass may be of the size before a resolution key).
  const int x = std::min(c.width - 1, static_cast<int>(ix * c.width / W));
  const int y = std::min(c.height - 1, static_cast<int>(iy * c.height / H));
  // Read alongside the render, if one runs: both only read the scene, which changes only while
  // no render runs (render_worker.hpp).
  const TracedTree t = trees.trace(session.live(), x, y);
  const std::string line = "traced pixel " + std::to_string(x) + "," + std::to_string(y) + ": " +
                           std::to_string(t.rays) + " rays; its tree in 3-D: raystep-inspect " +
                           t.tree;
  note = "pixel " + std::to_string(x) + "," + std::to_string(y) +
         ": its tree opens in a window "
         "of its own (Esc closes it)";
  if (opt.offscreen) {
    std::cout << line << std::endl;
    const int code = trees.print(t, "");
    if (code != 0)
      throw std::runtime_error("the tree view of the pixel failed (exit " + std::to_string(code) +
                               ")");
  } else {
    trees.open(t);
  }
  update_texts();
  window->Render();
  return line;
}

void LiveWindow::Impl::drag(int steps) {
  change([&] {
    for (int i = 0; i < std::abs(steps); ++i)
      if (!session.step_light(steps > 0 ? 1 : -1)) note = "no light to change (Insert adds one)";
  });
  layout();
  window->Render();
}

void LiveWindow::Impl::write_png(const std::string& path) {
  layout();
  update_texts();
  write_window_png(window, path);
}

void LiveWindow::Impl::save_image_now(const std::string& option, const std::string& path) {
  session.save_image(option, path, shown->image);
  note = "wrote " + path;
  std::cout << note << std::endl;
}

// ---- the public face ---------------------------------------------------------------------

LiveWindow::LiveWindow(LiveSession& session, const LiveWindowOptions& options)
    : impl_(std::make_unique<Impl>(session, options)) {
  if (options.offscreen) impl_->wait_final();
}

LiveWindow::~LiveWindow() { impl_->worker.stop(); }

void LiveWindow::press(const std::string& key) {
  impl_->key(key);
  impl_->wait_final();
}

std::string LiveWindow::burst(const std::vector<std::string>& keys) {
  const int before = impl_->worker.cancelled();
  for (const auto& k : keys) impl_->key(k);
  impl_->wait_final();
  return "burst of " + std::to_string(keys.size()) +
         " keys: " + std::to_string(impl_->worker.cancelled() - before) + " renders cancelled";
}

std::string LiveWindow::click(double x, double y) {
  const std::string line = impl_->click(x, y);
  impl_->wait_final();
  return line;
}

void LiveWindow::drag(double, double, double dy) {
  // Window y grows downwards; a drag up is a step up. Whole steps only, as the mouse gives them.
  const int steps = static_cast<int>(-dy / kDragPixels);
  if (steps != 0) impl_->drag(steps);
  impl_->wait_final();
}

void LiveWindow::screenshot(const std::string& path) { impl_->write_png(path); }

void LiveWindow::save_scene(const std::string& path) {
  impl_->session.save_scene("--save-scene", path);
  std::cout << "wrote " << path << std::endl;
}

void LiveWindow::save_image(const std::string& path) {
  impl_->wait_final();
  impl_->save_image_now("--save-image", path);
}

std::string LiveWindow::panel_text() const {
  Impl& m = *impl_;
  std::string s = "--- status\n" + m.session.status() + "\n" + m.pass_text() + "\n--- light\n" +
                  m.session.light_panel().text(m.session.description()) + "\n";
  if (!m.note.empty()) s += "--- note\n" + m.note + "\n";
  if (m.menu) s += "--- menu\n" + m.session.menu().text() + "\n";
  if (m.help) s += "--- help\n" + Impl::help_string() + "\n";
  return s;
}

void LiveWindow::run() {
  Impl& m = *impl_;
  m.interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  m.interactor->SetRenderWindow(m.window);
  vtkNew<LiveStyle> style;
  style->owner = &m;
  m.interactor->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> tick;
  tick->SetClientData(&m);
  tick->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { static_cast<Impl*>(data)->poll(); });
  m.interactor->AddObserver(vtkCommand::TimerEvent, tick);
  vtkNew<vtkCallbackCommand> resize;
  resize->SetClientData(&m);
  resize->SetCallback(
      [](vtkObject*, unsigned long, void* data, void*) { static_cast<Impl*>(data)->layout(); });
  m.window->AddObserver(vtkCommand::WindowResizeEvent, resize);
  m.interactor->Initialize();
  m.interactor->CreateRepeatingTimer(kPollMilliseconds);
  m.layout();
  m.update_texts();
  m.window->Render();
  m.interactor->Start();
  m.worker.stop();
  m.trees.close_all();
}

}  // namespace raystep::inspect
