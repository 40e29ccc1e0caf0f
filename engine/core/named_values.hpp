#pragma once
// Values that files and the command line spell as words: stages, accelerators, ray kinds,
// light types, ... Each such enum has, beside it, one table of {value, name} pairs, and these
// helpers read it. So the command line, the scene reader, the ray-tree writer and its reader,
// and the inspector all spell a value the same way, and a new value is one new line.
//
//   inline constexpr std::array<NamedValue<Stage>, 7> kStageNames = {{
//       {Stage::primary, "primary"}, ...}};
//   name_in(kStageNames, Stage::frames)   -> "frames"
//   value_in(kStageNames, "frames")       -> Stage::frames (std::nullopt for an unknown name)
//   names_in(kStageNames)                 -> {"primary", "frames", ...}, for help and errors
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace raystep {

template <class T>
struct NamedValue {
  T value;
  const char* name;  // a C string, so that it goes into printf, JSON and `std::string +` alike
};

template <class T, std::size_t N>
using NameTable = std::array<NamedValue<T>, N>;

// The name of `value`; "" if the table lacks it (its unit test checks that it does not).
template <class T, std::size_t N>
constexpr const char* name_in(const NameTable<T, N>& table, T value) {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "";
}

// The value spelt `name`, exactly (names are case-sensitive, as in the files); nullopt if none.
template <class T, std::size_t N>
constexpr std::optional<T> value_in(const NameTable<T, N>& table, std::string_view name) {
  for (const auto& entry : table) {
    if (name == entry.name) return entry.value;
  }
  return std::nullopt;
}

// Every name, in the table's order: what CLI::IsMember accepts and a did-you-mean picks from.
template <class T, std::size_t N>
std::vector<std::string> names_in(const NameTable<T, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

// "a, b, c": the names as a help text lists them.
inline std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// "\"a\", \"b\", \"c\"": the names quoted, as an error message lists them after "one of".
inline std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "\"" : ", \"") + name + "\"";
  return out;
}

// "\"a\", \"b\" or \"c\"": the names as an error message expects one of them.
inline std::string quoted_alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "\"" + names[i] + "\"";
  }
  return out;
}

}  // namespace raystep
