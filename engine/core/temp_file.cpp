#include "core/temp_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>

#include "core/error.hpp"

namespace raystep {

namespace fs = std::filesystem;

namespace {
// A small fixed registry the signal handler can walk without allocating.
constexpr int kMaxLive = 16;
std::array<std::atomic<const char*>, kMaxLive> g_live{};

void register_path(const char* p) {
  for (auto& slot : g_live) {
    const char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, p)) return;
  }
}
void unregister_path(const char* p) {
  for (auto& slot : g_live) {
    const char* expected = p;
    if (slot.compare_exchange_strong(expected, nullptr)) return;
  }
}

constexpr char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
constexpr size_t kSuffixLength = 6;

std::string random_suffix() {
  static thread_local std::mt19937_64 generator{std::random_device{}()};
  std::uniform_int_distribution<size_t> pick(0, sizeof(kLetters) - 2);
  std::string s(kSuffixLength, ' ');
  for (auto& c : s) c = kLetters[pick(generator)];
  return s;
}

// A file younger than this may belong to a TempFile between creating it and locking it.
constexpr auto kMinimumAbandonedAge = std::chrono::seconds(10);

// `.NAME.partial-XXXXXX.EXT` of this output, XXXXXX letters and digits: nothing else is ours.
bool is_temp_name_of(const std::string& name, const std::string& final_path) {
  const std::string pattern = fs::path(temp_file_path(final_path)).filename().string();
  const size_t at = pattern.rfind("XXXXXX");
  if (name.size() != pattern.size() || name.compare(0, at, pattern, 0, at) != 0) return false;
  if (name.compare(at + kSuffixLength, std::string::npos, pattern, at + kSuffixLength) != 0)
    return false;
  for (size_t i = at; i < at + kSuffixLength; ++i) {
    if (!std::strchr(kLetters, name[i])) return false;
  }
  return true;
}

// The temporary files of this output left by runs that died (SIGKILL, a power cut): nobody
// holds their lock. Best effort: a folder that cannot be listed is simply not cleaned.
void remove_abandoned_temp_files(const std::string& final_path) {
  fs::path folder = fs::path(final_path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_temp_name_of(name, final_path)) continue;
    const std::string path = it->path().string();
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    const auto age = std::chrono::system_clock::now() -
                     std::chrono::system_clock::from_time_t(st.st_mtim.tv_sec);
    if (regular && age > kMinimumAbandonedAge && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      ::unlink(path.c_str());
    }
    ::close(fd);
  }
}
}  // namespace

std::string temp_file_path(const std::string& final_path, const std::string& suffix) {
  const fs::path p(final_path);
  const std::string name = "." + p.stem().string() + ".partial-" + suffix + p.extension().string();
  return (p.parent_path() / name).string();
}

TempFile::TempFile(const std::string& final_path) : final_(final_path) {
  remove_abandoned_temp_files(final_path);
  // Mode 0666 less the umask, as any new file: the final file keeps these permissions.
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temp_ = temp_file_path(final_path, random_suffix());
    fd_ = ::open(temp_.c_str(), kFlags, 0666);
    if (fd_ < 0 && errno != EEXIST) {
      throw InputError(final_path, "", "a file that can be created in its folder",
                       std::strerror(errno));
    }
  }
  if (fd_ < 0) throw InputError(final_path, "", "a temporary name not yet taken", "100 taken");
  // Held until the destructor: "in use", for remove_abandoned_temp_files of a later run.
  ::flock(fd_, LOCK_EX | LOCK_NB);
  register_path(temp_.c_str());
}

TempFile::~TempFile() {
  unregister_path(temp_.c_str());
  // Removed before the lock goes, so no other run can see it unlocked.
  if (!committed_) ::unlink(temp_.c_str());
  ::close(fd_);
}

void TempFile::commit() {
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) {
    ::unlink(temp_.c_str());
    throw InputError(final_, "", "a file that can be written", ec.message());
  }
  committed_ = true;
}

void remove_all_uncommitted_temp_files() {
  for (auto& slot : g_live) {
    if (const char* p = slot.load()) ::unlink(p);
  }
}

}  // namespace raystep
