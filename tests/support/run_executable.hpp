// Runs the blunt executable as a user would, for end-to-end tests: stdin is a pipe that stays
// open and never receives a byte, so a program that asks a question waits for an answer; the
// run is killed after a timeout, so such a wait fails the test instead of hanging it.
#pragma once

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace blunt::testing {

struct ExecutableResult {
  int exit_code = -1;     // -1 when it did not exit normally
  bool timed_out = false; // killed after the timeout
  std::string output;     // stdout and stderr together
};

inline ExecutableResult run_executable(const std::vector<std::string>& args,
                                       std::chrono::seconds timeout) {
  int stdin_pipe[2], out_pipe[2];
  if (pipe(stdin_pipe) != 0 || pipe(out_pipe) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(stdin_pipe[0], STDIN_FILENO);
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(out_pipe[1], STDERR_FILENO);
    close(stdin_pipe[1]);
    close(out_pipe[0]);
    std::vector<char*> argv;
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(stdin_pipe[0]); // keep stdin_pipe[1] open: the child's stdin never ends
  close(out_pipe[1]);
  fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
  ExecutableResult r;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  char buffer[4096];
  while (true) {
    for (ssize_t n; (n = read(out_pipe[0], buffer, sizeof buffer)) > 0;)
      r.output.append(buffer, static_cast<size_t>(n));
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (ssize_t n; (n = read(out_pipe[0], buffer, sizeof buffer)) > 0;)
    r.output.append(buffer, static_cast<size_t>(n));
  close(out_pipe[0]);
  close(stdin_pipe[1]);
  if (!r.timed_out && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

} // namespace blunt::testing
