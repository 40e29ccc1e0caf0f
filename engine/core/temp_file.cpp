#include "core/temp_file.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>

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
}  // namespace

TempFile::TempFile(const std::string& final_path) : final_(final_path) {
  const fs::path p(final_path);
  const std::string name = "." + p.stem().string() + ".partial-" + std::to_string(::getpid()) +
                           p.extension().string();
  temp_ = (p.parent_path() / name).string();
  register_path(temp_.c_str());
}

TempFile::~TempFile() {
  unregister_path(temp_.c_str());
  if (!committed_) std::remove(temp_.c_str());
}

void TempFile::commit() {
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) {
    std::remove(temp_.c_str());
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
