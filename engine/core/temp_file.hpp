#pragma once
// A file that only appears under its final name when complete. Output is written to a hidden
// temporary file in the same folder (same file system, so the rename is atomic); commit()
// renames it over the final name, and the destructor removes it if commit() never happened.
// A run stopped by a signal removes every uncommitted one: see remove_all_uncommitted().
//
// The temporary name is `.NAME.partial-XXXXXX.EXT`, XXXXXX six random letters and digits, and
// the constructor creates the file itself, exclusively and without following a symlink
// (O_CREAT | O_EXCL | O_NOFOLLOW): a name made from the process id could be guessed, and a link
// planted under it would make the writer overwrite the link's target. The writers then open
// that file by name, as OpenImageIO needs; the file is ours, so in a sticky folder such as /tmp
// nobody else can swap it.
//
// SIGKILL leaves the temporary file behind, since nothing runs. So that it is not left for
// ever, the TempFile holds an flock(2) on its file while it lives (the kernel drops it when the
// process dies, however it dies), and a later TempFile of the same output removes the files of
// its own pattern that nobody holds. A lock, rather than "the process id in the name is gone",
// because process ids are reused and are not unique across containers sharing a folder.
#include <string>

namespace raystep {

class TempFile {
 public:
  // Throws InputError naming final_path when the temporary file cannot be created.
  explicit TempFile(const std::string& final_path);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // The temporary path; it keeps the final extension, since image writers choose by it.
  const std::string& path() const { return temp_; }
  void commit();

 private:
  std::string final_, temp_;
  int fd_ = -1;  // open only to hold the lock that says "in use"
  bool committed_ = false;
};

// The temporary path TempFile uses for final_path with this six-letter suffix; the check made
// before rendering (core/output_target) asks it whether the name fits the file system.
std::string temp_file_path(const std::string& final_path, const std::string& suffix = "XXXXXX");

// Removes the temporary files of all live TempFiles. Only async-signal-safe calls (unlink),
// so a signal handler may call it before _exit.
void remove_all_uncommitted_temp_files();

}  // namespace raystep
