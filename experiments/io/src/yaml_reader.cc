#include "furrow/io/yaml_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::io {
namespace {

std::string show(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + printable(node.Scalar()) + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

/// The first key that a map of `node` (at any depth) holds twice, with the path to it.
void check_unique_keys(const YamlReader& r, const YAML::Node& node, const std::string& key) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) check_unique_keys(r, node[i], key + "[" + std::to_string(i) + "]");
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "(a " + show(kv.first) + ")";
      if (!seen.insert(name).second) r.fail(kv.first, join_key(key, printable(name)), "appears twice in the same map");
      check_unique_keys(r, kv.second, join_key(key, printable(name)));
    }
  }
}

}  // namespace

YamlReader::YamlReader(const std::string& path) : path_(path) {
  std::ifstream in = io::open_for_reading(path);
  try {
    root_ = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot read YAML: " + e.msg);
  }
  if (!root_.IsMap()) throw Error(path + ": expected a YAML map at the top level, got " + show(root_));
  check_unique_keys(*this, root_, "");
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
      fail(kv.first, join_key(key, printable(name)), "unknown key (expected one of: " + list + ")");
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

std::string YamlReader::name(const YAML::Node& node, const std::string& key) const {
  const std::string s = string(node, key);
  if (!is_valid_name(s)) fail(node, key, name_problem(s));
  return s;
}

std::uint32_t YamlReader::seed(const YAML::Node& node, const std::string& key) const {
  const std::string s = node.IsScalar() ? node.Scalar() : "";
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v > UINT32_MAX) {
    fail(node, key, "expected a seed, an integer 0..4294967295, got " + show(node));
  }
  return static_cast<std::uint32_t>(v);
}

nlohmann::json normalised(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : node) j[kv.first.Scalar()] = normalised(kv.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const YAML::Node& n : node) j.push_back(normalised(n));
    return j;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string& s = node.Scalar();
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size()) return v;
  return s;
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
