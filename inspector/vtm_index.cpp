#include "vtm_index.hpp"

namespace raystep::inspect {

namespace {

// The names and files are ours (letters, digits, '_' and '.'), but an attribute value is
// escaped all the same, so that the index stays well-formed whatever it is given.
std::string xml_attribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string vtm_index_text(const std::vector<VtmBlock>& blocks) {
  // Version 1.0 of the multiblock format: one DataSet element per block, numbered in order,
  // its `file` relative to the index.
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <vtkMultiBlockDataSet>\n";
  for (size_t i = 0; i < blocks.size(); ++i) {
    out += "    <DataSet index=\"" + std::to_string(i) + "\" name=\"" +
           xml_attribute(blocks[i].name) + "\" file=\"" + xml_attribute(blocks[i].file) + "\"/>\n";
  }
  out += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  return out;
}

}  // namespace raystep::inspect
