// Whole numbers from the command line (core/whole_number.hpp): exact, 64 bits, nothing else.
#include "core/whole_number.hpp"

#include <gtest/gtest.h>

namespace raystep {
namespace {

TEST(whole_number, reads_exactly_what_is_written_or_nothing) {
  EXPECT_EQ(parse_whole_number("5"), 5);
  EXPECT_EQ(parse_whole_number(" 42 "), 42);
  EXPECT_EQ(parse_whole_number("-3"), -3);
  // Past 32 bits it is still the number written, for the caller to range-check.
  EXPECT_EQ(parse_whole_number("4294967297"), int64_t{4294967297});
  EXPECT_EQ(parse_whole_number("2147483648"), int64_t{2147483648});
  for (const char* bad :
       {"", " ", "+5", "5.0", "5px", "0x10", "1e3", "nan", "99999999999999999999"}) {
    EXPECT_EQ(parse_whole_number(bad), std::nullopt) << bad;
  }
}

}  // namespace
}  // namespace raystep
