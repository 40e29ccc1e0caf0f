// raystep-bench-spawn REPORT PROGRAM [ARGS...]: runs PROGRAM and writes what it cost to the file
// REPORT, one line: "exit WALL_S CPU_S MAX_RSS_KB" (bench/child_process.hpp).
//
// Why a program of its own: the kernel counts in a child's peak resident set the memory of the
// process it was started from, up to the moment it runs the new program (exec keeps the larger
// of the two). raystep-bench holds scenes and ray sets of hundreds of megabytes, so a child
// spawned straight from it would be charged for them. This program holds almost nothing, so
// the figure is the child's own (plus at most this program's few megabytes).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: raystep-bench-spawn REPORT PROGRAM [ARGS...]\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    execvp(argv[2], argv + 2);
    _exit(127);  // could not run it: the exit code says so, as a shell's does
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) < 0) return 127;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec +
                     usage.ru_stime.tv_usec * 1e-6;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  FILE* report = std::fopen(argv[1], "w");
  if (!report) return 127;
  std::fprintf(report, "%d %.6f %.6f %ld\n", code, wall, cpu, usage.ru_maxrss);
  return std::fclose(report) == 0 ? 0 : 127;
}
