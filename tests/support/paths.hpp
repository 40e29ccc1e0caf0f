#pragma once
// Where tests find the repository, the built programs and a folder to write into.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace raystep::test {

inline std::string source_path(const std::string& relative) {
  return std::string(RAYSTEP_SOURCE_DIR) + "/" + relative;
}
inline std::string bin_path(const std::string& program) {
  return std::string(RAYSTEP_BIN_DIR) + "/" + program;
}
// A fresh folder per test name under build/test-output/.
inline std::string output_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(RAYSTEP_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}
// A file's bytes, whole ("" when it cannot be read): to compare outputs byte for byte.
inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace raystep::test
