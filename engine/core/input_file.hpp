#pragma once
// One place that opens an input file (a scene, a mesh, a texture) safely. A student may name
// anything as an input: a folder, a FIFO that never delivers, /dev/zero that never ends, a
// symlink that points at itself, a sparse file of 2 GB. Each must give a message that says
// what the path names, at once, rather than a hang or an exhausted machine. So a file is
// accepted only if it is a regular file no larger than the limit the caller gives, and the
// check is made on the opened file itself (fstat), so a path swapped after the check cannot
// slip through.
#include <cstdint>
#include <string>

namespace raystep {

class InputFile {
 public:
  // Opens `path` for reading. `what` names the kind of input for messages ("a scene file").
  // Throws InputError(path, "", what, ...) with what the path names instead: "no such file",
  // "a symlink loop", "no permission", "a directory", "a FIFO", "a character device", ..., or
  // a file larger than `max_bytes`.
  InputFile(const std::string& path, const std::string& what, int64_t max_bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }
  int fd() const { return fd_; }
  int64_t size() const { return size_; }

  // A path that names this very opened file, not whatever `path` names by now, for libraries
  // that insist on opening a file by name themselves ("/dev/fd/N").
  std::string fd_path() const;

  // The first `n` bytes (fewer if the file is shorter), without moving the file offset.
  std::string head(size_t n) const;
  // The whole file. Stops with an InputError if it has grown beyond the limit since it was
  // opened (a file being written as we read).
  std::string read_all() const;

 private:
  std::string path_, what_;
  int64_t max_bytes_ = 0, size_ = 0;
  int fd_ = -1;
};

// The words for a byte count in messages: "1 GiB (1073741824 bytes)" style, exact.
std::string byte_count_words(int64_t bytes);

}  // namespace raystep
