#include "furrow/io/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <string_view>

#include "furrow/io/csv.h"
#include "furrow/sim/render.h"

extern char** environ;

namespace furrow::io {

namespace {

/// Kills the group that `pid` leads, and `pid` itself (should it not have become a leader).
void kill_group(pid_t pid) {
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
}

/// furrow's environment as the user gave it: without what furrow set for its own rendering.
std::vector<char*> child_environment() {
  const std::vector<std::string> own = sim::variables_set_for_rendering();
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    const std::string_view entry(*e);
    const bool furrows = std::any_of(own.begin(), own.end(), [&](const std::string& name) {
      return entry.size() > name.size() && entry.compare(0, name.size(), name) == 0 && entry[name.size()] == '=';
    });
    if (!furrows) env.push_back(*e);
  }
  env.push_back(nullptr);
  return env;
}

/// run_process's body. `options` null: the historical behaviour (furrow's process group, no
/// timeout, done when the child's stdout and stderr are closed).
ProcessResult run(const std::vector<std::string>& argv, const std::string& input, const ProcessOptions* options) {
  // a child that stops reading its stdin must be an error (EPIPE), never kill furrow
  static std::once_flag once;
  std::call_once(once, [] { ::signal(SIGPIPE, SIG_IGN); });
  ProcessResult result;
  if (argv.empty()) {
    result.spawn_error = EINVAL;
    return result;
  }
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0) {
    result.spawn_error = errno;
    return result;
  }
  if (::pipe2(out, O_CLOEXEC) != 0) {
    result.spawn_error = errno;
    ::close(in[0]), ::close(in[1]);
    return result;
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    result.spawn_error = errno;
    for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);  // dup2 clears close-on-exec
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  if (options && !options->cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, options->cwd.c_str());
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int s : {SIGPIPE, SIGINT, SIGTERM}) sigaddset(&defaults, s);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  short flags = POSIX_SPAWN_SETSIGDEF;
  if (options) {
    posix_spawnattr_setpgroup(&attr, 0);  // a group of its own, led by the child
    flags |= POSIX_SPAWN_SETPGROUP;
  }
  posix_spawnattr_setflags(&attr, flags);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const auto start = std::chrono::steady_clock::now();
  std::vector<char*> env = child_environment();
  const int rc = ::posix_spawnp(&pid, args[0], &actions, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  for (int fd : {in[0], out[1], err[1]}) ::close(fd);
  if (rc != 0) {
    result.spawn_error = rc;
    for (int fd : {in[1], out[0], err[0]}) ::close(fd);
    return result;
  }
  result.started = true;
  const bool limited = options && options->timeout_s > 0.0;
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(limited ? options->timeout_s : 0.0));
  // with options: the child's exit ends the collection, not only the end of its pipes
  // (the system call itself: glibc 2.36's <sys/pidfd.h> lacks extern "C"); -1 where the kernel
  // has none: then the pipes' end ends it, as without options
  const int exited = options ? static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)) : -1;
  if (options) {
    ::fcntl(out[0], F_SETFL, O_NONBLOCK);
    ::fcntl(err[0], F_SETFL, O_NONBLOCK);
  }
  // feed stdin and drain stdout and stderr together, so that no pipe fills up and blocks
  ::fcntl(in[1], F_SETFL, O_NONBLOCK);
  size_t written = 0;
  if (input.empty()) ::close(in[1]), in[1] = -1;
  pollfd fds[4] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}, {in[1], POLLOUT, 0}, {exited, POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  // reads what is there; `drain`: until the pipe is empty (non-blocking) or closed
  const auto read_from = [&](int i, bool drain) {
    int reads = 0;  // a drain stops after 16 MiB (something outside the group still writing)
    do {
      char buf[65536];
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, size_t(n));
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        if (n == 0 || errno != EAGAIN) ::close(fds[i].fd), fds[i].fd = -1;
        return;
      }
    } while (drain && ++reads < 256);
  };
  // until both pipes are closed, and with options, until the child has exited (it may close its
  // pipes and run on) or its time is up
  while (fds[0].fd >= 0 || fds[1].fd >= 0 || fds[3].fd >= 0) {
    int wait_ms = -1;
    if (limited) {
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) {
        kill_group(pid);
        result.timed_out = true;
        break;
      }
      const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
      wait_ms = static_cast<int>(std::min<decltype(left_ms)>(left_ms, 3600 * 1000));  // poll's int
    }
    if (::poll(fds, 4, wait_ms) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd >= 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) read_from(i, false);
    }
    if (fds[2].fd >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(fds[2].fd, input.data() + written, input.size() - written);
      if (n > 0) written += size_t(n);
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) {
        ::close(fds[2].fd);  // done, or the child stopped reading (EPIPE)
        fds[2].fd = -1;
      }
    }
    if (fds[3].fd >= 0 && (fds[3].revents & POLLIN)) {
      // it exited (a zombie until waited for, so its group id is still its own): what it wrote
      // is in the pipes; anything it left running in its group goes
      kill_group(pid);
      break;
    }
  }
  // with options (non-blocking pipes): what is left in them after the exit or the kill
  for (int i = 0; i < 2; ++i) {
    if (fds[i].fd >= 0 && options) read_from(i, true);
  }
  for (const pollfd& p : fds) {
    if (p.fd >= 0) ::close(p.fd);
  }
  int status = 0;
  // no pidfd (an old kernel), the pipes closed, the child perhaps still running: its time holds
  while (limited && exited < 0 && !result.timed_out && ::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= deadline) {
      kill_group(pid);
      result.timed_out = true;
    }
    ::usleep(2000);
  }
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return result;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input) {
  return run(argv, input, nullptr);
}

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input,
                          const ProcessOptions& options) {
  return run(argv, input, &options);
}

bool program_installed(const std::string& program) {
  const char* path = std::getenv("PATH");
  for (const std::string& dir : split(path ? path : "/usr/bin:/bin", ':')) {
    const std::string file = (dir.empty() ? "." : dir) + "/" + program;
    if (::access(file.c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace furrow::io
