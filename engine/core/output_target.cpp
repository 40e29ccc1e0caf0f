#include "core/output_target.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/temp_file.hpp"

namespace raystep {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// What lstat found, as a message says it; "" for a regular file.
std::string special_kind(const struct stat& st, const std::string& path) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const fs::path target = fs::read_symlink(path, ec);
    return "a symbolic link" + (ec ? std::string() : " to " + quoted(target.string()));
  }
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISFIFO(st.st_mode)) return "a named pipe";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "a special file";
}

// The same file: by device and inode when both exist (hard links, symlinks, `a/../b` all
// agree), else by their paths made absolute and free of `.`, `..` and symlinked folders.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

}  // namespace

void check_output_target(const std::string& option, const std::string& path,
                         const std::vector<RunFile>& other_files) {
  auto refuse = [&](const std::string& expected, const std::string& found) {
    throw InputError("command line", option, expected, found);
  };
  if (path.empty()) refuse("a file name", "nothing");

  // The folder first: without it, nothing else can be asked.
  const fs::path folder =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    refuse("a file in an existing folder",
           (errno == ENOENT ? "no such folder " : std::string(std::strerror(errno)) + ": ") +
               quoted(folder.string()));
  }
  if (!S_ISDIR(st.st_mode))
    refuse("a file in a folder", quoted(folder.string()) + ", which is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    refuse("a folder this user may write in",
           quoted(folder.string()) + ": " + std::strerror(errno));
  }

  // The name itself, and the temporary one beside it (TempFile), must fit the file system.
  const std::string temp_name = fs::path(temp_file_path(path)).filename().string();
  long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = NAME_MAX;
  if (static_cast<long>(temp_name.size()) > name_max) {
    refuse("a file name short enough for its temporary file .NAME.partial-XXXXXX.EXT (at most " +
               std::to_string(name_max) + " characters)",
           "a temporary name of " + std::to_string(temp_name.size()) + " characters");
  }
  if (temp_file_path(path).size() >= PATH_MAX) {
    refuse("a path shorter than " + std::to_string(PATH_MAX) + " characters",
           std::to_string(path.size()) + " characters");
  }

  // What is there now: only a regular file may be replaced. rename(2) would replace a symlink
  // or a device node by a regular file, not write through it.
  if (::lstat(path.c_str(), &st) == 0) {
    const std::string kind = special_kind(st, path);
    if (!kind.empty()) refuse("a regular file or a new name", kind);
  }

  for (const auto& other : other_files) {
    if (same_file(path, other.path)) {
      refuse("a file that is not one of the run's inputs or other outputs",
             other.role + " " + quoted(other.path));
    }
  }
}

}  // namespace raystep
