// dipole::io::read_text_file (dipole/io/text_file.hpp), the whole-file read in front of the GP,
// EOP, leap-second and coefficient readers: every byte kept, and the two failures told apart.

#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // rmdir

#include <cstdio>
#include <string>

#include "dipole/io/text_file.hpp"
#include "support/catch.hpp"
#include "support/text_file.hpp"

TEST_CASE("read_text_file: every byte, NUL and CR included, and its two failures") {
  char d[] = "/tmp/dipole_text_file_XXXXXX";
  REQUIRE(mkdtemp(d) != nullptr);
  const std::string dir = d;
  const std::string path = dir + "/read_text_file.bin";
  const std::string bytes("line 1\r\n\0 after a NUL\n\xff no final newline", 40);
  dipole::test::write_text(path, bytes);
  std::string text = "left from before", why;
  REQUIRE(dipole::io::read_text_file(path, text, why));
  CHECK(text == bytes);  // replaced, not appended to

  dipole::test::write_text(path, "");
  REQUIRE(dipole::io::read_text_file(path, text, why));
  CHECK(text.empty());

  CHECK_FALSE(dipole::io::read_text_file(path + ".absent", text, why));
  CHECK(why == path + ".absent: cannot open");
  // A directory opens on Linux and fails on the first read (EISDIR).
  CHECK_FALSE(dipole::io::read_text_file(dir, text, why));
  CHECK(why == dir + ": read error");
  std::remove(path.c_str());
  rmdir(d);
}
