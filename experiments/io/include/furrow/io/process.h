#pragma once
/// \file process.h
/// Child processes (gnuplot, git, ffmpeg) started with an argv list through posix_spawnp: no
/// shell ever sees a string from a file or the command line.

#include <string>
#include <vector>

namespace furrow::io {

struct ProcessResult {
  bool started = false;  ///< false: the program could not be run (not installed)
  int exit_code = -1;    ///< its exit status; -1 if a signal ended it
  std::string out, err;  ///< what it printed on stdout and stderr
  int spawn_error = 0;   ///< when not started: the errno of posix_spawnp (ENOENT, EACCES, ...)
  int signal = 0;        ///< the signal that ended it, or 0
  bool timed_out = false;  ///< it ran past ProcessOptions::timeout_s and was killed (SIGKILL)
};

/// Where and for how long run_process(argv, input, options) runs a program.
struct ProcessOptions {
  /// Working directory of the child ("": furrow's). A relative argv[0] that contains a '/' is
  /// then found from this folder, as the child execs after changing into it.
  std::string cwd;
  /// Wall-clock limit [s] from the spawn; <= 0: none. Past it the child's whole process group is
  /// killed (SIGKILL) and the result says timed_out.
  double timeout_s = 0.0;
};

/// Runs argv[0] (looked up in PATH) with `argv`, writes `input` to its stdin and closes it, and
/// collects stdout and stderr until it exits. Its stdin, stdout and stderr are pipes; it inherits
/// no other descriptor of furrow's (they are opened close-on-exec) and SIGPIPE at its default.
/// Its environment is furrow's without what furrow set for its own rendering
/// (sim::variables_set_for_rendering).
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input = "");

/// The same, in `options.cwd` and under `options.timeout_s`. The child leads a process group of
/// its own (POSIX_SPAWN_SETPGROUP), so that a timeout kills whatever it started too; as a
/// consequence Ctrl-C at the terminal does not reach it (furrow's own handler decides). When the
/// child exits, what is left of its group (background processes that would hold its pipes open)
/// is killed, and what it printed before exiting is returned.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input,
                          const ProcessOptions& options);

/// Whether `program` is an executable file in a folder of PATH.
bool program_installed(const std::string& program);

}  // namespace furrow::io
