// Writing what the window shows as a PNG: --screenshot and the x key.
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/temp_file.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

void InspectorWindow::Impl::write_png(const std::string& path) {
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

}  // namespace raystep::inspect
