#pragma once
/// \file cli.h
/// The furrow command line: each group of subcommands registers itself on the CLI11 app.
/// Commands throw furrow::Error for bad input; main() prints it and exits with code 2.

#include <CLI/CLI.hpp>
#include <string>

#include "furrow/planner/dmp.h"

namespace furrow::cli {

/// `furrow dmp fit|rollout|generalize`: DMPs on the user's own CSV data.
void add_dmp_commands(CLI::App& app);
/// The value of a `--fit` option (lwr or ls); throws furrow::Error naming --fit.
dmp::FitMethod fit_option(const std::string& value);

/// `furrow scene render`: a task scene at home, as a PNG.
void add_scene_commands(CLI::App& app);
/// A scene name (models/scenes/<name>.xml) or a path to an MJCF file; throws furrow::Error.
std::string resolve_scene(const std::string& scene);

/// `furrow demos`: the simulated demonstrator's recordings of a task.
void add_demos_command(CLI::App& app);

/// `furrow plan` and `furrow episode`: one method at one target.
void add_episode_commands(CLI::App& app);

/// `furrow run`: the main job; `furrow merge` and `furrow report`.
void add_run_command(CLI::App& app);

/// Thrown by a command that Ctrl-C or SIGTERM stopped after keeping what finished: exit code
/// 128 + the signal (130 for Ctrl-C, 143 for SIGTERM).
struct Interrupted {
  int signal = 2;
};

/// Prints "furrow: warning: <text>" on stderr.
void warn(const std::string& text);

}  // namespace furrow::cli
