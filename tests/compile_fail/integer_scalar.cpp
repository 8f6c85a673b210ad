// Must not compile: an integer scalar is rejected with a readable message.
#include "dipole/orbit_field.hpp"

int main() {
  const dipole::orbit_params<int> p{};
  return static_cast<int>(dipole::orbit_field_model<int>(p).field_O(1)[0]);
}
