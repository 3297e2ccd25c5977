#pragma once
/// \file task_yaml.h
/// Task definitions from models/tasks/<task>.yaml (the format is documented in
/// models/tasks/README.md). Unknown keys are errors; every error names the file, line, key and
/// value, and is a furrow::Error (exit code 2 at the CLI).

#include <string>
#include <vector>

#include "furrow/io/yaml_reader.h"
#include "furrow/sim/task.h"

namespace furrow::io {

/// The four tasks of the paper, in its order of Fig. 9 (T1..T4).
std::vector<std::string> task_names();

/// Loads and validates a task file.
sim::TaskSpec load_task(const std::string& path);

/// A task by name (models/tasks/<name>.yaml), else by file path.
sim::TaskSpec load_task_by_name(const std::string& name_or_path);

/// The `fit:` of a task or suite file at `node`: lwr or ls (dmp::FitMethod).
dmp::FitMethod read_fit(const YamlReader& r, const YAML::Node& node, const std::string& key);

}  // namespace furrow::io
