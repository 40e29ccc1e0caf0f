#include "scene/mesh_file_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

std::string_view trim_left(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

// Splits off the next word (up to a space, a tab or a carriage return).
std::string_view next_word(std::string_view& s) {
  s = trim_left(s);
  size_t n = 0;
  while (n < s.size() && s[n] != ' ' && s[n] != '\t' && s[n] != '\r') ++n;
  const std::string_view word = s.substr(0, n);
  s.remove_prefix(n);
  return word;
}

std::string line_place(int64_t line) { return "line " + std::to_string(line); }

void check_interrupt(const InputFile& file) {
  if (interrupt_requested())
    throw InputError(file.path(), "", "the mesh file to be read", "interrupted");
}

// Calls on_line(text, number) for every line of the file, read 1 MiB at a time, so that a
// file of gigabytes is scanned in little memory. Ctrl-C stops it between chunks. No text
// mesh format has lines of megabytes: a file without a line break in 16 MiB is not one.
template <class OnLine>
void for_each_line(const InputFile& file, OnLine&& on_line) {
  constexpr size_t kMaxLine = size_t{16} << 20;
  std::string buffer;
  std::string chunk(size_t{1} << 20, '\0');
  int64_t offset = 0, number = 0;
  for (;;) {
    check_interrupt(file);
    const ssize_t got = ::pread(file.fd(), chunk.data(), chunk.size(), static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    offset += got;
    const size_t searched = buffer.size();  // what is left over holds no line break
    buffer.append(chunk.data(), static_cast<size_t>(got));
    size_t start = 0;
    for (size_t end = searched; (end = buffer.find('\n', end)) != std::string::npos;
         start = ++end) {
      on_line(std::string_view(buffer).substr(start, end - start), ++number);
    }
    buffer.erase(0, start);
    if (buffer.size() > kMaxLine) {
      throw InputError(file.path(), line_place(number + 1), "a text line of at most 16 MiB",
                       "no line break in " + byte_count_words(static_cast<int64_t>(buffer.size())));
    }
  }
  if (!buffer.empty()) on_line(std::string_view(buffer), ++number);
}

[[noreturn]] void too_many(const InputFile& file, const std::string& place, const std::string& what,
                           int64_t limit, const std::string& found) {
  throw InputError(file.path(), place, "a mesh of at most " + std::to_string(limit) + " " + what,
                   found);
}

// Three corners at most per triangle: any more vertices than that cannot all be used.
int64_t max_vertices(int64_t max_triangles) { return 3 * max_triangles; }

// ---- OBJ: every line is scanned, the numbers checked and the triangles counted ------------

// Checks the first `count` numbers after the keyword: finite, and within +-limit.
void check_obj_numbers(const InputFile& file, std::string_view rest, int count, double limit,
                       const char* what, int64_t line) {
  for (int i = 0; i < count; ++i) {
    const std::string_view word = next_word(rest);
    if (word.empty()) return;  // too few numbers: the importer's own message says so
    double value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    const bool parsed = end == word.data() + word.size();
    if (!parsed && error != std::errc::result_out_of_range) return;  // not a number: ditto
    if (error == std::errc::result_out_of_range || !std::isfinite(value) ||
        std::abs(value) > limit) {
      std::ostringstream range;
      range << limit;
      throw InputError(file.path(), line_place(line),
                       std::string(what) + " that is finite and within +-" + range.str(),
                       std::string(word.substr(0, 40)));
    }
  }
}

void check_obj(const InputFile& file, int64_t max_triangles) {
  int64_t triangles = 0, positions = 0;
  for_each_line(file, [&](std::string_view text, int64_t line) {
    std::string_view rest = trim_left(text);
    const std::string_view key = next_word(rest);
    if (key == "v") {
      check_obj_numbers(file, rest, 3, limits::kMaxCoordinate, "a coordinate", line);
      if (++positions > max_vertices(max_triangles)) {
        too_many(file, line_place(line), "vertices", max_vertices(max_triangles),
                 "more by this line");
      }
    } else if (key == "vn") {
      check_obj_numbers(file, rest, 3, limits::kMaxCoordinate, "a normal component", line);
    } else if (key == "vt") {
      check_obj_numbers(file, rest, 2, limits::kMaxTextureCoordinate, "a texture coordinate", line);
    } else if (key == "f") {
      // A polygon of n corners becomes n - 2 triangles.
      int corners = 0;
      for (std::string_view w = next_word(rest); !w.empty() && w.front() != '#';
           w = next_word(rest))
        ++corners;
      triangles += std::max(corners - 2, 0);
      if (triangles > max_triangles) {
        too_many(file, line_place(line), "triangles", max_triangles, "more by this line");
      }
    }
  });
}

// ---- PLY, OFF, STL: the counts their headers announce -----------------------------------

// Each vertex and face takes at least a byte, so counts a file of this size cannot hold are
// a lie, and are refused before an importer reserves memory for them.
void check_counts(const InputFile& file, const std::string& place, int64_t vertices, int64_t faces,
                  int64_t max_triangles) {
  const std::string found =
      std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces";
  if (faces > max_triangles) too_many(file, place, "triangles", max_triangles, found);
  if (vertices > max_vertices(max_triangles)) {
    too_many(file, place, "vertices", max_vertices(max_triangles), found);
  }
  if (vertices < 0 || faces < 0 || vertices + faces > file.size()) {
    throw InputError(file.path(), place,
                     "counts a file of " + byte_count_words(file.size()) + " can hold", found);
  }
}

int64_t parse_count(std::string_view word) {
  int64_t n = -1;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), n);
  return error == std::errc() && end == word.data() + word.size() ? n : -1;
}

void check_ply(const InputFile& file, int64_t max_triangles) {
  // assimp's PLY reader never returns on a header cut off before "end_header" (found by
  // tests/bad-inputs): that is checked here too.
  const std::string head = file.head(64 * 1024);
  const auto end = head.find("end_header");
  if (end == std::string::npos) {
    throw InputError(file.path(), "the header", "a PLY header that ends with \"end_header\"",
                     "none in the first " + std::to_string(head.size()) + " bytes");
  }
  int64_t vertices = 0, faces = 0;
  std::istringstream lines(head.substr(0, end));
  for (std::string line; std::getline(lines, line);) {
    std::string_view rest(line);
    if (next_word(rest) != "element") continue;
    const std::string_view name = next_word(rest);
    const int64_t count = parse_count(next_word(rest));
    if (count < 0) {
      throw InputError(file.path(), "the header",
                       "a count after \"element " + std::string(name) + "\"", line.substr(0, 60));
    }
    if (name == "vertex") vertices = count;
    if (name == "face") faces = count;
  }
  check_counts(file, "the header", vertices, faces, max_triangles);
}

// The body of a text OFF file, line by line after its counts (at line `counts_line`): each
// vertex three finite numbers (more may follow: a colour, a normal), each face its corner count
// and that many indices of vertices, and as many of each as the counts say. assimp's OFF reader
// trusts the file and fails an assertion when a line is not so (found by the mesh-import
// fuzzer: a vertex "1 0 .3ds1", a count cut by a NUL byte), so raystep reads it first.
void check_off_body(const InputFile& file, int64_t counts_line, int64_t vertices, int64_t faces) {
  int64_t vertices_seen = 0, faces_seen = 0;
  auto number = [](std::string_view word, double& x) {
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), x);
    return error == std::errc() && end == word.data() + word.size() && std::isfinite(x);
  };
  for_each_line(file, [&](std::string_view text, int64_t line) {
    if (line <= counts_line) return;
    std::string_view rest = trim_left(text);
    if (rest.empty() || rest.front() == '#' || rest.front() == '\r') return;
    if (vertices_seen < vertices) {
      for (int k = 0; k < 3; ++k) {
        double x = 0.0;
        const std::string_view word = next_word(rest);
        if (!number(word, x)) {
          throw InputError(file.path(), line_place(line), "a vertex: three finite numbers x y z",
                           "\"" + excerpt(std::string(text)) + "\"");
        }
      }
      ++vertices_seen;
    } else if (faces_seen < faces) {
      const int64_t corners = parse_count(next_word(rest));
      if (corners < 1 || corners > vertices) {
        throw InputError(file.path(), line_place(line),
                         "a face: its number of corners (1 to " + std::to_string(vertices) +
                             "), then their vertex indices",
                         "\"" + excerpt(std::string(text)) + "\"");
      }
      for (int64_t k = 0; k < corners; ++k) {
        const int64_t index = parse_count(next_word(rest));
        if (index < 0 || index >= vertices) {
          throw InputError(file.path(), line_place(line),
                           "vertex indices from 0 to " + std::to_string(vertices - 1),
                           "\"" + excerpt(std::string(text)) + "\"");
        }
      }
      ++faces_seen;
    }
  });
  if (vertices_seen < vertices || faces_seen < faces) {
    throw InputError(file.path(), "the header",
                     "as many vertex and face lines as the counts say (" +
                         std::to_string(vertices) + " and " + std::to_string(faces) + ")",
                     std::to_string(vertices_seen) + " and " + std::to_string(faces_seen));
  }
}

void check_off(const InputFile& file, int64_t max_triangles) {
  // "OFF" (or COFF, NOFF, STOFF, ...), then "vertices faces edges", on the same line or on the
  // first line after it that is neither empty nor a comment. The importer also takes a file
  // without the keyword, whose first such line is the counts (found by the mesh-import fuzzer:
  // "\n3 5\n5 \n" made assimp abort), so that is read too.
  std::istringstream lines(file.head(64 * 1024));
  bool keyword = false;
  int64_t line_number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_number;
    std::string_view rest(line);
    if (!keyword) {
      const std::string_view blank = trim_left(rest);
      if (blank.empty() || blank.front() == '#' || blank.front() == '\r') continue;
      std::string_view after = rest;
      const std::string_view first = next_word(after);
      const bool has_keyword = first.size() >= 3 && first.substr(first.size() - 3) == "OFF";
      if (!has_keyword && parse_count(first) < 0) return;  // not OFF text
      if (has_keyword) rest = after;
      keyword = true;
    }
    rest = trim_left(rest);
    if (rest.empty() || rest.front() == '#' || rest.front() == '\r') continue;
    const int64_t vertices = parse_count(next_word(rest)), faces = parse_count(next_word(rest));
    if (rest.rfind("BINARY", 0) == 0) return;  // "OFF BINARY": the importer's own reader
    if (vertices < 0 || faces < 0) {
      throw InputError(file.path(), line_place(line_number),
                       "the counts \"vertices faces edges\" as whole numbers",
                       "\"" + excerpt(line) + "\"");
    }
    check_counts(file, "the header", vertices, faces, max_triangles);
    // Text needs at least 6 bytes a vertex ("0 0 0 ") and 2 a face ("0 "): assimp's OFF
    // reader trusts the counts and fails an assertion when the faces are not there.
    if (6 * vertices + 2 * faces > file.size()) {
      throw InputError(
          file.path(), "the header",
          "counts a file of " + byte_count_words(file.size()) + " can hold",
          std::to_string(vertices) + " vertices and " + std::to_string(faces) + " faces");
    }
    check_off_body(file, line_number, vertices, faces);
    return;
  }
}

void check_stl(const InputFile& file, int64_t max_triangles) {
  // Binary: an 80-byte header, a 32-bit count, and 50 bytes per triangle; a file whose size
  // fits its count is binary even if its header starts with "solid" (many do).
  const std::string head = file.head(84);
  if (head.size() == 84) {
    uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, 4);  // little-endian, as are the machines we run on
    if (file.size() == 84 + 50 * int64_t{count}) {
      if (count > max_triangles) {
        too_many(file, "the header", "triangles", max_triangles,
                 std::to_string(count) + " triangles");
      }
      return;
    }
  }
  if (head.rfind("solid", 0) != 0) return;
  int64_t facets = 0;
  for_each_line(file, [&](std::string_view text, int64_t line) {
    std::string_view rest = text;
    if (next_word(rest) == "facet" && ++facets > max_triangles) {
      too_many(file, line_place(line), "triangles", max_triangles, "more by this line");
    }
  });
}

}  // namespace

void check_mesh_file(const InputFile& file, int64_t max_triangles) {
  // The importer is chosen by the extension, so the check is too; and every PLY, whatever its
  // name, for the header that would hang the importer.
  const std::string ext = lower_extension(file.path());
  if (ext == ".ply" || file.head(3) == "ply")
    check_ply(file, max_triangles);
  else if (ext == ".obj")
    check_obj(file, max_triangles);
  else if (ext == ".off")
    check_off(file, max_triangles);
  else if (ext == ".stl")
    check_stl(file, max_triangles);
}

}  // namespace raystep
