#include "core/error.hpp"

namespace raystep {

namespace {
std::string compose(const std::string& file, const std::string& place, const std::string& expected,
                    const std::string& found) {
  // A real path is at most PATH_MAX (4096) bytes; a longer "file" was read from an input (a
  // ray tree's scene member), and the message must not grow with it.
  std::string message = file.empty() ? std::string("<input>") : excerpt(file, 4096);
  if (!place.empty()) message += ": at " + place;
  message += ": expected " + expected;
  if (!found.empty()) message += ", found " + found;
  return message;
}
}  // namespace

std::string excerpt(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  // Cut before a UTF-8 continuation byte, never inside a character.
  size_t cut = max_chars;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "... (" + std::to_string(text.size()) + " bytes)";
}

InputError::InputError(std::string file, std::string place, std::string expected, std::string found)
    : std::runtime_error(compose(file, place, expected, found)),
      file_(std::move(file)),
      place_(std::move(place)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

}  // namespace raystep
