// A helper program started in the background with extra environment, its standard
// output read line by line, killable at any moment (the editor as a child process).
#pragma once

#include <csignal>
#include <poll.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace ctab::test {

class Child {
 public:
  Child(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> argv, envp;
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (char** e = environ; *e; ++e)
      envp.push_back(*e);
    for (const auto& e : env)
      envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0) kill();
    if (out_ >= 0) ::close(out_);
  }
  /// Waits (up to timeoutMs) for a line of stdout that starts with `prefix`.
  bool waitFor(const std::string& prefix, int timeoutMs) {
    std::string buffer;
    for (int waited = 0; waited < timeoutMs;) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) {
        waited += 100;
        continue;
      }
      char c;
      if (::read(out_, &c, 1) != 1) return false;
      if (c != '\n') {
        buffer += c;
        continue;
      }
      if (buffer.rfind(prefix, 0) == 0) {
        line_ = buffer;
        return true;
      }
      buffer.clear();
    }
    return false;
  }
  /// The line waitFor() last matched.
  const std::string& line() const { return line_; }
  void kill() {
    ::kill(pid_, SIGKILL);
    int status;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string line_;
};

}  // namespace ctab::test
