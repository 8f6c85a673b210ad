// dipole::io::read_text_file (dipole/io/text_file.hpp), the whole-file read in front of the GP,
// EOP, leap-second and coefficient readers: every byte kept, the size bounded, and the failures
// told apart.

#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // rmdir

#include <cstdio>
#include <string>

#include "dipole/io/text_file.hpp"
#include "support/catch.hpp"
#include "support/text_file.hpp"

TEST_CASE("read_text_file: every byte, NUL and CR included, its bound and its failures") {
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

  // The bound: a file of exactly max_bytes is read, one byte more is refused, nothing kept.
  dipole::test::write_text(path, std::string(100, 'x'));
  REQUIRE(dipole::io::read_text_file(path, text, why, 100));
  CHECK(text.size() == 100);
  CHECK_FALSE(dipole::io::read_text_file(path, text, why, 99));
  CHECK(why == path + ": larger than 99 bytes; allowed: a text file of at most that");
  CHECK(text.empty());
  // An endless device is bounded too (the default bound is 1 GiB: a small one here).
  CHECK_FALSE(dipole::io::read_text_file("/dev/zero", text, why, 200000));
  CHECK(why == "/dev/zero: larger than 200000 bytes; allowed: a text file of at most that");
  // A NUL byte would cut the path short at c_str() and open another file: refused.
  CHECK_FALSE(dipole::io::read_text_file(path + std::string(1, '\0') + "x", text, why));
  CHECK(why == "a path with a NUL byte; allowed: a file path");

  CHECK_FALSE(dipole::io::read_text_file(path + ".absent", text, why));
  CHECK(why == path + ".absent: cannot open");
  // A directory opens on Linux and fails on the first read (EISDIR).
  CHECK_FALSE(dipole::io::read_text_file(dir, text, why));
  CHECK(why == dir + ": read error");
  std::remove(path.c_str());
  rmdir(d);
}
