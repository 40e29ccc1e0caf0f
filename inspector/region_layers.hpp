#pragma once
// The bundle of a region (region_bundle.hpp) as VTK poly data, each layer one poly data for all
// the pixels together, made in one pass over what the filter shows: a few actors draw thousands
// of pixels, where an actor per ray or per pixel would not open in seconds. Each ray's cell
// carries its pixel, sample and id.
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "region_bundle.hpp"

namespace raystep::inspect {

// The shown segments as line cells. Cell data: pixel (its index in the file), sample, node (the
// ray's id), and "colors" (the style's RGB bytes, the scalars).
vtkSmartPointer<vtkPolyData> region_rays_polydata(const RegionBundle& b,
                                                  const std::vector<uint32_t>& segments);
// The shown hit points as vertex cells. Point data: pixel, sample, node.
vtkSmartPointer<vtkPolyData> region_hits_polydata(const RegionBundle& b,
                                                  const std::vector<uint32_t>& hits);
// The shading normals at the shown hit points as short lines `length` long: an arrow glyph at
// each of a region's many hits would make millions of triangles.
vtkSmartPointer<vtkPolyData> region_normals_polydata(const RegionBundle& b,
                                                     const std::vector<uint32_t>& hits,
                                                     double length);
// Where the shown feelers met blockers, as vertex cells.
vtkSmartPointer<vtkPolyData> region_blockers_polydata(const RegionBundle& b,
                                                      const std::vector<uint32_t>& blockers);
// The far ends of the shown rays that hit nothing, with their directions (the vectors) and
// colours (the scalars), for arrowheads.
vtkSmartPointer<vtkPolyData> region_open_ends_polydata(const RegionBundle& b,
                                                       const std::vector<uint32_t>& segments);

}  // namespace raystep::inspect
