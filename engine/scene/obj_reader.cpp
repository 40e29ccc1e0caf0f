#include "scene/obj_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"
#include "scene/mapped_file.hpp"

namespace raystep {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view next_word(std::string_view& s) {
  size_t i = 0;
  while (i < s.size() && blank(s[i])) ++i;
  size_t n = i;
  while (n < s.size() && !blank(s[n])) ++n;
  const std::string_view w = s.substr(i, n - i);
  s.remove_prefix(n);
  return w;
}

// The (v, vt, vn) a corner names, as numbers from 0; -1 for a part it leaves out.
struct Corner {
  int64_t v = -1, vt = -1, vn = -1;
};

// Joins corners that name the same (v, vt, vn): an open-addressing table of vertex numbers,
// the keys kept beside it, one per vertex, so the table itself is 4 bytes a slot.
class CornerTable {
 public:
  // The vertex of this corner, and whether it is new.
  std::pair<uint32_t, bool> find_or_add(const Corner& c) {
    if (2 * (keys_.size() + 1) > table_.size()) grow();
    const size_t mask = table_.size() - 1;
    for (size_t slot = hash(c) & mask;; slot = (slot + 1) & mask) {
      if (table_[slot] == kEmpty) {
        table_[slot] = static_cast<uint32_t>(keys_.size());
        keys_.push_back(c);
        return {table_[slot], true};
      }
      const Corner& k = keys_[table_[slot]];
      if (k.v == c.v && k.vt == c.vt && k.vn == c.vn) return {table_[slot], false};
    }
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX;
  static uint64_t hash(const Corner& c) {
    uint64_t h = uint64_t(c.v) * 0x9e3779b97f4a7c15ull;
    h ^= (uint64_t(c.vt) + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull;
    h ^= (uint64_t(c.vn) + 0x8cb92ba72f3d8dd7ull) * 0x94d049bb133111ebull;
    return h ^ (h >> 31);
  }
  void grow() {
    table_.assign(std::max<size_t>(64, 2 * table_.size()), kEmpty);
    const size_t mask = table_.size() - 1;
    for (uint32_t i = 0; i < keys_.size(); ++i) {
      size_t slot = hash(keys_[i]) & mask;
      while (table_[slot] != kEmpty) slot = (slot + 1) & mask;
      table_[slot] = i;
    }
  }
  std::vector<uint32_t> table_;
  std::vector<Corner> keys_;
};

class ObjReader {
 public:
  ObjReader(const InputFile& file, int64_t max_triangles)
      : file_(file), max_triangles_(max_triangles) {}

  Mesh read() {
    // An OBJ is text: a NUL byte in its first MiB (a binary file, a sparse one of gigabytes)
    // is refused at its line before the whole file is mapped and scanned.
    const std::string head = file_.head(size_t{1} << 20);
    if (const size_t nul = head.find('\0'); nul != std::string::npos) {
      const auto line = std::count(head.begin(), head.begin() + nul, '\n') + 1;
      throw InputError(file_.path(), "line " + std::to_string(line), "text (an OBJ file is text)",
                       "a NUL byte");
    }
    const MappedFile mapped(file_);
    const std::string_view text = mapped.bytes();
    count_lines(text);
    // Without vt and vn, a corner is its position: no table, no second copy of the positions.
    direct_ = uv_lines_ == 0 && normal_lines_ == 0;
    if (direct_) {
      mesh_.vertices.reserve(position_lines_);
    } else {
      positions_.reserve(position_lines_);
      uvs_.reserve(uv_lines_);
      normals_.reserve(normal_lines_);
    }
    mesh_.triangles.reserve(face_lines_);
    mesh_.has_normals = !direct_;  // until a corner without a normal is met

    int64_t line = 0;
    for (size_t at = 0; at < text.size();) {
      const size_t eol = text.find('\n', at);
      const size_t end = eol == std::string_view::npos ? text.size() : eol;
      if ((++line & 0xffff) == 0 && interrupt_requested())
        throw InputError(file_.path(), "", "the mesh file to be read", "interrupted");
      read_line(text.substr(at, end - at), line);
      at = end + 1;
    }
    if (mesh_.triangles.empty())
      throw InputError(file_.path(), "", "a mesh with triangles", "none");
    if (!direct_ && !mesh_.has_normals) {
      for (Vertex& v : mesh_.vertices) v.normal = Vec3(0.0);
    }
    return std::move(mesh_);
  }

 private:
  // How many of each kind of line, to reserve the arrays once: a quick look at each line's
  // first word.
  void count_lines(std::string_view text) {
    for (size_t at = 0; at < text.size();) {
      while (at < text.size() && (text[at] == ' ' || text[at] == '\t')) ++at;
      if (at + 1 < text.size()) {
        const char a = text[at], b = text[at + 1];
        if (a == 'v' && blank(b)) ++position_lines_;
        if (a == 'v' && b == 't') ++uv_lines_;
        if (a == 'v' && b == 'n') ++normal_lines_;
        if (a == 'f' && blank(b)) ++face_lines_;
      }
      const void* eol = std::memchr(text.data() + at, '\n', text.size() - at);
      at = eol ? static_cast<const char*>(eol) - text.data() + 1 : text.size();
    }
  }

  [[noreturn]] void fail(int64_t line, const std::string& expected, std::string_view found) const {
    throw InputError(file_.path(), "line " + std::to_string(line), expected,
                     "\"" + excerpt(std::string(found)) + "\"");
  }

  // `count` numbers after the keyword, each finite and within +-limit. Fewer than `needed`
  // is an error; the ones not given are 0.
  void numbers(std::string_view rest, double* out, int count, int needed, double limit,
               const char* what, int64_t line) {
    const std::string_view all = rest;
    for (int i = 0; i < count; ++i) {
      const std::string_view w = next_word(rest);
      if (w.empty() || w.front() == '#') {
        if (i < needed) fail(line, std::to_string(needed) + " numbers after the keyword", all);
        out[i] = 0.0;
        continue;
      }
      double x = 0.0;
      const auto [p, error] = std::from_chars(w.data(), w.data() + w.size(), x);
      if (error != std::errc::result_out_of_range &&
          (error != std::errc() || p != w.data() + w.size()))
        fail(line, std::string("a number: ") + what, w);
      if (error == std::errc::result_out_of_range || !(std::abs(x) <= limit)) {
        char range[16];
        std::snprintf(range, sizeof range, "%g", limit);
        fail(line, std::string(what) + " that is finite and within +-" + range, w);
      }
      out[i] = x;
    }
  }

  void read_line(std::string_view rest, int64_t line) {
    const std::string_view key = next_word(rest);
    if (key.empty() || key.front() == '#') return;
    if (key == "v") {
      double p[3];
      numbers(rest, p, 3, 3, limits::kMaxCoordinate, "a coordinate", line);
      if (++positions_read_ > 3 * max_triangles_) {
        throw InputError(file_.path(), "line " + std::to_string(line),
                         "a mesh of at most " + std::to_string(3 * max_triangles_) + " vertices",
                         "more by this line");
      }
      if (direct_)
        mesh_.vertices.push_back(Vertex{Vec3(p[0], p[1], p[2]), Vec3(0.0), Vec2(0.0)});
      else
        positions_.emplace_back(p[0], p[1], p[2]);
    } else if (key == "vt") {
      double t[2];
      numbers(rest, t, 2, 1, limits::kMaxTextureCoordinate, "a texture coordinate", line);
      uvs_.emplace_back(t[0], t[1]);
    } else if (key == "vn") {
      double n[3];
      numbers(rest, n, 3, 3, limits::kMaxCoordinate, "a normal component", line);
      normals_.emplace_back(n[0], n[1], n[2]);
    } else if (key == "f") {
      read_face(rest, line);
    }
    // o, g, s, usemtl, mtllib, l, p, and what else a writer adds: not part of the geometry.
  }

  // An index as the file writes it (from 1, or negative from the end) as a number from 0 into
  // `count` things read so far; -1 when `w` is empty (the part is left out).
  int64_t index(std::string_view w, int64_t count, const char* what, std::string_view corner,
                int64_t line) const {
    int64_t i = 0;
    const auto [p, error] = std::from_chars(w.data(), w.data() + w.size(), i);
    if (error != std::errc() || p != w.data() + w.size())
      fail(line, "a corner v, v/vt, v//vn or v/vt/vn of whole numbers", corner);
    const int64_t from_zero = i > 0 ? i - 1 : count + i;
    if (count == 0) {
      throw InputError(file_.path(), "line " + std::to_string(line),
                       std::string(what) + " index, with such values given before this line",
                       "none given");
    }
    if (i == 0 || from_zero < 0 || from_zero >= count) {
      throw InputError(file_.path(), "line " + std::to_string(line),
                       std::string(what) + " index from 1 to " + std::to_string(count) +
                           " (or -1 to -" + std::to_string(count) + ")",
                       std::to_string(i));
    }
    return from_zero;
  }

  uint32_t vertex_of(std::string_view w, int64_t line) {
    Corner c;
    const size_t slash = w.find('/');
    const int64_t positions = direct_ ? int64_t(mesh_.vertices.size()) : int64_t(positions_.size());
    c.v = index(w.substr(0, slash), positions, "a position", w, line);
    if (slash != std::string_view::npos) {
      const std::string_view after = w.substr(slash + 1);
      const size_t second = after.find('/');
      const std::string_view vt = after.substr(0, second);
      if (!vt.empty()) c.vt = index(vt, int64_t(uvs_.size()), "a texture coordinate", w, line);
      if (second != std::string_view::npos) {
        const std::string_view vn = after.substr(second + 1);
        if (vn.empty() && vt.empty()) fail(line, "a corner v, v/vt, v//vn or v/vt/vn", w);
        if (!vn.empty()) c.vn = index(vn, int64_t(normals_.size()), "a normal", w, line);
      } else if (vt.empty()) {
        fail(line, "a corner v, v/vt, v//vn or v/vt/vn", w);
      }
    }
    if (direct_) return static_cast<uint32_t>(c.v);
    if (c.vn < 0) mesh_.has_normals = false;
    const auto [vertex, added] = corners_.find_or_add(c);
    if (added) {
      Vertex out;
      out.position = positions_[size_t(c.v)];
      if (c.vt >= 0) out.uv = uvs_[size_t(c.vt)];
      if (c.vn >= 0) out.normal = normals_[size_t(c.vn)];
      mesh_.vertices.push_back(out);
    }
    return vertex;
  }

  void read_face(std::string_view rest, int64_t line) {
    const std::string_view all = rest;
    uint32_t first = 0, previous = 0;
    int corners = 0;
    for (std::string_view w = next_word(rest); !w.empty() && w.front() != '#';
         w = next_word(rest)) {
      const uint32_t v = vertex_of(w, line);
      if (corners == 0) {
        first = v;
      } else if (corners >= 2) {
        if (int64_t(mesh_.triangles.size()) == max_triangles_) {
          throw InputError(file_.path(), "line " + std::to_string(line),
                           "a mesh of at most " + std::to_string(max_triangles_) + " triangles",
                           "more by this line");
        }
        mesh_.triangles.push_back({first, previous, v});
      }
      previous = v;
      ++corners;
    }
    if (corners < 3) fail(line, "a face of at least 3 corners", all);
  }

  const InputFile& file_;
  int64_t max_triangles_;
  Mesh mesh_;
  bool direct_ = true;
  size_t position_lines_ = 0, uv_lines_ = 0, normal_lines_ = 0, face_lines_ = 0;
  int64_t positions_read_ = 0;
  std::vector<Vec3> positions_, normals_;
  std::vector<Vec2> uvs_;
  CornerTable corners_;
};

}  // namespace

Mesh read_obj(const InputFile& file, int64_t max_triangles) {
  return ObjReader(file, max_triangles).read();
}

}  // namespace raystep
