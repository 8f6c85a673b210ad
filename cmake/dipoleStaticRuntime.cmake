# Links the apps' C++ runtime (libstdc++, libgcc) statically: the dynamic loader then maps and
# relocates two libraries (libc, libm) instead of four, which takes ~0.9 ms off each app's
# start-up (docs/benchmarks/2026-12-16-startup.md). glibc stays shared: a fully static app would
# start ~0.3 ms sooner but not get glibc's fixes from the system's updates.
#
# dipole_use_static_runtime(<target>...) adds the flags to each target when the option is on,
# the build is neither sanitized nor static already, and the toolchain links them. Not for the
# library target nor the Python module: a shared object with its own libstdc++ would not share
# the runtime's state (exceptions, type_info, locale) with the interpreter's other extensions,
# and that is not shown safe.
include_guard(GLOBAL)
include(CheckCXXSourceCompiles)
find_package(Threads REQUIRED)

option(DIPOLE_STATIC_RUNTIME
  "Link the apps with -static-libstdc++ -static-libgcc (not under sanitizers)" ON)

set(_dipole_static_runtime_flags -static-libstdc++ -static-libgcc)
# The flags dipole_use_static_runtime adds: none until the checks below pass.
set_property(GLOBAL PROPERTY DIPOLE_STATIC_RUNTIME_FLAGS "")

if(DIPOLE_STATIC_RUNTIME)
  # ASan intercepts libstdc++'s __cxa_throw through the dynamic symbol table to unpoison the
  # frames a throw unwinds; calls inside a static libstdc++ can bypass it, which leaves stale
  # poison (false reports, or ASan's own CHECK failures, at a later call). So any -fsanitize in the
  # flags turns the option off, whichever preset, command line or CXXFLAGS/LDFLAGS put it there.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _dipole_bt)
  set(_dipole_all_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_dipole_bt}} \
${CMAKE_EXE_LINKER_FLAGS} ${CMAKE_EXE_LINKER_FLAGS_${_dipole_bt}}")
  if(_dipole_all_flags MATCHES "-fsanitize=")
    message(STATUS "DIPOLE_STATIC_RUNTIME: off, the flags have -fsanitize (the apps link the "
      "shared libstdc++ the sanitizer runtime intercepts)")
  elseif(_dipole_all_flags MATCHES "(^| )-static(-pie)?( |$)")
    # Already static; and GCC 12 links -static-pie with -static-libstdc++ into a program that
    # crashes in _start.
    message(STATUS "DIPOLE_STATIC_RUNTIME: off, the linker flags already link statically")
  else()
    # A program that throws and uses std::thread, linked with the flags: fails where the
    # toolchain has no libstdc++.a / libgcc_eh.a (or does not know the flags).
    set(CMAKE_REQUIRED_LINK_OPTIONS ${_dipole_static_runtime_flags})
    set(CMAKE_REQUIRED_LIBRARIES Threads::Threads)
    set(CMAKE_REQUIRED_QUIET ON)
    check_cxx_source_compiles([[
      #include <stdexcept>
      #include <string>
      #include <thread>
      int main(int argc, char**) {
        int n = 0;
        std::thread t([&] { n = argc; });
        t.join();
        try { throw std::runtime_error(std::to_string(n)); } catch (const std::exception&) {}
        return 0;
      }]] DIPOLE_HAVE_STATIC_RUNTIME)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    unset(CMAKE_REQUIRED_LIBRARIES)
    unset(CMAKE_REQUIRED_QUIET)
    if(DIPOLE_HAVE_STATIC_RUNTIME)
      set_property(GLOBAL PROPERTY DIPOLE_STATIC_RUNTIME_FLAGS ${_dipole_static_runtime_flags})
      message(STATUS "DIPOLE_STATIC_RUNTIME: the apps link libstdc++ and libgcc statically")
    else()
      message(STATUS "DIPOLE_STATIC_RUNTIME: off, ${CMAKE_CXX_COMPILER_ID} does not link "
        "-static-libstdc++ -static-libgcc here (no libstdc++.a?); the apps link them shared")
    endif()
  endif()
endif()

function(dipole_use_static_runtime)
  get_property(_flags GLOBAL PROPERTY DIPOLE_STATIC_RUNTIME_FLAGS)
  foreach(_target IN LISTS ARGN)
    target_link_options(${_target} PRIVATE ${_flags})
  endforeach()
endfunction()
