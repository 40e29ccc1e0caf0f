// The helpers that read the name tables beside the enums (core/named_values.hpp).
#include "core/named_values.hpp"

#include <gtest/gtest.h>

namespace raystep {
namespace {

enum class Colour { red, green, blue };
constexpr NameTable<Colour, 3> kColours = {{
    {Colour::red, "red"},
    {Colour::green, "green"},
    {Colour::blue, "blue"},
}};

TEST(NamedValues, NameAndValueAreLookedUpInTheTable) {
  static_assert(std::string_view(name_in(kColours, Colour::green)) == "green");
  static_assert(value_in(kColours, "blue") == Colour::blue);
  EXPECT_EQ(value_in(kColours, "purple"), std::nullopt);
  EXPECT_STREQ(name_in(kColours, static_cast<Colour>(7)), "");
}

TEST(NamedValues, NamesAreListedInTheTablesOrder) {
  EXPECT_EQ(names_in(kColours), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(joined(names_in(kColours)), "red, green, blue");
  EXPECT_EQ(quoted_alternatives(names_in(kColours)), "\"red\", \"green\" or \"blue\"");
  EXPECT_EQ(quoted_list(names_in(kColours)), "\"red\", \"green\", \"blue\"");
  EXPECT_EQ(quoted_alternatives({"one"}), "\"one\"");
  EXPECT_EQ(quoted_alternatives({"one", "two"}), "\"one\" or \"two\"");
  EXPECT_EQ(joined({}), "");
}

}  // namespace
}  // namespace raystep
