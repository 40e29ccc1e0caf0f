#include "scene/sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace {

// ---- The child's side: one byte of kind ('M' mesh, 'E' error), then the fields, in order.
// The mesh is written straight from its arrays: a copy of it in a message would double the
// child's memory at the largest meshes. An array goes as its count, then its elements.

void write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t done = ::write(fd, p, n);
    if (done < 0 && errno == EINTR) continue;
    if (done <= 0) return;  // the parent has gone: nobody to tell
    p += done;
    n -= static_cast<size_t>(done);
  }
}
template <class T>
void write_value(int fd, const T& v) {
  write_all(fd, &v, sizeof v);
}
void write_string(int fd, const std::string& s) {
  write_value(fd, uint64_t(s.size()));
  write_all(fd, s.data(), s.size());
}

template <class T>
void write_array(int fd, const std::vector<T>& v) {
  write_value(fd, uint64_t(v.size()));
  write_all(fd, v.data(), v.size() * sizeof(T));
}

void send(int fd, const MeshMaterial& mm) {
  const Material& m = mm.material;
  write_string(fd, m.name);
  for (const double x : {m.color.r, m.color.g, m.color.b, m.ka, m.kd, m.ks, m.kr, m.kt, m.phong})
    write_value(fd, x);
  write_value(fd, uint8_t(m.smooth));
  write_string(fd, mm.texture);
  write_value(fd, int32_t(mm.embedded_texture));
  write_value(fd, uint8_t(mm.refraction_index.has_value()));
  write_value(fd, mm.refraction_index.value_or(0.0));
}

void send(int fd, const ImportedMesh& imported) {
  const Mesh& m = imported.mesh;
  write_value(fd, 'M');
  write_array(fd, m.vertices);
  write_array(fd, m.vertex_colors);
  write_array(fd, m.triangles);
  write_array(fd, m.triangle_material);
  write_value(fd, uint8_t(m.has_normals));
  write_value(fd, uint64_t(imported.materials.size()));
  for (const auto& mm : imported.materials) send(fd, mm);
  write_value(fd, uint64_t(imported.textures.size()));
  for (const auto& t : imported.textures) {
    write_string(fd, t.format_hint);
    write_array(fd, t.bytes);
  }
  write_value(fd, uint64_t(imported.unmapped.size()));
  for (const auto& note : imported.unmapped) write_string(fd, note);
}

void send(int fd, const InputError& e) {
  write_value(fd, 'E');
  write_string(fd, e.place());
  write_string(fd, e.expected());
  write_string(fd, e.found());
}

// The child's address space may grow by `budget` beyond what it inherited. RLIMIT_AS counts
// address space, and the parent's (shared, copy-on-write) is in it, so that is added first.
void limit_memory(int64_t budget) {
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) +
                       static_cast<rlim_t>(budget);
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_AS, &r);
}

std::string memory_words(int64_t budget) {
  return "its memory limit of " + byte_count_words(budget) + " (scene/sandbox.hpp)";
}

// Quiet (importers print their own complaints) and limited.
void quiet_and_limited(int64_t memory_bytes) {
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) {
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
  }
  limit_memory(memory_bytes);
}

}  // namespace

[[noreturn]] void answer_as_child(int fd, const std::string& path,
                                  const std::function<ImportedMesh()>& import,
                                  int64_t memory_bytes) {
  // Gone at the end without running the parent's exit handlers.
  quiet_and_limited(memory_bytes);
  try {
    send(fd, import());
  } catch (const InputError& e) {
    send(fd, e);
  } catch (const std::bad_alloc&) {
    send(fd,
         InputError(path, "", "a mesh the importer can load within " + memory_words(memory_bytes),
                    "more memory than that"));
  } catch (const std::exception& e) {
    send(fd, InputError(path, "", "a mesh the importer can read", e.what()));
  }
  ::close(fd);
  ::_exit(0);
}

namespace {

// ---- The parent's side ------------------------------------------------------------------

enum class Stop { timed_out, interrupted };

// Reads exactly what the child sends, waiting at most until the deadline, and looking at the
// interrupt flag at least every 100 ms (a Ctrl-C also cuts poll short).
struct PipeReader {
  int fd;
  std::chrono::steady_clock::time_point deadline;

  // False when the child closed the pipe first. Throws Stop.
  bool read(void* data, size_t n) {
    char* p = static_cast<char*>(data);
    while (n > 0) {
      if (interrupt_requested()) throw Stop::interrupted;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) throw Stop::timed_out;
      pollfd pfd{fd, POLLIN, 0};
      const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<int64_t>(left, 100)));
      if (ready <= 0) continue;  // a signal or no data yet: look at the flag and the clock again
      const ssize_t got = ::read(fd, p, n);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;
      p += got;
      n -= static_cast<size_t>(got);
    }
    return true;
  }
  template <class T>
  bool read(T& v) {
    return read(&v, sizeof v);
  }
  bool read(std::string& s) {
    uint64_t n = 0;
    if (!read(n) || n > (1u << 16)) return false;  // no message field is that long
    s.resize(n);
    return read(s.data(), n);
  }
};

// The child's answer: a mesh, or the parts of its InputError; nothing if it stopped short.
struct Answer {
  std::optional<ImportedMesh> mesh;
  std::optional<InputError> error;
};

// Counts beyond these cannot come from a sound child (mesh_import.cpp refuses more materials;
// its notes are one per kind, a few dozen): they are not allocated.
constexpr uint64_t kMaxMaterials = kMaxFileMaterials;
constexpr uint64_t kMaxNotes = 1000;
constexpr uint64_t kMaxEmbeddedTextureBytes = uint64_t(limits::kMaxTextureBytes) + (64u << 20);

// An array of at most `max` elements; false when the child sent more, or stopped short.
template <class T>
bool read_array(PipeReader& pipe, std::vector<T>& v, uint64_t max) {
  uint64_t n = 0;
  if (!pipe.read(n) || n > max) return false;
  v.resize(n);
  return pipe.read(v.data(), n * sizeof(T));
}

bool read_material(PipeReader& pipe, MeshMaterial& mm) {
  Material& m = mm.material;
  uint8_t smooth = 0, has_index = 0;
  int32_t embedded = -1;
  double index = 0.0;
  const bool whole = pipe.read(m.name) && pipe.read(m.color.r) && pipe.read(m.color.g) &&
                     pipe.read(m.color.b) && pipe.read(m.ka) && pipe.read(m.kd) &&
                     pipe.read(m.ks) && pipe.read(m.kr) && pipe.read(m.kt) && pipe.read(m.phong) &&
                     pipe.read(smooth) && pipe.read(mm.texture) && pipe.read(embedded) &&
                     pipe.read(has_index) && pipe.read(index);
  m.smooth = smooth != 0;
  mm.embedded_texture = embedded;
  if (has_index) mm.refraction_index = index;
  return whole;
}

// The surfaces' part of the answer, after the geometry; false when it is not sound.
bool read_surfaces(PipeReader& pipe, ImportedMesh& imported) {
  uint64_t count = 0;
  if (!pipe.read(count) || count > kMaxMaterials) return false;
  imported.materials.resize(count);
  for (auto& mm : imported.materials) {
    if (!read_material(pipe, mm)) return false;
  }
  if (!pipe.read(count) || count > imported.materials.size()) return false;
  imported.textures.resize(count);
  for (auto& t : imported.textures) {
    if (!pipe.read(t.format_hint) || !read_array(pipe, t.bytes, kMaxEmbeddedTextureBytes))
      return false;
  }
  if (!pipe.read(count) || count > kMaxNotes) return false;
  imported.unmapped.resize(count);
  for (auto& note : imported.unmapped) {
    if (!pipe.read(note)) return false;
  }
  // Every index within its array.
  for (const uint32_t m : imported.mesh.triangle_material) {
    if (m >= imported.materials.size()) return false;
  }
  for (const auto& mm : imported.materials) {
    if (mm.embedded_texture < -1 || mm.embedded_texture >= int64_t(imported.textures.size()))
      return false;
  }
  return true;
}

Answer receive(PipeReader& pipe, const std::string& path) {
  Answer a;
  char kind = 0;
  if (!pipe.read(kind)) return a;
  if (kind == 'E') {
    std::string place, expected, found;
    if (pipe.read(place) && pipe.read(expected) && pipe.read(found))
      a.error.emplace(path, place, expected, found);
    return a;
  }
  // Counts beyond the limits cannot come from a sound child: they are not allocated.
  const auto max_triangles = static_cast<uint64_t>(limits::kMaxTriangles);
  ImportedMesh imported;
  Mesh& m = imported.mesh;
  uint8_t normals = 0;
  if (kind != 'M' || !read_array(pipe, m.vertices, 3 * max_triangles) ||
      !read_array(pipe, m.vertex_colors, m.vertices.size()) ||
      !read_array(pipe, m.triangles, max_triangles) ||
      !read_array(pipe, m.triangle_material, m.triangles.size()) || !pipe.read(normals))
    return a;
  // Colours and materials are none or one per vertex and triangle.
  if (!m.vertex_colors.empty() && m.vertex_colors.size() != m.vertices.size()) return a;
  if (!m.triangle_material.empty() && m.triangle_material.size() != m.triangles.size()) return a;
  m.has_normals = normals != 0;
  if (!read_surfaces(pipe, imported)) return a;
  a.mesh = std::move(imported);
  return a;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Forks a child that runs `child` (which never returns) with the writing end of a pipe, and
// reads its answer. Without a pipe or a child, `unprotected` is run here instead.
ImportedMesh run_child_process(const std::string& path, const std::function<void(int fd)>& child,
                               const std::function<ImportedMesh()>& unprotected,
                               int timeout_seconds, int64_t memory_bytes) {
  int fds[2];
  if (::pipe(fds) != 0) return unprotected();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return unprotected();
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);

  PipeReader pipe{fds[0], std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds)};
  const std::string expected = "a mesh the importer can read";
  Answer answer;
  try {
    answer = receive(pipe, path);
  } catch (...) {
    // Out of time, Ctrl-C, or out of memory here: the child is stopped before we go.
    ::close(fds[0]);
    ::kill(pid, SIGKILL);
    wait_for(pid);
    try {
      throw;
    } catch (Stop stop) {
      if (stop == Stop::interrupted) throw InputError(path, "", expected, "interrupted");
      throw InputError(
          path, "", expected,
          "the importer did not finish within " + std::to_string(timeout_seconds) + " s");
    }
  }
  ::close(fds[0]);
  const int status = wait_for(pid);
  if (WIFSIGNALED(status)) {
    // A C library that finds no memory often dies of it rather than saying so.
    throw InputError(path, "", expected,
                     std::string("the importer crashed on it (") + strsignal(WTERMSIG(status)) +
                         "; " + memory_words(memory_bytes) + " may have been reached)");
  }
  if (answer.error) throw *answer.error;
  if (answer.mesh) return std::move(*answer.mesh);
  throw InputError(path, "", expected, "the importer stopped without an answer");
}

}  // namespace

ImportedMesh run_sandboxed(const std::string& path, const std::function<ImportedMesh()>& import,
                           int timeout_seconds, int64_t memory_bytes) {
  return run_child_process(
      path, [&](int fd) { answer_as_child(fd, path, import, memory_bytes); }, import,
      timeout_seconds, memory_bytes);
}

ImportedMesh run_program_sandboxed(const std::string& path, const std::string& program,
                                   const std::vector<std::string>& arguments, int timeout_seconds,
                                   int64_t memory_bytes) {
  // Everything the child needs is made before the fork: between fork and exec a child of a
  // process with threads should do as little as it can.
  std::vector<std::string> words = {program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  words.push_back("");  // the pipe's number, known in the child
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string cannot_start = "the importer could not be started as " + program +
                                   " (raystep-mesh-import, installed beside raystep)";
  auto child = [&](int fd) {
    words.back() = std::to_string(fd);
    argv[argv.size() - 2] = words.back().data();
    quiet_and_limited(memory_bytes);
    if (program.find('/') != std::string::npos)
      ::execv(program.c_str(), argv.data());
    else
      ::execvp(program.c_str(), argv.data());
    send(fd, InputError(path, "", "a mesh the importer can read",
                        cannot_start + ": " + std::strerror(errno)));
  };
  auto unprotected = [&]() -> ImportedMesh {
    throw InputError(path, "", "a mesh the importer can read",
                     cannot_start + ": no process could be made for it");
  };
  return run_child_process(path, child, unprotected, timeout_seconds, memory_bytes);
}

}  // namespace raystep
