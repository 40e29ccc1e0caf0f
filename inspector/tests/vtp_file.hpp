#pragma once
// A .vtp file read back with VTK's own reader (the one ParaView uses), for the export tests.
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <string>

namespace raystep::inspect {

inline vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(reader->GetOutput());
  return out;
}

}  // namespace raystep::inspect
