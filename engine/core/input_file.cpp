#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace raystep {

namespace {

// What a failed stat or open says about the path, in the words of our messages.
std::string errno_words(int error) {
  switch (error) {
    case ENOENT:
      return "no such file";
    case ENOTDIR:
      return "no such file (a part of the path is not a folder)";
    // Symlinks are followed (a link to a mesh is a fine way to share it), so ELOOP can only
    // mean that the links never reach a file: they go round in a circle, or nest too deep.
    case ELOOP:
      return "a symlink loop";
    case EACCES:
    case EPERM:
      return "no permission";
    case ENAMETOOLONG:
      return "a name too long for the system";
    default:
      return std::strerror(error);
  }
}

// Anything but a regular file could block forever (a FIFO with no writer), never end
// (/dev/zero), or be something else entirely (a folder).
std::string kind_words(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "something that is not a regular file";
}

}  // namespace

std::string byte_count_words(int64_t bytes) {
  constexpr int64_t kMiB = int64_t{1} << 20, kGiB = int64_t{1} << 30;
  if (bytes >= kGiB && bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

InputFile::InputFile(const std::string& path, const std::string& what, int64_t max_bytes)
    : path_(path), what_(what), max_bytes_(max_bytes) {
  // First by name, so that a FIFO or a device is never even opened (opening one can block,
  // or have effects of its own)...
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0) throw InputError(path, "", what, errno_words(errno));
  if (!S_ISREG(before.st_mode)) throw InputError(path, "", what, kind_words(before.st_mode));
  // ...then again on what was opened, because the name may have been pointed elsewhere in
  // between. O_NONBLOCK: should that be a FIFO, open must not wait for a writer.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) throw InputError(path, "", what, errno_words(errno));
  struct stat opened {};
  if (::fstat(fd_, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    const mode_t mode = opened.st_mode;
    ::close(fd_);
    throw InputError(path, "", what, kind_words(mode));
  }
  size_ = static_cast<int64_t>(opened.st_size);
  if (size_ > max_bytes) {
    ::close(fd_);
    throw InputError(path, "", what + " of at most " + byte_count_words(max_bytes),
                     "a file of " + byte_count_words(size_));
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string InputFile::fd_path() const { return "/dev/fd/" + std::to_string(fd_); }

std::string InputFile::head(size_t n) const {
  std::string out(n, '\0');
  size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, out.data() + done, n - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    done += static_cast<size_t>(got);
  }
  out.resize(done);
  return out;
}

std::string InputFile::read_all() const {
  // The size is known, so the text is read into place in one go; reading goes on to the end
  // of the file, though, in case it has grown since, and stops once that passes the limit.
  std::string out(static_cast<size_t>(size_), '\0');
  size_t done = 0;
  for (;;) {
    if (done == out.size()) out.resize(out.size() + (size_t{1} << 16));
    const ssize_t got =
        ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    done += static_cast<size_t>(got);
    if (static_cast<int64_t>(done) > max_bytes_) {
      throw InputError(path_, "", what_ + " of at most " + byte_count_words(max_bytes_),
                       "a file that grew beyond that while it was read");
    }
  }
  out.resize(done);
  return out;
}

}  // namespace raystep
