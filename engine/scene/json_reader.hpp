#pragma once
// A read-only view of one value of a JSON document that knows where it is (its JSON pointer)
// and turns every wrong value into an InputError saying where, what was expected and what was
// found. Only the scene loader includes this header (and so nlohmann/json).
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/color.hpp"
#include "core/json_text_check.hpp"  // json_pointer_token

namespace raystep {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string pointer, const std::string& file,
             std::vector<std::string>* warnings)
      : j_(value), pointer_(std::move(pointer)), file_(file), warnings_(warnings) {}

  const std::string& pointer() const { return pointer_; }
  const nlohmann::json& json() const { return j_; }

  [[noreturn]] void fail(const std::string& expected) const;  // found: this value
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const;

  bool has(const char* key) const;
  JsonReader at(const char* key) const;  // a required member of an object
  std::optional<JsonReader> get(const char* key) const;
  std::vector<JsonReader> elements(size_t max_count) const;  // an array

  // Warns about members other than `known` (a misspelt field would otherwise be ignored).
  void warn_unknown(std::initializer_list<const char*> known) const;

  double number() const;                         // any finite number
  double number_in(double lo, double hi) const;  // closed range
  double positive(double hi) const;              // in (0, hi]
  int integer_in(int lo, int hi) const;
  bool boolean() const;
  std::string string() const;
  std::string non_empty_string() const;
  // A file's name (a mesh, a texture): non-empty, at most limits::kMaxPathBytes, and without
  // a NUL byte ("\u0000" in JSON), which would cut the name short where the system reads it.
  std::string file_name() const;
  Vec3 vec3() const;          // [x, y, z], each finite and within limits
  Vec3 nonzero_vec3() const;  // the same, not (0, 0, 0)
  Color color() const;        // [r, g, b], each in [0, 1]

  // The same with a default when the member is absent.
  double number_or(const char* key, double fallback, double lo, double hi) const;
  int integer_or(const char* key, int fallback, int lo, int hi) const;
  bool boolean_or(const char* key, bool fallback) const;

 private:
  const nlohmann::json& j_;
  std::string pointer_;
  const std::string& file_;
  std::vector<std::string>* warnings_;
};

// How a value is described in an error message: its type and a short form of it.
std::string describe_json(const nlohmann::json& value);

}  // namespace raystep
