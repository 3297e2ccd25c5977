#include "furrow/experiments/yaml_reader.h"

#include <cmath>
#include <filesystem>

#include "furrow/experiments/csv.h"
#include "furrow/planner/error.h"

namespace furrow::io {
namespace {

std::string show(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

YamlReader::YamlReader(const std::string& path) : path_(path) {
  if (!io::path_exists(path)) throw Error(path + ": cannot open file (no such file)");
  try {
    root_ = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot read YAML: " + e.msg);
  }
  if (!root_.IsMap()) throw Error(path + ": expected a YAML map at the top level, got " + show(root_));
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& what) const {
  const int line = node.Mark().line;
  throw Error(path_ + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) + ": key '" +
              key + "': " + what);
}

void YamlReader::check_keys(const YAML::Node& node, const std::string& key,
                            const std::set<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, key.empty() ? "(top level)" : key, "expected a map, got " + show(node));
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    if (!allowed.count(name)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, join_key(key, name), "unknown key (expected one of: " + list + ")");
    }
  }
}

YAML::Node YamlReader::child(const YAML::Node& node, const std::string& key,
                             const std::string& name) const {
  const YAML::Node c = node[name];
  if (!c) fail(node, join_key(key, name), "missing");
  return c;
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    fail(node, key, "expected a number, got " + show(node));
  }
  if (!std::isfinite(v)) fail(node, key, "expected a finite number, got " + show(node));
  return v;
}

int YamlReader::integer(const YAML::Node& node, const std::string& key) const {
  int v = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, v)) {
    fail(node, key, "expected an integer, got " + show(node));
  }
  return v;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    fail(node, key, "expected true or false, got " + show(node));
  }
  return v;
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(node, key, "expected a string, got " + show(node));
  return node.Scalar();
}

Eigen::Vector3d YamlReader::vec3(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 3) {
    fail(node, key, "expected a list of 3 numbers [x, y, z], got " + show(node));
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v(i) = number(node[i], key + "[" + std::to_string(i) + "]");
  return v;
}

}  // namespace furrow::io
