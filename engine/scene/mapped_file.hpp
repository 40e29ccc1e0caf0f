#pragma once
// A mesh file's bytes as our readers see them: the file mapped into memory, read only, its
// pages brought in at once (MAP_POPULATE) rather than one fault at a time. Against reading it
// into a string, this saves zeroing and copying the whole file (a fifth of the time of reading
// a binary PLY). One risk a copy does not have: a file cut shorter by another program while it
// is read ends the process (SIGBUS), as it would any program that maps files.
#include <string_view>

#include "core/input_file.hpp"

namespace raystep {

class MappedFile {
 public:
  // Throws InputError naming the file if it cannot be mapped.
  explicit MappedFile(const InputFile& file);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace raystep
