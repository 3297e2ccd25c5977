#include "furrow/io/dmp_json.h"

#include <fstream>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"

namespace furrow::io {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "furrow-dmp";
constexpr int kVersion = 1;

json vector_to_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

json quat_to_json(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

/// Typed field access with errors that name the source, the field path and the value.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(source_ + ": field '" + field + "': " + what);
  }
  const json& at(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object, got " + obj.dump());
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing");
    return *it;
  }
  double number(const json& obj, const std::string& key, const std::string& path = "") const {
    const json& v = at(obj, key, path);
    if (!v.is_number()) fail(path.empty() ? key : path + "." + key, "expected a number, got " + v.dump());
    return v.get<double>();
  }
  std::string string(const json& obj, const std::string& key) const {
    const json& v = at(obj, key, "");
    if (!v.is_string()) fail(key, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }
  Eigen::VectorXd vector(const json& v, const std::string& field, Eigen::Index expected) const {
    if (!v.is_array()) fail(field, "expected an array of numbers, got " + v.dump());
    if (expected >= 0 && static_cast<Eigen::Index>(v.size()) != expected) {
      fail(field, "expected " + std::to_string(expected) + " values, got " + std::to_string(v.size()));
    }
    Eigen::VectorXd out(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) fail(field + "[" + std::to_string(i) + "]", "expected a number, got " + v[i].dump());
      out(static_cast<Eigen::Index>(i)) = v[i].get<double>();
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

json dmp_to_json(const dmp::DmpParams& p) {
  json out;
  out["format"] = kFormat;
  out["version"] = kVersion;
  out["formulation"] = dmp::to_string(p.formulation);
  out["alpha_y"] = p.alpha_y;
  out["beta_y"] = p.beta_y;
  out["alpha_x"] = p.alpha_x;
  out["tau"] = p.tau;
  out["dt"] = p.dt;
  out["kernels"] = {{"centers", vector_to_json(p.basis.centers)},
                    {"widths", vector_to_json(p.basis.widths)}};
  json dofs = json::array();
  for (int d = 0; d < p.n_dofs(); ++d) {
    dofs.push_back({{"name", p.dof_names[d]},
                    {"y0", p.y0(d)},
                    {"g", p.g(d)},
                    {"weights", vector_to_json(p.weights.row(d).transpose())}});
  }
  out["dofs"] = dofs;
  if (p.has_orientation()) {
    json w = json::array();
    for (int r = 0; r < 3; ++r) w.push_back(vector_to_json(p.orientation_weights.row(r).transpose()));
    out["orientation"] = {{"column", p.orientation_column},
                          {"q0", quat_to_json(p.q0)},
                          {"qg", quat_to_json(p.qg)},
                          {"e0", vector_to_json(p.orientation_e0)},
                          {"weights", w}};
  }
  return out;
}

dmp::DmpParams dmp_from_json(const json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) throw Error(source + ": expected a JSON object, got " + j.type_name());
  const std::string format = r.string(j, "format");
  if (format != kFormat) r.fail("format", "expected \"" + std::string(kFormat) + "\", got " + json(format).dump());
  if (r.number(j, "version") != kVersion) {
    r.fail("version", "expected " + std::to_string(kVersion) + ", got " + j.at("version").dump());
  }
  dmp::DmpParams p;
  const std::string formulation = r.string(j, "formulation");
  try {
    p.formulation = dmp::parse_formulation(formulation);
  } catch (const Error&) {
    r.fail("formulation", "expected \"ijspeert\", \"relative\" or \"pastor2009\", got " + json(formulation).dump());
  }
  p.alpha_y = r.number(j, "alpha_y");
  p.beta_y = r.number(j, "beta_y");
  p.alpha_x = r.number(j, "alpha_x");
  p.tau = r.number(j, "tau");
  p.dt = r.number(j, "dt");
  const json& kernels = r.at(j, "kernels", "");
  p.basis.centers = r.vector(r.at(kernels, "centers", "kernels"), "kernels.centers", -1);
  p.basis.widths = r.vector(r.at(kernels, "widths", "kernels"), "kernels.widths", p.basis.centers.size());
  const Eigen::Index n_basis = p.basis.centers.size();

  const json& dofs = r.at(j, "dofs", "");
  if (!dofs.is_array() || dofs.empty()) r.fail("dofs", "expected a non-empty array");
  const int n = static_cast<int>(dofs.size());
  p.y0.resize(n);
  p.g.resize(n);
  p.weights.resize(n, n_basis);
  for (int d = 0; d < n; ++d) {
    const std::string path = "dofs[" + std::to_string(d) + "]";
    const json& name = r.at(dofs[d], "name", path);
    if (!name.is_string()) r.fail(path + ".name", "expected a string, got " + name.dump());
    p.dof_names.push_back(name.get<std::string>());
    p.y0(d) = r.number(dofs[d], "y0", path);
    p.g(d) = r.number(dofs[d], "g", path);
    p.weights.row(d) = r.vector(r.at(dofs[d], "weights", path), path + ".weights", n_basis).transpose();
  }
  if (j.contains("orientation")) {
    const json& o = j.at("orientation");
    const json& column = r.at(o, "column", "orientation");
    if (!column.is_number_integer()) r.fail("orientation.column", "expected an integer, got " + column.dump());
    p.orientation_column = column.get<int>();
    if (p.orientation_column < 0 || p.orientation_column > n) {
      r.fail("orientation.column", "expected 0.." + std::to_string(n) + ", got " + column.dump());
    }
    const Eigen::VectorXd q0 = r.vector(r.at(o, "q0", "orientation"), "orientation.q0", 4);
    const Eigen::VectorXd qg = r.vector(r.at(o, "qg", "orientation"), "orientation.qg", 4);
    p.q0 = Eigen::Quaterniond(q0(0), q0(1), q0(2), q0(3));
    p.qg = Eigen::Quaterniond(qg(0), qg(1), qg(2), qg(3));
    p.orientation_e0 = r.vector(r.at(o, "e0", "orientation"), "orientation.e0", 3);
    const json& w = r.at(o, "weights", "orientation");
    if (!w.is_array() || w.size() != 3) r.fail("orientation.weights", "expected 3 rows");
    p.orientation_weights.resize(3, n_basis);
    for (int row = 0; row < 3; ++row) {
      p.orientation_weights.row(row) =
          r.vector(w[row], "orientation.weights[" + std::to_string(row) + "]", n_basis).transpose();
    }
  }
  try {
    p.validate();
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
  return p;
}

void save_dmp(const std::string& path, const dmp::DmpParams& params) {
  write_file_atomically(path, dmp_to_json(params).dump(2) + "\n");
}

dmp::DmpParams load_dmp(const std::string& path) {
  std::ifstream in = open_for_reading(path);
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    throw Error(path + ": malformed JSON (" + e.what() + ")");
  }
  return dmp_from_json(j, path);
}

}  // namespace furrow::io
