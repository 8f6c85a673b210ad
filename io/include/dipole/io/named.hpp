#pragma once
// Words that name the values of an enum (a --frame word and the frame it names): one table
// gives the flag's choices and the value of each, so that an unknown word is refused and never
// mapped to a default.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dipole::io {

template <class E>
struct named {
  const char* name;
  E value;
};

/// The value `word` names in `table`, or nothing for a word it does not have.
template <class E, std::size_t N>
std::optional<E> value_named(const named<E> (&table)[N], std::string_view word) noexcept {
  for (const named<E>& n : table)
    if (word == n.name) return n.value;
  return std::nullopt;
}

/// The word `table` gives `value`, or nullptr for a value it has no word for.
template <class E, std::size_t N>
const char* name_of(const named<E> (&table)[N], E value) noexcept {
  for (const named<E>& n : table)
    if (n.value == value) return n.name;
  return nullptr;
}

}  // namespace dipole::io
