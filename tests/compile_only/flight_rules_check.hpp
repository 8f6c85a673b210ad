#pragma once
// Included LAST by every flight_rules*.cpp, after the core headers under test: the build fails
// unless the translation unit is under flight-software rules (-fno-exceptions, EIGEN_NO_IO;
// docs/style.md, point 10) and none of the headers before it pulled in <iostream>.
#ifndef EIGEN_NO_IO
#error "this TU must be built with EIGEN_NO_IO"
#endif
#if defined(_GLIBCXX_IOSTREAM) || defined(_LIBCPP_IOSTREAM)
#error "a core header included <iostream>"
#endif
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "this TU must be built with -fno-exceptions"
#endif
