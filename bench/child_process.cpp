#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace raystep::bench {

namespace fs = std::filesystem;

namespace {
// raystep-bench-spawn, beside this program (bench/spawn_measured.cpp).
std::string spawner() {
  return (fs::read_symlink("/proc/self/exe").parent_path() / "raystep-bench-spawn").string();
}
}  // namespace

ChildRun run_child(const std::vector<std::string>& argv, const std::string& cwd,
                   const std::string& log) {
  ChildRun r;
  const std::string report = log + ".cost";
  std::vector<std::string> full = {spawner(), report};
  full.insert(full.end(), argv.begin(), argv.end());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  // The child changes folder itself (glibc's addchdir_np), so ours never changes.
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<char*> args;
  for (const auto& a : full) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  fs::remove(report);
  pid_t pid;
  const int err = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    r.output = "could not start " + full[0];
    return r;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream cost(report);
  long max_rss_kb = 0;
  if (!(cost >> r.exit_code >> r.wall_s >> r.cpu_s >> max_rss_kb)) r.exit_code = -1;
  r.max_rss_mb = max_rss_kb / 1024.0;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  if (r.exit_code == 127) r.output += "\n(could not run " + argv[0] + ")";
  return r;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace raystep::bench
