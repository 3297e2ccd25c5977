#pragma once
/// \file yaml_reader.h
/// Strict, typed access to YAML documents (task and suite files) with errors that name the
/// file, the line, the key path and the bad value:
///   "models/tasks/seeding.yaml:14: key 'grid.rows': expected a positive integer, got 'five'".

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>

namespace furrow::io {

class YamlReader {
 public:
  /// Parses `path`; throws furrow::Error naming the file (and line) when it is missing or
  /// malformed.
  explicit YamlReader(const std::string& path);

  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }

  /// Throws furrow::Error "<file>:<line>: key '<key>': <what>".
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& what) const;

  /// Every key of the map `node` (at `key`) must be in `allowed`; a non-map fails.
  void check_keys(const YAML::Node& node, const std::string& key,
                  const std::set<std::string>& allowed) const;
  /// The child `name` of map `node` (whose path is `key`); fails when it is missing.
  YAML::Node child(const YAML::Node& node, const std::string& key, const std::string& name) const;

  double number(const YAML::Node& node, const std::string& key) const;
  int integer(const YAML::Node& node, const std::string& key) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  std::string string(const YAML::Node& node, const std::string& key) const;
  /// A sequence of exactly three numbers.
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& key) const;

 private:
  std::string path_;
  YAML::Node root_;
};

/// "a.b" for a non-empty prefix, else "b".
inline std::string join_key(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

}  // namespace furrow::io
