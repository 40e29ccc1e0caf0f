#include "student/compare_trees.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_text_check.hpp"
#include "trace/tree_format.hpp"

namespace raystep::student {

namespace {

using Json = nlohmann::ordered_json;  // keeps the fields in the file's order

// nlohmann's builder of a parsed value, stopping at the depth the readers allow: CBOR is not
// checked as text first, and first_difference() walks the two trees recursively.
class BoundedBuilder : public nlohmann::detail::json_sax_dom_parser<Json> {
 public:
  BoundedBuilder(Json& j, const std::string& path)
      : json_sax_dom_parser<Json>(j, false), path_(path) {}
  bool start_object(std::size_t n) { return deeper() && json_sax_dom_parser::start_object(n); }
  bool start_array(std::size_t n) { return deeper() && json_sax_dom_parser::start_array(n); }
  bool end_object() { return --depth_, json_sax_dom_parser::end_object(); }
  bool end_array() { return --depth_, json_sax_dom_parser::end_array(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    const std::string what = e.what();
    const auto at = what.find("syntax error");
    throw InputError(path_, "byte " + std::to_string(position), "valid CBOR (a ray tree)",
                     at == std::string::npos ? what : what.substr(at));
  }

 private:
  bool deeper() {
    if (++depth_ > kMaxTreeJsonDepth)
      throw InputError(path_, "",
                       "values nested at most " + std::to_string(kMaxTreeJsonDepth) + " deep",
                       "deeper nesting");
    return true;
  }
  const std::string& path_;
  int depth_ = 0;
};

Json read_tree(const std::string& path) {
  const InputFile file(path, "a ray-tree file", kMaxTreeFileBytes);
  const std::string text = file.read_all();
  Json j;
  // JSON or CBOR, told by the first byte as every ray-tree reader tells it (trace/tree_format.hpp).
  if (!text.empty() &&
      encoding_of_content(static_cast<unsigned char>(text[0])) == TreeEncoding::cbor) {
    BoundedBuilder builder(j, path);
    Json::sax_parse(text, &builder, Json::input_format_t::cbor);
  } else {
    // first_difference() walks the two trees recursively: bound their depth first.
    check_json_text(text, path, kMaxTreeJsonDepth);
    j = Json::parse(text, nullptr, false);
  }
  if (j.is_discarded() || !j.is_object() || !j.contains("pixels") || !j["pixels"].is_array()) {
    throw InputError(path, "/pixels", "a ray tree written by raystep trace", "something else");
  }
  return j;
}

std::string show_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// A value as the message shows it: numbers to 6 significant digits, short arrays inline.
std::string show(const Json& v) {
  if (v.is_number()) return show_number(v.get<double>());
  if (v.is_array() && v.size() <= 4 &&
      std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); })) {
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + show_number(v[i].get<double>());
    return s + ")";
  }
  const std::string d = v.dump();
  return d.size() > 120 ? d.substr(0, 117) + "..." : d;
}

bool numbers_agree(double a, double b) {
  if (a == b) return true;
  return std::abs(a - b) <= 1e-7 * std::max({1.0, std::abs(a), std::abs(b)});
}

// The first place under `path` where a and b differ: the path, and both values there.
struct Difference {
  std::string path;
  Json a, b;
};

std::optional<Difference> first_difference(const Json& a, const Json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) {
    if (numbers_agree(a.get<double>(), b.get<double>())) return std::nullopt;
    return Difference{path, a, b};
  }
  if (a.type() != b.type()) return Difference{path, a, b};
  if (a.is_array()) {
    // A short list of numbers (a vector, a colour, a frame's row) is one value.
    const bool vector = a.size() <= 4 && std::all_of(a.begin(), a.end(),
                                                     [](const Json& e) { return e.is_number(); });
    if (vector) {
      if (a.size() != b.size()) return Difference{path, a, b};
      for (size_t i = 0; i < a.size(); ++i)
        if (!numbers_agree(a[i].get<double>(), b[i].get<double>())) return Difference{path, a, b};
      return std::nullopt;
    }
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      if (auto d = first_difference(a[i], b[i], path + "[" + std::to_string(i) + "]")) return d;
    if (a.size() != b.size()) {
      return Difference{path + " (length)", Json(a.size()), Json(b.size())};
    }
    return std::nullopt;
  }
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string sub = path.empty() ? it.key() : path + "." + it.key();
      if (!b.contains(it.key())) return Difference{sub, it.value(), Json("(absent)")};
      if (auto d = first_difference(it.value(), b[it.key()], sub)) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key()))
        return Difference{path.empty() ? it.key() : path + "." + it.key(), Json("(absent)"),
                          it.value()};
    }
    return std::nullopt;
  }
  if (a != b) return Difference{path, a, b};
  return std::nullopt;
}

// A tree is the student's own output and may hold anything: its members are read only when
// they have the type asked for, and its text goes into a message only cut short (excerpt).
// A missing member reads as null.
const Json& member(const Json& j, const char* key) {
  static const Json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

std::string ray_name(const Json& ray) {
  const Json& id = member(ray, "id");
  std::string s = "ray ";
  if (id.is_number_unsigned())
    s += std::to_string(id.get<uint64_t>());
  else if (id.is_number_integer())
    s += std::to_string(id.get<int64_t>());
  else
    s += "?";
  const Json& kind = member(ray, "kind");
  if (kind.is_string()) s += " (" + excerpt(kind.get<std::string>()) + ")";
  return s;
}

// The place of a difference, cut short: a member's name may be megabytes long.
std::string place(const std::string& path) { return excerpt(path, 200); }

}  // namespace

std::optional<TreeParting> first_parting(const std::string& yours_path,
                                         const std::string& engine_path) {
  const Json yours = read_tree(yours_path), engine = read_tree(engine_path);
  const Json& yp = yours["pixels"];
  const Json& ep = engine["pixels"];
  for (size_t p = 0; p < std::min(yp.size(), ep.size()); ++p) {
    const Json& ys = member(yp[p], "samples");
    const Json& es = member(ep[p], "samples");
    if (!ys.is_array() || !es.is_array()) continue;
    for (size_t s = 0; s < std::min(ys.size(), es.size()); ++s) {
      const Json& yr = member(ys[s], "rays");
      const Json& er = member(es[s], "rays");
      if (!yr.is_array() || !er.is_array()) continue;
      const std::string sample = es.size() > 1 ? "sample " + std::to_string(s) + ", " : "";
      for (size_t r = 0; r < std::min(yr.size(), er.size()); ++r) {
        if (auto d = first_difference(yr[r], er[r], "")) {
          return TreeParting{sample + ray_name(er[r]) + ", " + place(d->path), show(d->a),
                             show(d->b), int(r)};
        }
      }
      if (yr.size() != er.size()) {
        const bool missing = yr.size() < er.size();
        const Json& extra = missing ? er[yr.size()] : yr[er.size()];
        return TreeParting{sample + ray_name(extra) +
                               (missing ? ": the engine traced it, you did not"
                                        : ": you traced it, the engine did not"),
                           std::to_string(yr.size()) + " rays", std::to_string(er.size()) + " rays",
                           int(std::min(yr.size(), er.size()))};
      }
    }
    if (auto d = first_difference(member(yp[p], "value"), member(ep[p], "value"), "value")) {
      return TreeParting{"the pixel's value", show(d->a), show(d->b), -1};
    }
  }
  return std::nullopt;
}

}  // namespace raystep::student
