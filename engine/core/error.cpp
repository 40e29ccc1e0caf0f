#include "core/error.hpp"

namespace raystep {

namespace {
std::string compose(const std::string& file, const std::string& place,
                    const std::string& expected, const std::string& found) {
  std::string message = file.empty() ? std::string("<input>") : file;
  if (!place.empty()) message += ": at " + place;
  message += ": expected " + expected;
  if (!found.empty()) message += ", found " + found;
  return message;
}
}  // namespace

InputError::InputError(std::string file, std::string place, std::string expected,
                       std::string found)
    : std::runtime_error(compose(file, place, expected, found)),
      file_(std::move(file)),
      place_(std::move(place)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

}  // namespace raystep
