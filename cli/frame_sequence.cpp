#include "frame_sequence.hpp"

#include <cstdio>
#include <filesystem>

namespace raystep::cli {

std::string frame_path(const std::string& output, int frame) {
  const std::filesystem::path p(output);
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", frame);
  std::filesystem::path named = p.parent_path() / (p.stem().string() + number);
  return named.string() + p.extension().string();
}

}  // namespace raystep::cli
