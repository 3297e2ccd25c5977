// A run's identity (suite.h: Fingerprint) and the number of episodes of a suite.
#include <algorithm>
#include <filesystem>

#include "furrow/episode/episode_runner.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/suite/suite.h"
#include "furrow/io/task_yaml.h"

namespace furrow::suite {
namespace {

namespace fs = std::filesystem;

/// "models/tasks/seeding.yaml" for furrow's own files, else the absolute path.
std::string file_key(const std::string& path) {
  const fs::path p = fs::weakly_canonical(path), models = fs::weakly_canonical(FURROW_MODEL_DIR);
  const std::string rel = p.lexically_relative(models).string();
  return "file " + (!rel.empty() && rel.rfind("..", 0) != 0 ? "models/" + rel : p.string());
}

std::string shorten(const std::string& s) { return s.size() > 80 ? s.substr(0, 77) + "..." : s; }

}  // namespace

Fingerprint fingerprint(const SuiteSpec& suite) {
  Fingerprint f;
  for (const auto& [key, value] : suite.document.items()) f.parts["suite." + key] = value;
  f.parts["suite.demo_seeds"] = suite.demo_seeds;  // --seed's, when given
  std::vector<std::string> files = {std::string(FURROW_MODEL_DIR) + "/tiago/tiago.urdf"};
  const auto add_scene = [&](const sim::TaskSpec& t) {
    for (const std::string& file : io::model_files(t.scene)) files.push_back(file);
  };
  for (const std::string& name : suite.tasks) {
    const sim::TaskSpec task = io::load_task(task_file(suite, name));
    if (!suite.task_files.count(name)) {
      files.push_back(task.source);
      add_scene(task);
      continue;
    }
    // one's own task, by where the results' copy has it: a resumed or merged run reads the copy
    for (const auto& [relative, file] : own_task_files(suite, name)) {
      f.parts["file tasks/" + name + "/" + relative] = io::sha256_hex(io::read_text(file));
    }
    for (const std::string& file : io::model_files(task.scene)) {
      if (io::resolves_inside(file, FURROW_MODEL_DIR)) files.push_back(file);  // furrow's scene
    }
  }
  if (std::find(suite.sessions.begin(), suite.sessions.end(), 3) != suite.sessions.end()) {
    const sim::TaskSpec harvesting = io::load_task_by_name("harvesting");
    files.push_back(harvesting.source);
    add_scene(episode::plant_task(harvesting));
  }
  for (const std::string& file : files) f.parts[file_key(file)] = io::sha256_hex(io::read_text(file));
  f.parts["furrow"] = FURROW_VERSION;
  f.hash = io::sha256_hex(f.parts.dump());
  return f;
}

std::string fingerprint_difference(const nlohmann::json& there, const nlohmann::json& here,
                                   const std::string& there_name, const std::string& here_name) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : there.items()) keys.push_back(k);
  for (const auto& [k, v] : here.items()) {
    if (!there.contains(k)) keys.push_back(k);
  }
  std::string out;
  int shown = 0;
  for (const std::string& k : keys) {
    const nlohmann::json a = there.value(k, nlohmann::json()), b = here.value(k, nlohmann::json());
    if (a == b || shown++ >= 3) continue;
    const auto show = [](const nlohmann::json& v) { return v.is_null() ? std::string("(none)") : shorten(v.dump()); };
    out += (out.empty() ? "" : "; ") + k + ": " + show(a) + " " + there_name + ", " + show(b) + " " + here_name;
  }
  if (shown > 3) out += "; and " + std::to_string(shown - 3) + " more";
  return out;
}

long count_episodes(const SuiteSpec& suite) {
  const long targets = suite.targets.empty() ? suite.n_targets() : static_cast<long>(suite.targets.size());
  long methods = 0;  // sessions 2 and 3 (conventional-db at M_i is derived, not run)
  for (const episode::MethodSpec& m : suite.methods) methods += !(m.method == "conventional-db" && m.db_size == 0);
  const long per_task = static_cast<long>(suite.demo_seeds.size() * suite.guards.size());
  long n = 0;
  for (int session : suite.sessions) {
    if (session == 1) n += static_cast<long>(suite.tasks.size()) * per_task * suite.n_targets() * targets;
    if (session == 2) n += static_cast<long>(suite.tasks.size()) * per_task * methods * targets;
    if (session == 3) n += per_task * methods * episode::kPlantFruits;
  }
  return n;
}

}  // namespace furrow::suite
