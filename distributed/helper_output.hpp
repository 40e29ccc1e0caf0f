#pragma once
// On every rank but 0, what the command would print (warnings, errors, --help) is kept rather
// than shown: every rank runs the same command, and a message N times over says nothing more.
// release() shows it, each line marked with the rank, when it is this rank's own news.
#include <iostream>
#include <sstream>
#include <string>

namespace raystep::distributed {

class HelperOutput {
 public:
  explicit HelperOutput(bool keep);
  ~HelperOutput();
  HelperOutput(const HelperOutput&) = delete;
  HelperOutput& operator=(const HelperOutput&) = delete;

  // Writes what stderr was given to the real stderr, "rank N: " before each line.
  void release(int rank);

 private:
  bool keep_;
  std::ostringstream out_, err_;
  std::streambuf* real_out_ = nullptr;
  std::streambuf* real_err_ = nullptr;
};

}  // namespace raystep::distributed
