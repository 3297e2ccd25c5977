#pragma once
/// \file yaml_reader.h
/// Strict, typed access to YAML documents (task and suite files) with errors that name the
/// file, the line, the key path and the bad value:
///   "models/tasks/seeding.yaml:14: key 'grid.rows': expected a positive integer, got 'five'".

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <cstdint>
#include <set>
#include <string>

namespace furrow::io {

class YamlReader {
 public:
  /// Parses `path`; throws furrow::Error naming the file (and line) when it is missing or
  /// malformed, or when a map holds a key twice (YAML takes the first, silently).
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
  /// A name of a suite, task, method or segment (io::is_valid_name): it becomes part of paths.
  std::string name(const YAML::Node& node, const std::string& key) const;
  /// A demonstrator seed: an integer 0 .. 2^32 - 1, kept as written.
  std::uint32_t seed(const YAML::Node& node, const std::string& key) const;
  /// A sequence of exactly three numbers.
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& key) const;

 private:
  std::string path_;
  YAML::Node root_;
};

/// A YAML document as JSON, normalised: no comments or layout, map keys sorted, integer scalars
/// as numbers and every other scalar as its text.
nlohmann::json normalised(const YAML::Node& node);

/// "a.b" for a non-empty prefix, else "b".
inline std::string join_key(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

}  // namespace furrow::io
