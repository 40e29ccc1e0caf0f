#include "trace/tree_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace raystep {

TreeEncoding encoding_for_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".cbor" ? TreeEncoding::cbor : TreeEncoding::json;
}

TreeEncoding encoding_of_content(unsigned char first_byte) {
  return first_byte >= 0xA0 && first_byte <= 0xBF ? TreeEncoding::cbor : TreeEncoding::json;
}

}  // namespace raystep
