#pragma once
// The .vtm file of --export-vtp: a VTK XML multiblock index that lists the exported .vtp files
// by name, so that ParaView opens all of them in one go, one named block each. The index only
// names the files; their data stays in the .vtp files beside it (no VTK needed to write it).
#include <string>
#include <vector>

namespace raystep::inspect {

struct VtmBlock {
  std::string name;  // shown in ParaView's pipeline browser ("rays")
  std::string file;  // relative to the .vtm's folder ("rays.vtp")
};

// The XML text of the index (vtkXMLMultiBlockDataReader reads it; blocks in the order given).
std::string vtm_index_text(const std::vector<VtmBlock>& blocks);

}  // namespace raystep::inspect
