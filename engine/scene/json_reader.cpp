#include "scene/json_reader.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace {
std::string format_number(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}
}  // namespace

namespace {
// A value written out as JSON, but never more than about `budget` characters and 4 levels deep:
// the value may be as large or as deep as the file, and a message must stay one short line.
void write_short(const nlohmann::json& v, std::string& out, size_t budget, int depth) {
  if (out.size() >= budget) return;
  if (v.is_array() || v.is_object()) {
    if (depth >= 4) {
      out += v.is_array() ? "[...]" : "{...}";
      return;
    }
    out += v.is_array() ? '[' : '{';
    bool first = true;
    for (auto it = v.begin(); it != v.end() && out.size() < budget; ++it) {
      if (!first) out += ',';
      first = false;
      if (v.is_object()) out += "\"" + excerpt(it.key(), budget) + "\":";
      write_short(*it, out, budget, depth + 1);
    }
    out += v.is_array() ? ']' : '}';
    return;
  }
  // A scalar: strings are cut short before they are escaped by dump().
  out += v.is_string() ? nlohmann::json(excerpt(v.get_ref<const std::string&>(), budget))
                             .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
                       : v.dump();
}
}  // namespace

std::string describe_json(const nlohmann::json& v) {
  std::string text;
  write_short(v, text, 40, 0);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return "boolean " + text;
    case nlohmann::json::value_t::string:
      return "string " + text;
    case nlohmann::json::value_t::array:
      return "array of " + std::to_string(v.size()) + ": " + text;
    case nlohmann::json::value_t::object:
      return "object " + text;
    case nlohmann::json::value_t::number_float: {
      const double x = v.get<double>();
      if (!std::isfinite(x)) return "non-finite number " + format_number(x);
      return "number " + text;
    }
    default:
      return "number " + text;
  }
}

void JsonReader::fail(const std::string& expected) const { fail(expected, describe_json(j_)); }

void JsonReader::fail(const std::string& expected, const std::string& found) const {
  throw InputError(file_, pointer_.empty() ? "/" : pointer_, expected, found);
}

bool JsonReader::has(const char* key) const { return j_.is_object() && j_.contains(key); }

JsonReader JsonReader::at(const char* key) const {
  if (!j_.is_object()) fail("an object");
  auto it = j_.find(key);
  if (it == j_.end()) {
    throw InputError(file_, pointer_.empty() ? "/" : pointer_,
                     std::string("a member \"") + key + "\"", "none");
  }
  return JsonReader(*it, pointer_ + "/" + json_pointer_token(key), file_, warnings_);
}

std::optional<JsonReader> JsonReader::get(const char* key) const {
  if (!j_.is_object()) fail("an object");
  if (!j_.contains(key)) return std::nullopt;
  return at(key);
}

std::vector<JsonReader> JsonReader::elements(size_t max_count) const {
  if (!j_.is_array()) fail("an array");
  if (j_.size() > max_count) {
    fail("an array of at most " + std::to_string(max_count) + " elements",
         "an array of " + std::to_string(j_.size()));
  }
  // An inline mesh is millions of small arrays: one Ctrl-C must stop reading them.
  static thread_local size_t made = 0;
  if ((made += j_.size() + 1) > (1u << 16)) {
    made = 0;
    if (interrupt_requested())
      throw InputError(file_, pointer_, "the scene to be read", "interrupted");
  }
  std::vector<JsonReader> out;
  out.reserve(j_.size());
  for (size_t i = 0; i < j_.size(); ++i) {
    out.emplace_back(j_[i], pointer_ + "/" + std::to_string(i), file_, warnings_);
  }
  return out;
}

void JsonReader::warn_unknown(std::initializer_list<const char*> known) const {
  if (!j_.is_object() || warnings_ == nullptr) return;
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) {
      const std::string name = excerpt(it.key());
      warnings_->push_back(file_ + ": at " + pointer_ + "/" + json_pointer_token(name) +
                           ": unknown field \"" + name + "\" ignored");
    }
  }
}

double JsonReader::number() const {
  if (!j_.is_number()) fail("a number");
  const double x = j_.get<double>();
  if (!std::isfinite(x)) fail("a finite number");
  return x;
}

double JsonReader::number_in(double lo, double hi) const {
  const double x = number();
  if (x < lo || x > hi) fail("a number in [" + format_number(lo) + ", " + format_number(hi) + "]");
  return x;
}

double JsonReader::positive(double hi) const {
  const double x = number();
  if (!(x > 0.0) || x > hi) fail("a number in (0, " + format_number(hi) + "]");
  return x;
}

int JsonReader::integer_in(int lo, int hi) const {
  if (!j_.is_number_integer()) fail("a whole number");
  const auto x = j_.get<int64_t>();
  if (x < lo || x > hi) {
    fail("a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(x);
}

bool JsonReader::boolean() const {
  if (!j_.is_boolean()) fail("true or false");
  return j_.get<bool>();
}

std::string JsonReader::string() const {
  if (!j_.is_string()) fail("a string");
  return j_.get<std::string>();
}

std::string JsonReader::non_empty_string() const {
  std::string s = string();
  if (s.empty()) fail("a non-empty string");
  return s;
}

std::string JsonReader::file_name() const {
  std::string s = non_empty_string();
  if (s.size() > static_cast<size_t>(limits::kMaxPathBytes)) {
    fail("a file name of at most " + std::to_string(limits::kMaxPathBytes) + " bytes",
         "a string of " + std::to_string(s.size()) + " bytes");
  }
  if (const auto nul = s.find('\0'); nul != std::string::npos) {
    fail("a file name without a NUL byte (\\u0000)",
         "one after \"" + excerpt(s.substr(0, nul)) + "\"");
  }
  return s;
}

Vec3 JsonReader::vec3() const {
  if (!j_.is_array() || j_.size() != 3) fail("an array of 3 numbers [x, y, z]");
  auto e = elements(3);
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    v[i] = e[i].number_in(-limits::kMaxCoordinate, limits::kMaxCoordinate);
  return v;
}

Vec3 JsonReader::nonzero_vec3() const {
  const Vec3 v = vec3();
  if (v == Vec3(0.0)) fail("a non-zero vector");
  return v;
}

Color JsonReader::color() const {
  if (!j_.is_array() || j_.size() != 3) fail("an array of 3 numbers [r, g, b] in [0, 1]");
  auto e = elements(3);
  Color c;
  for (int i = 0; i < 3; ++i) c[i] = e[i].number_in(0.0, 1.0);
  return c;
}

double JsonReader::number_or(const char* key, double fallback, double lo, double hi) const {
  auto v = get(key);
  return v ? v->number_in(lo, hi) : fallback;
}

int JsonReader::integer_or(const char* key, int fallback, int lo, int hi) const {
  auto v = get(key);
  return v ? v->integer_in(lo, hi) : fallback;
}

bool JsonReader::boolean_or(const char* key, bool fallback) const {
  auto v = get(key);
  return v ? v->boolean() : fallback;
}

}  // namespace raystep
