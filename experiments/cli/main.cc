// furrow: the command-line entry point. Exit codes: 0 success, 1 internal failure,
// 2 bad input (a malformed file, argument or target), 130 interrupted (Ctrl-C), 143 SIGTERM.
#include <cstdio>
#include <exception>

#include "furrow/cli/cli.h"
#include "furrow/render/episode_renderer.h"
#include "furrow/planner/error.h"

int main(int argc, char** argv) {
  CLI::App app{"furrow: a benchmark harness for robot learning by demonstration with DMPs"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every command");
  furrow::cli::add_run_command(app);
  furrow::cli::add_dmp_commands(app);
  furrow::cli::add_scene_commands(app);
  furrow::cli::add_demos_command(app);
  furrow::cli::add_episode_commands(app);
  furrow::cli::add_render_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const furrow::cli::Interrupted& i) {
    return 128 + i.signal;
  } catch (const furrow::Error& e) {
    std::fprintf(stderr, "furrow: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
