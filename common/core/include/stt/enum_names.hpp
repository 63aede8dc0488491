// One table of {value, name} per enum of the scenario schema: the loader parses with it and
// ToString prints with it, so a spelling cannot differ between the two.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stt {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

// The name of `value`, `absent` when the table lacks it (only a value cast from an integer can
// be).
template <typename E, std::size_t N>
constexpr const char* NameOf(const EnumName<E> (&table)[N], E value, const char* absent = "?") {
  for (const EnumName<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return absent;
}

// The value named `name`, or nullptr.
template <typename E, std::size_t N>
constexpr const E* ValueOf(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& entry : table) {
    if (name == entry.name) return &entry.value;
  }
  return nullptr;
}

// Every name, in table order.
template <typename E, std::size_t N>
std::vector<std::string> NamesOf(const EnumName<E> (&table)[N]) {
  std::vector<std::string> names;
  for (const EnumName<E>& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace stt
