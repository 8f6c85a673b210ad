#pragma once
// The one version number of dipole. CMake parses the three macros below.

#define DIPOLE_VERSION_MAJOR 0
#define DIPOLE_VERSION_MINOR 1
#define DIPOLE_VERSION_PATCH 0

#define DIPOLE_STRINGIZE_IMPL(x) #x
#define DIPOLE_STRINGIZE(x) DIPOLE_STRINGIZE_IMPL(x)
#define DIPOLE_VERSION_STRING            \
  DIPOLE_STRINGIZE(DIPOLE_VERSION_MAJOR) \
  "." DIPOLE_STRINGIZE(DIPOLE_VERSION_MINOR) "." DIPOLE_STRINGIZE(DIPOLE_VERSION_PATCH)

namespace dipole {
/// The library version as "major.minor.patch".
inline constexpr const char* version_string = DIPOLE_VERSION_STRING;
}  // namespace dipole
