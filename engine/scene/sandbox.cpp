#include "scene/sandbox.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace raystep {

namespace {

// The message format: one byte of kind ('M' mesh, 'E' error), then the fields, in order.
void put(std::string& out, const void* data, size_t n) { out.append(static_cast<const char*>(data), n); }
template <class T>
void put(std::string& out, const T& v) { put(out, &v, sizeof v); }
void put_string(std::string& out, const std::string& s) {
  put(out, uint64_t(s.size()));
  put(out, s.data(), s.size());
}

struct Reader {
  const std::string& in;
  size_t at = 0;
  bool ok = true;
  void get(void* data, size_t n) {
    if (at + n > in.size()) {
      ok = false;
      return;
    }
    std::memcpy(data, in.data() + at, n);
    at += n;
  }
  template <class T>
  T get() {
    T v{};
    get(&v, sizeof v);
    return v;
  }
  std::string get_string() {
    const auto n = get<uint64_t>();
    if (!ok || n > in.size() - at) {
      ok = false;
      return {};
    }
    std::string s = in.substr(at, n);
    at += n;
    return s;
  }
};

std::string encode(const Mesh& m) {
  std::string out = "M";
  put(out, uint64_t(m.vertices.size()));
  put(out, m.vertices.data(), m.vertices.size() * sizeof(Vertex));
  put(out, uint64_t(m.triangles.size()));
  put(out, m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
  put(out, uint8_t(m.has_normals));
  return out;
}

std::string encode(const InputError& e) {
  std::string out = "E";
  put_string(out, e.place());
  put_string(out, e.expected());
  put_string(out, e.found());
  return out;
}

void write_all(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

}  // namespace

Mesh run_sandboxed(const std::string& path, const std::function<Mesh()>& import, int timeout_seconds) {
  int fds[2];
  if (::pipe(fds) != 0) return import();  // no pipe: import here, unprotected
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return import();
  }
  if (pid == 0) {
    // The child: quiet (importers print their own complaints), import, report, leave at once
    // without running the parent's exit handlers.
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    std::string message;
    try {
      message = encode(import());
    } catch (const InputError& e) {
      message = encode(e);
    } catch (const std::exception& e) {
      message = encode(InputError(path, "", "a mesh the importer can read", e.what()));
    }
    write_all(fds[1], message);
    ::close(fds[1]);
    ::_exit(0);
  }

  ::close(fds[1]);
  std::string data;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
  bool timed_out = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end
    data.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    throw InputError(path, "", "a mesh the importer can read",
                     "the importer did not finish within " + std::to_string(timeout_seconds) + " s");
  }
  if (WIFSIGNALED(status)) {
    throw InputError(path, "", "a mesh the importer can read",
                     std::string("the importer crashed on it (") + strsignal(WTERMSIG(status)) + ")");
  }

  Reader r{data};
  const char kind = r.get<char>();
  if (r.ok && kind == 'E') {
    std::string place = r.get_string(), expected = r.get_string(), found = r.get_string();
    if (r.ok) throw InputError(path, place, expected, found);
  }
  if (r.ok && kind == 'M') {
    Mesh m;
    const auto nv = r.get<uint64_t>();
    if (r.ok && nv <= (data.size() - r.at) / sizeof(Vertex)) {
      m.vertices.resize(nv);
      r.get(m.vertices.data(), nv * sizeof(Vertex));
      const auto nt = r.get<uint64_t>();
      if (r.ok && nt <= (data.size() - r.at) / sizeof(m.triangles[0])) {
        m.triangles.resize(nt);
        r.get(m.triangles.data(), nt * sizeof(m.triangles[0]));
        m.has_normals = r.get<uint8_t>() != 0;
        if (r.ok) return m;
      }
    }
  }
  throw InputError(path, "", "a mesh the importer can read", "the importer stopped without an answer");
}

}  // namespace raystep
