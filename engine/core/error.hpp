#pragma once
// Errors at the boundaries (files, command line) say where and what: the file, the place in
// it (a JSON pointer, or a line and column), what was expected and what was found.
#include <stdexcept>
#include <string>

namespace raystep {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string expected, std::string found);

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  std::string file_, place_, expected_, found_;
};

// A piece of the input as a message shows it: whole when short, else its first max_chars bytes
// and its length, so a 50 MB member name makes a one-line message, not a 50 MB one.
std::string excerpt(const std::string& text, size_t max_chars = 40);

}  // namespace raystep
