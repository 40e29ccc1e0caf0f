#include "scene/ply_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"
#include "scene/mapped_file.hpp"
#include "scene/mesh_values.hpp"

namespace raystep {

namespace {

// ---- The header ----------------------------------------------------------------------------

enum class Type : uint8_t { i8, u8, i16, u16, i32, u32, f32, f64 };

struct TypeName {
  std::string_view name;
  Type type;
};
constexpr TypeName kTypeNames[] = {
    {"char", Type::i8},   {"int8", Type::i8},     {"uchar", Type::u8},   {"uint8", Type::u8},
    {"short", Type::i16}, {"int16", Type::i16},   {"ushort", Type::u16}, {"uint16", Type::u16},
    {"int", Type::i32},   {"int32", Type::i32},   {"uint", Type::u32},   {"uint32", Type::u32},
    {"float", Type::f32}, {"float32", Type::f32}, {"double", Type::f64}, {"float64", Type::f64}};

int size_of(Type t) {
  switch (t) {
    case Type::i8:
    case Type::u8:
      return 1;
    case Type::i16:
    case Type::u16:
      return 2;
    case Type::i32:
    case Type::u32:
    case Type::f32:
      return 4;
    case Type::f64:
      return 8;
  }
  return 1;
}
bool is_integer(Type t) { return t != Type::f32 && t != Type::f64; }
// What an integer colour of this type means by "full": 255 for uchar.
double full_scale(Type t) {
  switch (t) {
    case Type::i8:
      return 127.0;
    case Type::u8:
      return 255.0;
    case Type::i16:
      return 32767.0;
    case Type::u16:
      return 65535.0;
    case Type::i32:
      return 2147483647.0;
    case Type::u32:
      return 4294967295.0;
    default:
      return 1.0;
  }
}

// Where a vertex property's value goes.
enum Slot : int { kX, kY, kZ, kNx, kNy, kNz, kU, kV, kRed, kGreen, kBlue, kSlots, kNone = -1 };

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::u8;  // lists only
  Type type = Type::f32;
  int slot = kNone;      // vertex properties
  bool indices = false;  // the face's vertex_indices
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { ascii, little_endian, big_endian };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  size_t body = 0;        // the byte where the elements start
  int64_t body_line = 1;  // and its line, for ascii messages
};

std::string_view next_word(std::string_view& s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  size_t n = 0;
  while (n < s.size() && s[n] != ' ' && s[n] != '\t' && s[n] != '\r') ++n;
  const std::string_view w = s.substr(0, n);
  s.remove_prefix(n);
  return w;
}

int vertex_slot(std::string_view name) {
  constexpr std::pair<std::string_view, int> kNames[] = {
      {"x", kX},         {"y", kY},         {"z", kZ},         {"nx", kNx},       {"ny", kNy},
      {"nz", kNz},       {"u", kU},         {"v", kV},         {"s", kU},         {"t", kV},
      {"texture_u", kU}, {"texture_v", kV}, {"texture_s", kU}, {"texture_t", kV}, {"red", kRed},
      {"green", kGreen}, {"blue", kBlue}};
  for (const auto& [n, slot] : kNames) {
    if (n == name) return slot;
  }
  return kNone;
}

class HeaderReader {
 public:
  HeaderReader(const InputFile& file, std::string_view bytes) : file_(file), bytes_(bytes) {}

  Header read() {
    // "end_header" within the first MiB: no writer makes a longer header, and a file without
    // one is not PLY (assimp's reader never returned on such a file).
    const std::string_view head = bytes_.substr(0, size_t{1} << 20);
    const size_t end = head.find("end_header");
    if (head.substr(0, 3) != "ply")
      fail("a PLY file, starting with \"ply\"", excerpt(std::string(head.substr(0, 20))));
    if (end == std::string_view::npos) {
      fail("a PLY header that ends with \"end_header\"",
           "none in the first " + std::to_string(head.size()) + " bytes");
    }
    Header h;
    bool format = false;
    size_t at = 0;
    for (int64_t line = 1;; ++line) {
      const size_t eol = bytes_.find('\n', at);
      const std::string_view text =
          bytes_.substr(at, (eol == std::string_view::npos ? bytes_.size() : eol) - at);
      std::string_view rest = text;
      const std::string_view key = next_word(rest);
      const auto bad = [&](const std::string& expected) {
        fail(expected, "line " + std::to_string(line) + ": \"" + excerpt(std::string(text)) + "\"");
      };
      if (line == 1) {
        if (key != "ply" || !next_word(rest).empty()) bad("\"ply\" alone on the first line");
      } else if (key == "end_header") {
        if (eol == std::string_view::npos) bad("a line break after \"end_header\"");
        h.body = eol + 1;
        h.body_line = line + 1;
        break;
      } else if (key == "format") {
        const std::string_view encoding = next_word(rest), version = next_word(rest);
        if (encoding == "ascii")
          h.encoding = Encoding::ascii;
        else if (encoding == "binary_little_endian")
          h.encoding = Encoding::little_endian;
        else if (encoding == "binary_big_endian")
          h.encoding = Encoding::big_endian;
        else
          bad("the format ascii, binary_little_endian or binary_big_endian");
        if (version != "1.0") bad("format version 1.0");
        format = true;
      } else if (key == "element") {
        Element e;
        e.name = std::string(next_word(rest));
        const std::string_view count = next_word(rest);
        const auto [p, error] = std::from_chars(count.data(), count.data() + count.size(), e.count);
        if (e.name.empty() || error != std::errc() || p != count.data() + count.size() ||
            e.count < 0)
          bad("\"element NAME COUNT\" with a whole count");
        h.elements.push_back(std::move(e));
      } else if (key == "property") {
        if (h.elements.empty()) bad("a property after its element");
        Property p;
        std::string_view type = next_word(rest);
        if (type == "list") {
          p.list = true;
          if (!type_of(next_word(rest), p.count_type) || !is_integer(p.count_type))
            bad("a list's count of an integer type (uchar, int, ...)");
          type = next_word(rest);
        }
        if (!type_of(type, p.type)) bad("a property type (char, uchar, short, ..., float, double)");
        p.name = std::string(next_word(rest));
        if (p.name.empty()) bad("a property name");
        Element& e = h.elements.back();
        if (e.name == "vertex" && !p.list) p.slot = vertex_slot(p.name);
        if (e.name == "face" && p.list &&
            (p.name == "vertex_indices" || p.name == "vertex_index")) {
          if (!is_integer(p.type)) bad("vertex indices of an integer type");
          p.indices = true;
        }
        e.properties.push_back(std::move(p));
      } else if (key != "comment" && key != "obj_info" && !key.empty()) {
        bad("a header line: format, element, property, comment, obj_info or end_header");
      }
      at = eol + 1;
    }
    if (!format) fail("a \"format\" line in the header", "none");
    return h;
  }

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(file_.path(), "the header", expected, found);
  }

 private:
  static bool type_of(std::string_view name, Type& out) {
    for (const auto& t : kTypeNames) {
      if (t.name == name) {
        out = t.type;
        return true;
      }
    }
    return false;
  }
  const InputFile& file_;
  std::string_view bytes_;
};

// ---- The values: one source for binary files, one for ascii ones ---------------------------
// Both give a value of a declared type as a double (every integer type fits one exactly), and
// say where they are for messages. A source that runs out throws Truncated; a word that is no
// number of its type throws NotANumber.

struct Truncated {};
struct NotANumber {
  std::string word;
};

class BinarySource {
 public:
  BinarySource(std::string_view bytes, size_t at, bool swap)
      : bytes_(bytes), at_(at), swap_(swap) {}
  double value(Type t) {
    switch (t) {
      case Type::i8:
        return take<int8_t>();
      case Type::u8:
        return take<uint8_t>();
      case Type::i16:
        return take<int16_t>();
      case Type::u16:
        return take<uint16_t>();
      case Type::i32:
        return take<int32_t>();
      case Type::u32:
        return take<uint32_t>();
      case Type::f32:
        return take<float>();
      case Type::f64:
        return take<double>();
    }
    return 0.0;
  }
  void skip(Type t, int64_t n) {
    const int64_t bytes = n * size_of(t);
    if (bytes > int64_t(bytes_.size() - at_)) throw Truncated{};
    at_ += static_cast<size_t>(bytes);
  }
  std::string where() const { return "byte " + std::to_string(at_); }

  // For the fast paths: the bytes not read yet, and moving past the ones used.
  std::string_view rest() const { return bytes_.substr(at_); }
  void advance(size_t n) { at_ += n; }
  bool swaps() const { return swap_; }

 private:
  template <class T>
  T take() {
    if (bytes_.size() - at_ < sizeof(T)) throw Truncated{};
    using Bits = std::conditional_t<
        sizeof(T) == 1, uint8_t,
        std::conditional_t<sizeof(T) == 2, uint16_t,
                           std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
    Bits bits;
    std::memcpy(&bits, bytes_.data() + at_, sizeof bits);
    at_ += sizeof bits;
    if constexpr (sizeof(T) > 1) {
      if (swap_) bits = swapped(bits);
    }
    return std::bit_cast<T>(bits);
  }
  static uint16_t swapped(uint16_t x) { return __builtin_bswap16(x); }
  static uint32_t swapped(uint32_t x) { return __builtin_bswap32(x); }
  static uint64_t swapped(uint64_t x) { return __builtin_bswap64(x); }
  std::string_view bytes_;
  size_t at_;
  bool swap_;
};

class AsciiSource {
 public:
  AsciiSource(std::string_view bytes, size_t at, int64_t line)
      : bytes_(bytes), at_(at), line_(line) {}
  double value(Type t) {
    const std::string_view w = word();
    double x = 0.0;
    if (is_integer(t)) {
      int64_t n = 0;
      const auto [p, error] = std::from_chars(w.data(), w.data() + w.size(), n);
      if (error != std::errc() || p != w.data() + w.size()) throw NotANumber{std::string(w)};
      x = double(n);
    } else {
      const auto [p, error] = std::from_chars(w.data(), w.data() + w.size(), x);
      // Out of range (1e400) reads as infinity: the value checks name it.
      if (error == std::errc::result_out_of_range)
        x = w.front() == '-' ? -INFINITY : INFINITY;
      else if (error != std::errc() || p != w.data() + w.size())
        throw NotANumber{std::string(w)};
    }
    return x;
  }
  void skip(Type t, int64_t n) {
    for (int64_t i = 0; i < n; ++i) value(t);
  }
  std::string where() const { return "line " + std::to_string(line_); }

 private:
  std::string_view word() {
    while (at_ < bytes_.size() && (bytes_[at_] == ' ' || bytes_[at_] == '\t' ||
                                   bytes_[at_] == '\r' || bytes_[at_] == '\n')) {
      if (bytes_[at_] == '\n') ++line_;
      ++at_;
    }
    if (at_ == bytes_.size()) throw Truncated{};
    const size_t start = at_;
    while (at_ < bytes_.size() && bytes_[at_] != ' ' && bytes_[at_] != '\t' &&
           bytes_[at_] != '\r' && bytes_[at_] != '\n')
      ++at_;
    return bytes_.substr(start, at_ - start);
  }
  std::string_view bytes_;
  size_t at_;
  int64_t line_;
};

// ---- The body ------------------------------------------------------------------------------

class BodyReader {
 public:
  BodyReader(const InputFile& file, const Header& h, int64_t max_triangles, bool with_colors)
      : file_(file), h_(h), max_triangles_(max_triangles), with_colors_(with_colors) {}

  // What the header alone can tell: its counts against the limits and the file's size.
  void check_header() const { check_counts(find("vertex"), find("face")); }

  template <class Source>
  Mesh read(Source& source) {
    Mesh mesh;
    const Element* vertex = find("vertex");
    const Element* face = find("face");
    check_counts(vertex, face);
    present_ = 0;
    for (const Property& p : vertex->properties) {
      if (p.slot != kNone) present_ |= 1u << p.slot;
    }
    auto all = [&](std::initializer_list<int> slots) {
      for (int s : slots)
        if (!(present_ & (1u << s))) return false;
      return true;
    };
    if (!all({kX, kY, kZ})) {
      throw InputError(file_.path(), "the header", "a vertex element with properties x, y and z",
                       "not all three");
    }
    mesh.has_normals = all({kNx, kNy, kNz});
    uvs_ = all({kU, kV});
    colors_ = with_colors_ && all({kRed, kGreen, kBlue});
    // Reserved, not resized: each vertex is written once, as it is read (they come in order).
    mesh.vertices.reserve(static_cast<size_t>(vertex->count));
    if (colors_) mesh.vertex_colors.reserve(static_cast<size_t>(vertex->count));
    mesh.triangles.reserve(static_cast<size_t>(face->count));

    for (const Element& e : h_.elements) {
      // The common layouts of a binary file are read by a fast path first; it stops at the
      // first element it cannot take as it is, which the general path below then reads again
      // from its start, and refuses if it must, with the same message.
      int64_t i = 0;
      if constexpr (std::is_same_v<Source, BinarySource>) {
        if (&e == vertex) i = fast_vertices(source, e, mesh);
        if (&e == face) i = fast_faces(source, e, mesh);
      }
      for (; i < e.count; ++i) {
        if ((i & 0xffff) == 0 && interrupt_requested())
          throw InputError(file_.path(), "", "the mesh file to be read", "interrupted");
        try {
          if (&e == vertex)
            read_vertex(source, e, mesh, static_cast<size_t>(i));
          else if (&e == face)
            read_face(source, e, mesh, i);
          else
            skip_element(source, e);
        } catch (const Truncated&) {
          throw InputError(file_.path(), place(e, i, source),
                           "the " + std::to_string(vertex->count) + " vertices and " +
                               std::to_string(face->count) + " faces the header announces",
                           "the end of the file");
        } catch (const NotANumber& n) {
          throw InputError(file_.path(), place(e, i, source), "a number of the property's type",
                           "\"" + excerpt(n.word) + "\"");
        }
      }
    }
    if (mesh.triangles.empty()) throw InputError(file_.path(), "", "a mesh with triangles", "none");
    return mesh;
  }

 private:
  const Element* find(std::string_view name) const {
    for (const Element& e : h_.elements) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  // Counts the limits allow, and that a file of this size can hold: each element at least as
  // many bytes as its fixed-size part (binary) or two per value (ascii, "0 "), so a header that
  // lies is refused before anything is allocated for it.
  void check_counts(const Element* vertex, const Element* face) const {
    if (vertex == nullptr || face == nullptr || face->count == 0)
      throw InputError(file_.path(), "", "a mesh with triangles",
                       vertex == nullptr ? "no vertex element" : "no faces");
    bool indices = false;
    for (const Property& p : face->properties) indices = indices || p.indices;
    if (!indices) {
      throw InputError(file_.path(), "the header",
                       "a face element with a list property vertex_indices", "none");
    }
    const std::string found =
        std::to_string(vertex->count) + " vertices and " + std::to_string(face->count) + " faces";
    if (face->count > max_triangles_) {
      throw InputError(file_.path(), "the header",
                       "a mesh of at most " + std::to_string(max_triangles_) + " triangles", found);
    }
    if (vertex->count > 3 * max_triangles_) {
      throw InputError(file_.path(), "the header",
                       "a mesh of at most " + std::to_string(3 * max_triangles_) + " vertices",
                       found);
    }
    const double body = double(file_.size()) - double(h_.body);
    double least = 0.0;
    for (const Element& e : h_.elements) {
      double bytes = 0.0;
      for (const Property& p : e.properties) {
        if (h_.encoding == Encoding::ascii)
          bytes += 2.0;
        else
          bytes += size_of(p.list ? p.count_type : p.type);
      }
      least += double(e.count) * std::max(bytes, 1.0);
    }
    if (least > body) {
      throw InputError(file_.path(), "the header",
                       "counts a file of " + byte_count_words(file_.size()) + " can hold", found);
    }
  }

  template <class Source>
  std::string place(const Element& e, int64_t i, const Source& s) const {
    return e.name + " " + std::to_string(i) + " (" + s.where() + ")";
  }

  template <class Source>
  void read_vertex(Source& s, const Element& e, Mesh& mesh, size_t i) {
    double v[kSlots] = {};
    for (const Property& p : e.properties) {
      if (p.list) {
        s.skip(p.type, count(s, p, e, int64_t(i)));
      } else if (p.slot == kNone) {
        s.skip(p.type, 1);
      } else {
        v[p.slot] = s.value(p.type);
        if (p.slot >= kRed) v[p.slot] /= full_scale(p.type);
      }
    }
    Vertex& out = mesh.vertices.emplace_back();
    out.position = {v[kX], v[kY], v[kZ]};
    if (mesh.has_normals) out.normal = {v[kNx], v[kNy], v[kNz]};
    if (uvs_) out.uv = {v[kU], v[kV]};
    if (!vertex_values_ok(out, mesh.has_normals, uvs_))
      throw_vertex_values(file_.path(), place(e, int64_t(i), s), out, mesh.has_normals, uvs_);
    if (colors_) {
      const VertexColor c{static_cast<float>(v[kRed]), static_cast<float>(v[kGreen]),
                          static_cast<float>(v[kBlue])};
      if (!color_ok(c)) throw_color(file_.path(), place(e, int64_t(i), s), c);
      mesh.vertex_colors.push_back(c);
    }
  }

  // Vertices whose properties are all scalars, those read float (colours uchar): a fixed
  // record, each value at its offset. Returns how many were read.
  int64_t fast_vertices(BinarySource& s, const Element& e, Mesh& mesh) {
    size_t record = 0;
    size_t offset[kSlots] = {};
    for (const Property& p : e.properties) {
      if (p.list) return 0;
      if (p.slot != kNone) {
        if (p.slot >= kRed ? p.type != Type::u8 : p.type != Type::f32) return 0;
        offset[p.slot] = record;
      }
      record += static_cast<size_t>(size_of(p.type));
    }
    const bool swap = s.swaps();
    auto f32 = [swap](const char* at) {
      uint32_t bits;
      std::memcpy(&bits, at, 4);
      if (swap) bits = __builtin_bswap32(bits);
      return double(std::bit_cast<float>(bits));
    };
    int64_t i = 0;
    for (; i < e.count; ++i) {
      if ((i & 0xffff) == 0 && interrupt_requested()) return i;
      const std::string_view rest = s.rest();
      if (rest.size() < record) return i;
      const char* at = rest.data();
      Vertex v;
      v.position = {f32(at + offset[kX]), f32(at + offset[kY]), f32(at + offset[kZ])};
      if (mesh.has_normals)
        v.normal = {f32(at + offset[kNx]), f32(at + offset[kNy]), f32(at + offset[kNz])};
      if (uvs_) v.uv = {f32(at + offset[kU]), f32(at + offset[kV])};
      if (!vertex_values_ok(v, mesh.has_normals, uvs_)) return i;
      mesh.vertices.push_back(v);
      if (colors_) {
        auto u8 = [&](int slot) { return float(uint8_t(at[offset[slot]])) / 255.0f; };
        mesh.vertex_colors.push_back({u8(kRed), u8(kGreen), u8(kBlue)});
      }
      s.advance(record);
    }
    return i;
  }

  // Faces whose only property is a uchar count and int or uint indices, with 3 corners.
  int64_t fast_faces(BinarySource& s, const Element& e, Mesh& mesh) {
    if (e.properties.size() != 1 || !e.properties[0].indices ||
        e.properties[0].count_type != Type::u8 ||
        (e.properties[0].type != Type::i32 && e.properties[0].type != Type::u32))
      return 0;
    const bool swap = s.swaps();
    const bool is_signed = e.properties[0].type == Type::i32;
    const auto vertices = static_cast<uint64_t>(find("vertex")->count);
    const auto room = static_cast<size_t>(max_triangles_);
    int64_t i = 0;
    for (; i < e.count; ++i) {
      if ((i & 0xffff) == 0 && interrupt_requested()) return i;
      const std::string_view rest = s.rest();
      if (rest.size() < 13 || uint8_t(rest[0]) != 3 || mesh.triangles.size() == room) return i;
      std::array<uint32_t, 3> t;
      std::memcpy(t.data(), rest.data() + 1, 12);
      for (uint32_t& k : t) {
        if (swap) k = __builtin_bswap32(k);
        // A negative int is a large uint: out of range either way.
        if (uint64_t(k) >= vertices || (is_signed && int32_t(k) < 0)) return i;
      }
      mesh.triangles.push_back(t);
      s.advance(13);
    }
    return i;
  }

  template <class Source>
  int64_t count(Source& s, const Property& p, const Element& e, int64_t i) {
    const double n = s.value(p.count_type);
    if (n < 0) {
      throw InputError(file_.path(), place(e, i, s), "a list's count of at least 0",
                       std::to_string(int64_t(n)));
    }
    return int64_t(n);
  }

  template <class Source>
  void read_face(Source& s, const Element& e, Mesh& mesh, int64_t i) {
    const auto vertices = static_cast<double>(find("vertex")->count);
    for (const Property& p : e.properties) {
      if (!p.indices) {
        s.skip(p.type, p.list ? count(s, p, e, i) : 1);
        continue;
      }
      const int64_t n = count(s, p, e, i);
      if (n < 3) {
        throw InputError(file_.path(), place(e, i, s), "a face of at least 3 corners",
                         std::to_string(n));
      }
      uint32_t corner[2] = {};
      for (int64_t k = 0; k < n; ++k) {
        const double index = s.value(p.type);
        if (!(index >= 0 && index < vertices)) {
          throw InputError(file_.path(), place(e, i, s),
                           "vertex indices from 0 to " + std::to_string(int64_t(vertices) - 1),
                           std::to_string(int64_t(index)));
        }
        const auto v = static_cast<uint32_t>(index);
        if (k < 2) {
          corner[k] = v;
          continue;
        }
        // A polygon is fanned around its first corner: (0, k-1, k).
        if (int64_t(mesh.triangles.size()) == max_triangles_) {
          throw InputError(file_.path(), place(e, i, s),
                           "a mesh of at most " + std::to_string(max_triangles_) + " triangles",
                           "more by this face");
        }
        mesh.triangles.push_back({corner[0], corner[1], v});
        corner[1] = v;
      }
    }
  }

  template <class Source>
  void skip_element(Source& s, const Element& e) {
    for (const Property& p : e.properties) {
      if (p.list)
        s.skip(p.type, count(s, p, e, 0));
      else
        s.skip(p.type, 1);
    }
  }

  const InputFile& file_;
  const Header& h_;
  int64_t max_triangles_;
  bool with_colors_;
  unsigned present_ = 0;
  bool uvs_ = false, colors_ = false;
};

}  // namespace

Mesh read_ply(const InputFile& file, int64_t max_triangles, bool with_colors) {
  // The header first, from the file's first MiB (all of a header there can be): a file that is
  // no PLY, or whose counts lie, is refused before its gigabytes are mapped and read in (a
  // sparse 2 GB file starting "ply" took seconds and its size in memory to be refused).
  {
    const std::string head = file.head(size_t{1} << 20);
    BodyReader(file, HeaderReader(file, head).read(), max_triangles, with_colors).check_header();
  }
  const MappedFile mapped(file);
  const std::string_view bytes = mapped.bytes();
  const Header h = HeaderReader(file, bytes).read();
  BodyReader body(file, h, max_triangles, with_colors);
  if (h.encoding == Encoding::ascii) {
    AsciiSource s(bytes, h.body, h.body_line);
    return body.read(s);
  }
  BinarySource s(bytes, h.body,
                 (h.encoding == Encoding::big_endian) != (std::endian::native == std::endian::big));
  return body.read(s);
}

}  // namespace raystep
