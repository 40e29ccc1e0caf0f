#include "scene/mapped_file.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace raystep {

MappedFile::MappedFile(const InputFile& file) : size_(static_cast<size_t>(file.size())) {
  if (size_ == 0) return;  // mmap refuses a length of 0: an empty file is an empty view
  void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd(), 0);
  if (p == MAP_FAILED) {
    throw InputError(file.path(), "", "a mesh file that can be read", std::strerror(errno));
  }
  ::madvise(p, size_, MADV_SEQUENTIAL);
  data_ = static_cast<const char*>(p);
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace raystep
