// The check every EnumName table gets: each enumerator from `first` to `last` (as integers) has
// a name of its own, none is "?", and the table holds nothing else.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <set>
#include <string>
#include <type_traits>

#include "stt/enum_names.hpp"

namespace stt::test {

template <typename E, std::size_t N>
::testing::AssertionResult NamesEachValueOnce(const EnumName<E> (&table)[N], E first, E last) {
  using Int = std::underlying_type_t<E>;
  std::set<std::string> names;
  std::size_t values = 0;
  for (Int i = static_cast<Int>(first); i <= static_cast<Int>(last); ++i, ++values) {
    const std::string name = NameOf(table, static_cast<E>(i));
    if (name == "?") return ::testing::AssertionFailure() << "value " << +i << " has no name";
    if (!names.insert(name).second) {
      return ::testing::AssertionFailure()
             << "value " << +i << " shares the name \"" << name << "\"";
    }
  }
  if (values != N) {
    return ::testing::AssertionFailure()
           << "the table has " << N << " entries for " << values << " values";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace stt::test
