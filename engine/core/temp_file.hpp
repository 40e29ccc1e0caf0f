#pragma once
// A file that only appears under its final name when complete. Output is written to a hidden
// temporary file in the same folder (same file system, so the rename is atomic); commit()
// renames it over the final name, and the destructor removes it if commit() never happened.
// An interrupted run (SIGINT) removes every uncommitted one: see remove_all_uncommitted().
#include <string>

namespace raystep {

class TempFile {
 public:
  explicit TempFile(const std::string& final_path);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // The temporary path; it keeps the final extension, since image writers choose by it.
  const std::string& path() const { return temp_; }
  void commit();

 private:
  std::string final_, temp_;
  bool committed_ = false;
};

// Removes the temporary files of all live TempFiles. Only async-signal-safe calls (unlink),
// so a SIGINT handler may call it before _exit.
void remove_all_uncommitted_temp_files();

}  // namespace raystep
