#pragma once
// Runs a program with arguments (and optional standard input), capturing its exit status,
// standard output and standard error. POSIX only; for testing the apps as tools.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

namespace dipole::test {

struct process_result {
  int status = -1;  ///< exit code, or 128 + signal number if killed by a signal
  std::string out;  ///< everything written to standard output
  std::string err;  ///< everything written to standard error
};

/// Runs `program` with `args` in `cwd` (empty: the current directory). `input` is fed to
/// standard input, which is then closed. If `max_out` is set, standard output is closed after
/// that many bytes, as `head -c` would.
inline process_result run_process(const std::string& program, const std::vector<std::string>& args,
                                  const std::string& input = {}, const std::string& cwd = {},
                                  std::size_t max_out = std::string::npos) {
  int in_pipe[2], out_pipe[2], err_pipe[2];
  if (pipe(in_pipe) || pipe(out_pipe) || pipe(err_pipe)) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(in_pipe[0], 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
      close(fd);
    signal(SIGPIPE, SIG_DFL);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  close(in_pipe[0]);
  close(out_pipe[1]);
  close(err_pipe[1]);
  // Feed the input before reading; inputs in tests are small enough for the pipe buffer
  // plus the child's own reading.
  signal(SIGPIPE, SIG_IGN);
  std::size_t fed = 0;
  while (fed < input.size()) {
    const ssize_t n = write(in_pipe[1], input.data() + fed, input.size() - fed);
    if (n <= 0) break;
    fed += std::size_t(n);
  }
  close(in_pipe[1]);

  process_result r;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  int open_fds = 2;
  char buf[65536];
  while (open_fds > 0) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n <= 0) {
        close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
        continue;
      }
      std::string& dst = k == 0 ? r.out : r.err;
      dst.append(buf, std::size_t(n));
      if (k == 0 && r.out.size() >= max_out) {
        r.out.resize(max_out);
        close(fds[0].fd);
        fds[0].fd = -1;
        --open_fds;
      }
    }
  }
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  return r;
}

}  // namespace dipole::test
