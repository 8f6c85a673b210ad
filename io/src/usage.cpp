// The definitions of usage.hpp's functions, compiled once into dipole::io.
#include "dipole/io/usage.hpp"

namespace dipole::io {

namespace detail {

void append_wrapped(std::string& out, std::string_view text, std::size_t column,
                    std::size_t indent) {
  auto is_relation = [](std::string_view w) { return w == "<" || w == "<=" || w == "="; };
  std::vector<std::string> chunks;  // words, with each range glued into one
  bool glue_next = false;
  while (!text.empty()) {
    const std::size_t space = text.find(' ');
    const std::string_view word = text.substr(0, space);
    text = space == std::string_view::npos ? std::string_view() : text.substr(space + 1);
    if (word.empty()) continue;
    if (!chunks.empty() && (glue_next || is_relation(word))) {
      chunks.back() += " " + std::string(word);
    } else {
      chunks.emplace_back(word);
    }
    glue_next = is_relation(word);
  }
  std::size_t at = column;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    if (k > 0 && at + 1 + chunks[k].size() > help_width) {
      out += '\n';
      out.append(indent, ' ');
      at = indent;
    } else if (k > 0) {
      out += ' ';
      ++at;
    }
    out += chunks[k];
    at += chunks[k].size();
  }
  out += '\n';
}

void append_flag_help(std::string& out, const std::string& names, const std::string& what) {
  out += "  " + names;
  std::size_t column = 2 + names.size();
  if (column + 1 >= help_text_column) {  // no room: the text starts on the next line
    out += '\n';
    out.append(help_text_column, ' ');
  } else {
    out.append(help_text_column - column, ' ');
  }
  append_wrapped(out, what, help_text_column, help_text_column);
}

}  // namespace detail

}  // namespace dipole::io

namespace dipole::io {

std::string help_text(const app_info& app, const std::vector<flag>& flags) {
  std::string out = "Usage: " + app.program + " " + app.synopsis + "\n";
  out += app.about;
  const std::string* section = nullptr;
  for (const flag& f : flags) {
    if (!section || f.section != *section) {
      out += "\n" + (f.section.empty() ? std::string("Options") : f.section) + ":\n";
      section = &f.section;
    }
    std::string names = f.short_name.empty() ? f.name : f.short_name + ", " + f.name;
    if (f.takes_value) names += " " + f.value_name;
    std::string what = f.description;
    if (f.takes_value) what += (what.empty() ? "" : "; ") + f.allowed;
    if (!f.default_text.empty()) what += " [" + f.default_text + "]";
    detail::append_flag_help(out, names, what);
  }
  out += "\nHelp:\n";
  detail::append_flag_help(out, "-h, --help", "this text");
  detail::append_flag_help(out, "--version", "the version");
  out += "\n";
  detail::append_wrapped(out,
                         "[X] is the default. Each option may be given once: a repeated option "
                         "is an error, not \"the last one wins\".",
                         0, 0);
  if (!app.epilogue.empty()) out += "\n" + app.epilogue;
  return out;
}

int write_all(int fd, std::string_view text) noexcept {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    done += std::size_t(n);
  }
  return 0;
}

int print_to_stdout(const app_info& app, std::string_view text) {
  const int err = write_all(STDOUT_FILENO, text);
  if (err == 0) return 0;
  if (err == EPIPE) return 128 + SIGPIPE;
  std::fprintf(stderr, "%s: cannot write standard output: %s\n", app.program.c_str(),
               std::strerror(err));
  return 1;
}

int finish_parse(const parse_outcome& outcome, const app_info& app,
                 const std::vector<flag>& flags) {
  switch (outcome.status) {
    case parse_status::help: return print_to_stdout(app, help_text(app, flags));
    case parse_status::version: return print_to_stdout(app, app.version + "\n");
    case parse_status::error: return usage_error(app, outcome.message);
    case parse_status::run: break;
  }
  return -1;
}

}  // namespace dipole::io
