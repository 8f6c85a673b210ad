#pragma once
// What every app prints about itself: --help generated from its flag table (so the ranges and
// defaults it states are the ones the parser enforces), --version, and the one-line errors.
// One routine for all the apps, so they spell and check these the same way.

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/flag_parser.hpp"

namespace dipole::io {

/// What an app says of itself around its flag table.
struct app_info {
  std::string program;   ///< "dipole-csv": the first word of every message
  std::string synopsis;  ///< what follows the program name on the Usage line
  std::string about;     ///< paragraphs between the Usage line and the options
  std::string epilogue;  ///< after the options: examples, exit status
  std::string version;   ///< the --version line, without its newline
};

namespace detail {
constexpr std::size_t help_width = 96;        ///< no help line is longer
constexpr std::size_t help_text_column = 24;  ///< where a flag's description starts

/// Appends `text` word by word, wrapped at help_width, continuation lines indented by
/// `indent`. `column` is where the first word goes. A range ("1 <= N <= 13") is never split.
void append_wrapped(std::string& out, std::string_view text, std::size_t column,
                    std::size_t indent);

/// One entry of the options list: "  -o, --output FILE    what it does; allowed [default]".
void append_flag_help(std::string& out, const std::string& names, const std::string& what);
}  // namespace detail

/// The --help text of an app: the Usage line, `about`, every flag of the table under its
/// section (its meaning, what it allows, its default), -h/--help and --version, the rule for
/// repeated flags, then `epilogue`.
std::string help_text(const app_info& app, const std::vector<flag>& flags);

/// Writes all of `text` to `fd`; 0, or the errno of the failed write.
int write_all(int fd, std::string_view text) noexcept;

/// A bad command line: "program: message" on standard error, and the status for it (2).
inline int usage_error(const app_info& app, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", app.program.c_str(), message.c_str());
  return 2;
}

/// Writes `text` (help or version) to standard output: 0, or 1 with a message if it cannot be
/// written (a full disk); a closed pipe gives 128 + SIGPIPE quietly, as the apps' data output
/// does (or SIGPIPE itself ends the process, where it is not ignored).
int print_to_stdout(const app_info& app, std::string_view text);

/// What main() does with a parse outcome: for help, version or an error, the exit status after
/// printing it; -1 when the app should run.
int finish_parse(const parse_outcome& outcome, const app_info& app, const std::vector<flag>& flags);

}  // namespace dipole::io
