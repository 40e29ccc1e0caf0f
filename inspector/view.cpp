// The public face of the inspector's window (view.hpp) and the mouse: a drag turns the view as
// VTK's trackball does, a click (press and release at most 3 pixels apart) picks a ray or traces
// a pixel of the image. The window's insides are in view_impl.hpp and the view_*.cpp files.
#include "view.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>

#include <cstdlib>
#include <iostream>

#include "view_impl.hpp"

namespace raystep::inspect {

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
