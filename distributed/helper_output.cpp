#include "helper_output.hpp"

namespace raystep::distributed {

HelperOutput::HelperOutput(bool keep) : keep_(keep) {
  if (!keep_) return;
  real_out_ = std::cout.rdbuf(out_.rdbuf());
  real_err_ = std::cerr.rdbuf(err_.rdbuf());
}

HelperOutput::~HelperOutput() {
  if (!keep_) return;
  std::cout.rdbuf(real_out_);
  std::cerr.rdbuf(real_err_);
}

void HelperOutput::release(int rank) {
  if (!keep_) return;
  std::ostream real(real_err_);
  std::istringstream lines(err_.str());
  for (std::string line; std::getline(lines, line);)
    real << "rank " << rank << ": " << line << "\n";
  real.flush();
}

}  // namespace raystep::distributed
