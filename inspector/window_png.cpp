#include "window_png.hpp"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/temp_file.hpp"

namespace raystep::inspect {

void write_window_png(vtkRenderWindow* window, const std::string& path) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  TempFile file(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.path().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(file.path()))
    throw InputError(path, "", "a PNG file that can be written", "an error while writing it");
  file.commit();
}

}  // namespace raystep::inspect
