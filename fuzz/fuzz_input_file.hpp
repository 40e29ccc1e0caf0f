#pragma once
// The fuzz input as a file: the mesh importer and the image readers take a path, and choose
// their reader by its extension, so a target writes the bytes to /tmp under a name that ends
// in the extension it wants. The file is removed when the object goes out of scope, also when
// the code under test throws. The process id keeps parallel fuzzers (-jobs) apart.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace raystep::fuzz {

class FuzzInputFile {
 public:
  FuzzInputFile(const uint8_t* data, size_t size, const std::string& extension)
      : path_("/tmp/raystep-fuzz-" + std::to_string(::getpid()) + extension) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~FuzzInputFile() { ::unlink(path_.c_str()); }
  FuzzInputFile(const FuzzInputFile&) = delete;
  FuzzInputFile& operator=(const FuzzInputFile&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace raystep::fuzz
