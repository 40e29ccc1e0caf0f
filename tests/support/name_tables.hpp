#pragma once
// The checks every name table (core/named_values.hpp) must pass: each value of its enum has a
// name, and the name reads back as that value; names are unique; names that are not in the
// table, differently cased or padded, are refused.
#include <gtest/gtest.h>

#include <cctype>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/named_values.hpp"

namespace raystep::test {

// `last`: the enum's last value, so that every value from 0 to it is checked, whether or not
// the table lists it. `name_of` and `parse` are the enum's own functions (stage_name, ...).
template <class Enum, std::size_t N, class NameOf, class Parse>
void expect_table_round_trips(const NameTable<Enum, N>& table, Enum last, NameOf name_of,
                              Parse parse) {
  const int count = static_cast<int>(last) + 1;
  EXPECT_EQ(static_cast<int>(N), count) << "one name per value";
  std::set<std::string> seen;
  for (int i = 0; i < count; ++i) {
    const Enum value = static_cast<Enum>(i);
    const std::string name = name_of(value);
    EXPECT_FALSE(name.empty()) << "value " << i << " has no name";
    EXPECT_TRUE(seen.insert(name).second) << "\"" << name << "\" names two values";
    EXPECT_EQ(parse(name), std::optional<Enum>(value)) << name;
  }
  // And what the functions answer is what the table says.
  for (const auto& entry : table) EXPECT_STREQ(name_of(entry.value), entry.name);
}

// Names that are close to a table's name, or to none, and must all be refused.
template <class Parse>
void expect_parse_refuses(Parse parse, const std::string& a_name) {
  std::string upper = a_name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const std::string& wrong : {std::string(), std::string("no such name"), upper, " " + a_name,
                                   a_name + " ", a_name + "s"}) {
    EXPECT_EQ(parse(wrong), std::nullopt) << "\"" << wrong << "\"";
  }
}

}  // namespace raystep::test
