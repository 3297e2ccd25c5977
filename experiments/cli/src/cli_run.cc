// `furrow run`, `furrow merge` and `furrow report`: the suites of models/suites/*.yaml.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "furrow/cli/cli.h"
#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/render/episode_renderer.h"
#include "furrow/suite/suite.h"
#include "furrow/planner/error.h"

namespace furrow::cli {
namespace {

/// "I/N" of --shard.
std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  try {
    size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const int i = std::stoi(text.substr(0, slash), &a);
    const int n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing characters");
    return {i, n};
  } catch (const std::exception&) {
    throw Error("--shard: expected I/N, got '" + text + "'");
  }
}

/// --seed's values: integers 0 .. 2^32 - 1, as written.
std::vector<std::uint64_t> parse_seeds(const std::vector<std::string>& texts) {
  std::vector<std::uint64_t> seeds;
  for (const std::string& t : texts) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v > UINT32_MAX) {
      throw Error("--seed: expected a seed, an integer 0..4294967295, got '" + io::printable(t) + "'");
    }
    if (std::find(seeds.begin(), seeds.end(), v) != seeds.end()) throw Error("--seed: " + t + " is given twice");
    seeds.push_back(v);
  }
  return seeds;
}

/// --jobs: 1 .. 4 x the cores (more threads only cost memory).
int check_jobs(int jobs) {
  const int most = 4 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (jobs < 1 || jobs > most) {
    throw Error("--jobs: expected 1.." + std::to_string(most) + " (4 x the cores), got " + std::to_string(jobs));
  }
  return jobs;
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct RunArgs {
    std::string suite = "paper", out, shard = "1/1", render, quality = "fast", camera, format = "both";
    int jobs = 0;
    std::vector<std::string> seeds;
    bool resume = false, update_baseline = false, force = false, allow_external = false;
  };
  auto o = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a suite of episodes (models/suites/*.yaml; default: paper)");
  run->add_option("suite", o->suite, "Suite name (paper, quick, session2) or YAML file")->capture_default_str();
  run->add_option("--out", o->out, "Output folder (default: results/<suite>)");
  run->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores)");
  run->add_option("--shard", o->shard, "I/N: run the I-th of N deterministic slices")->capture_default_str();
  run->add_option("--seed", o->seeds, "Demonstrator seed(s), instead of the suite's demo_seeds");
  run->add_flag("--resume", o->resume, "Skip the episodes already in the output's journal");
  run->add_flag("--force", o->force, "Write into a non-empty --out that holds no results of furrow's");
  run->add_option("--render", o->render, "none | failures | sample | all (default: the suite's render key)");
  run->add_option("--render-quality", o->quality, "fast (no shadows, no MSAA) | quality")->capture_default_str();
  run->add_option("--camera", o->camera,
                  "A camera of the scenes (front, side, top, back; default: the task's, or one that sees a "
                  "collision)");
  run->add_option("--render-format", o->format,
                  "png (frames) | mp4 (episode.mp4, no frame files) | both; contact sheets always")
      ->capture_default_str();
  run->add_flag("--allow-external", o->allow_external,
                "Run the programs the suite's external methods name (a suite is data until you say so)");
  run->add_flag("--update-baseline", o->update_baseline,
                "Rewrite tests/baselines/<suite>.json from this run's success rates");
  run->callback([o, run] {
    suite::SuiteSpec spec = suite::load_suite(o->suite);
    for (const episode::MethodSpec& m : spec.methods) {
      if (m.method == episode::kExternal && !o->allow_external) {
        throw Error(spec.source + ": external method '" + m.name + "' runs the program '" + io::printable(m.command.front()) +
                    "': a suite's programs run only with --allow-external (read the suite first)");
      }
    }
    episode::allow_external_methods(o->allow_external);
    if (!o->seeds.empty()) spec.demo_seeds = parse_seeds(o->seeds);
    suite::RunOptions ro;
    if (run->count("--out") && o->out.empty()) throw Error("--out: expected a folder, got ''");
    ro.out = o->out.empty() ? "results/" + spec.name : o->out;  // a valid name: it stays under results/
    ro.jobs = run->count("--jobs") ? check_jobs(o->jobs) : 0;
    ro.resume = o->resume;
    ro.force = o->force;
    std::tie(ro.shard, ro.shards) = parse_shard(o->shard);
    if (o->update_baseline && ro.shards > 1) {
      throw Error("--update-baseline: a shard (--shard " + o->shard + ") is not the whole suite; merge the shards, then "
                  "run the whole suite to update the baseline");
    }
    ro.progress_tty = ::isatty(STDERR_FILENO) == 1;
    ro.render = o->render.empty() ? spec.render : o->render;
    render::parse_render_policy(ro.render);  // a bad policy is an error before anything runs
    if (o->quality != "fast" && o->quality != "quality") {
      throw Error("--render-quality: expected fast or quality, got '" + o->quality + "'");
    }
    ro.render_settings.quality = o->quality;
    ro.render_settings.camera = o->camera;
    render::parse_render_format(o->format);  // a bad format is an error before anything runs
    ro.render_settings.format = o->format;
    // inside the results, so that index.html and its renders travel together
    ro.renders_dir = ro.out + "/renders";
    const suite::RunStats st = suite::run(spec, ro);
    std::printf("ran %d episode(s) of suite %s (%d failed) in %.1f s; results in %s\n", st.ran, spec.name.c_str(),
                st.failed, st.wall_s, ro.out.c_str());
    if (st.interrupted) {
      std::printf("interrupted (%s): the finished episodes are in %s/journal.csv; go on with --resume\n",
                  st.signal == SIGTERM ? "SIGTERM" : "Ctrl-C", ro.out.c_str());
      throw Interrupted{st.signal};
    }
    if (st.complete) std::printf("report: %s/report.md\n", ro.out.c_str());
    if (st.complete && ro.render != "none") {
      std::uintmax_t bytes = 0;
      std::error_code ec;
      for (auto it = std::filesystem::recursive_directory_iterator(ro.renders_dir, ec);
           !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec)) bytes += it->file_size(ec);
      }
      std::printf("renders (%.0f s, %.1f MB): %s/index.md; open %s/index.html\n", st.render_s,
                  static_cast<double>(bytes) / 1e6, ro.renders_dir.c_str(), ro.out.c_str());
    } else if (st.complete) {
      std::string seeds;
      for (const std::string& seed : o->seeds) seeds += " --seed " + seed;
      std::printf("renders: none; draw a sample of the episodes with: furrow run %s%s --resume --out %s --render sample\n",
                  o->suite.c_str(), seeds.c_str(), ro.out.c_str());
    }
    if (o->update_baseline) {
      if (!st.complete) throw Error("--update-baseline: the run is not complete (a shard?)");
      // only tests/baselines/<suite>.json, for a suite whose name is valid (load_suite checked it)
      if (!io::is_valid_name(spec.name)) throw Error("--update-baseline: " + io::name_problem(spec.name));
      const std::string baselines =
          (std::filesystem::path(FURROW_MODEL_DIR) / ".." / "tests" / "baselines").lexically_normal().string();
      const std::string path = io::path_under(baselines, spec.name + ".json");
      io::write_file_atomically(path, suite::baseline_from_summary(ro.out + "/summary.json").dump(2) + "\n");
      std::printf("wrote the success-rate baseline %s\n", path.c_str());
    }
  });

  auto report_dir = std::make_shared<std::string>();
  CLI::App* report = app.add_subcommand("report", "Write a finished run's summary, report and plots again");
  report->add_option("dir", *report_dir, "The run's output folder")->required();
  report->callback([report_dir] {
    suite::report(*report_dir);
    std::printf("report: %s/report.md\n", report_dir->c_str());
  });

  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out;
    bool force = false;
  };
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand("merge", "Merge the output folders of a suite's shards");
  merge->add_option("dirs", m->dirs, "Shard output folders")->required();
  merge->add_option("--out", m->out, "Merged output folder")->required();
  merge->add_flag("--force", m->force, "Write into a non-empty --out that holds no results of furrow's");
  merge->callback([m] {
    const suite::SuiteSpec spec = suite::load_suite(m->dirs.front() + "/suite.yaml");
    suite::merge(spec, m->dirs, m->out, m->force);
    std::printf("merged %zu folder(s) of suite %s into %s\n", m->dirs.size(), spec.name.c_str(), m->out.c_str());
  });
}

}  // namespace furrow::cli
