#include "furrow/io/model_check.h"

#include <mujoco/mjxmacro.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <type_traits>

#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/planner/error.h"
#include "furrow/sim/model.h"

namespace furrow::io {
namespace {

namespace fs = std::filesystem;

/// Whether `path` (existing or not) resolves, symbolic links followed, inside `root`.
bool within(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec), r = fs::weakly_canonical(root, ec);
  const auto [end, ignored] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
  return end == r.end() || (std::next(end) == r.end() && end->empty());  // a root ending in '/'
}

/// The line of byte `at` of `text`.
int line_of(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

/// `text` with its XML comments blanked out (their newlines kept, for line numbers): comments
/// hold no attributes (tiago_body.xml shows an <include> in one).
std::string without_comments(std::string text) {
  for (size_t a = text.find("<!--"); a != std::string::npos; a = text.find("<!--", a)) {
    const size_t b = std::min(text.size(), text.find("-->", a + 4) == std::string::npos ? text.size() : text.find("-->", a + 4) + 3);
    for (size_t i = a; i < b; ++i) {
      if (text[i] != '\n') text[i] = ' ';
    }
    a = b;
  }
  return text;
}

/// False when every whitespace-separated word of `value` is a number and one of them is a NaN
/// or an infinity (a numeric attribute that is not finite); true otherwise.
bool finite_numbers(const std::string& value) {
  std::istringstream words(value);
  bool finite = true;
  for (std::string w; words >> w;) {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size()) return true;  // not a number: not a numeric attribute
    finite = finite && std::isfinite(v);
  }
  return finite;
}

/// Where MuJoCo 2.2 reads a mesh's, height field's or skin's file (meshdir) and a texture's
/// (texturedir), against the main file's folder (2.2 has no assetdir).
struct AssetDirs {
  fs::path mesh, texture;
};

void collect(const fs::path& file, const fs::path& main_dir, AssetDirs& dirs, std::vector<std::string>& files) {
  if (std::find(files.begin(), files.end(), file.string()) != files.end()) return;  // an include cycle
  files.push_back(file.string());
  if (files.size() > 1000) throw Error(file.string() + ": more than 1000 files included");
  const std::string text = without_comments(read_text(file.string()));
  static const std::regex element("<\\s*([A-Za-z_][\\w.-]*)([^>]*)>");
  static const std::regex attribute("([A-Za-z_][\\w.-]*)\\s*=\\s*(\"([^\"]*)\"|'([^']*)')");
  struct Attribute {
    std::string element, name, value;
    size_t at;
  };
  std::vector<Attribute> paths;
  for (std::sregex_iterator e(text.begin(), text.end(), element), end; e != end; ++e) {
    const std::string attrs = (*e)[2].str();
    for (std::sregex_iterator a(attrs.begin(), attrs.end(), attribute); a != end; ++a) {
      const Attribute at{(*e)[1].str(), (*a)[1].str(), (*a)[3].matched ? (*a)[3].str() : (*a)[4].str(),
                         static_cast<size_t>(e->position())};
      if (at.name == "file" || at.name == "meshdir" || at.name == "texturedir" || at.name == "assetdir") {
        paths.push_back(at);
      } else if (at.name != "name" && at.name != "class" && at.name != "childclass" && !finite_numbers(at.value)) {
        // MuJoCo 2.2 reads a NaN as 0 with a warning, and keeps an infinity
        throw Error(file.string() + ":" + std::to_string(line_of(text, at.at)) + ": <" + at.element + " " + at.name +
                    "> '" + printable(at.value) + "' holds a number that is not finite: a model must hold finite numbers");
      }
    }
  }
  // MuJoCo reads a path against the main file's folder, an asset's against meshdir or texturedir:
  // every reading (and the including file's folder) must stay inside; an include is never read
  // against meshdir or texturedir (the first two bases only)
  std::vector<fs::path> bases = {main_dir, file.parent_path()};
  for (const Attribute& a : paths) {
    if (a.name != "file") bases.push_back(main_dir / a.value);
    if (a.element == "compiler" && a.name == "meshdir") dirs.mesh = a.value;
    if (a.element == "compiler" && a.name == "texturedir") dirs.texture = a.value;
  }
  const fs::path models(FURROW_MODEL_DIR);
  for (const Attribute& a : paths) {
    for (size_t b = 0; b < (a.element == "include" ? 2 : bases.size()); ++b) {
      const fs::path p = bases[b] / a.value;
      if (!within(p, models) && !within(p, main_dir)) {
        throw Error(file.string() + ":" + std::to_string(line_of(text, a.at)) + ": <" + a.element + " " + a.name +
                    "> '" + printable(a.value) + "' leaves the model's folder and models/");
      }
    }
    if (a.name != "file") continue;
    const bool mesh = a.element == "mesh" || a.element == "hfield" || a.element == "skin";
    const fs::path dir = mesh ? dirs.mesh : a.element == "texture" ? dirs.texture : fs::path();
    const fs::path target = (main_dir / dir / a.value).lexically_normal();
    if (!fs::is_regular_file(target)) continue;
    if (a.element == "include") collect(target, main_dir, dirs, files);
    else if (std::find(files.begin(), files.end(), target.string()) == files.end()) files.push_back(target.string());
  }
}

/// The object type of an mjModel array's prefix ("body_pos" -> mjOBJ_BODY), or mjOBJ_UNKNOWN.
mjtObj object_of(const std::string& field) {
  static const std::map<std::string, mjtObj> types = {
      {"body", mjOBJ_BODY},       {"jnt", mjOBJ_JOINT},    {"geom", mjOBJ_GEOM},         {"site", mjOBJ_SITE},
      {"cam", mjOBJ_CAMERA},      {"light", mjOBJ_LIGHT},  {"mesh", mjOBJ_MESH},         {"mat", mjOBJ_MATERIAL},
      {"tendon", mjOBJ_TENDON},   {"actuator", mjOBJ_ACTUATOR}, {"sensor", mjOBJ_SENSOR}, {"key", mjOBJ_KEY},
      {"eq", mjOBJ_EQUALITY},     {"hfield", mjOBJ_HFIELD}};
  const auto it = types.find(field.substr(0, field.find('_')));
  return it == types.end() ? mjOBJ_UNKNOWN : it->second;
}

template <typename T>
void check_array(const mjModel* m, const std::string& source, const char* field, const T* values, int rows,
                 int columns) {
  if constexpr (std::is_floating_point_v<T>) {
    for (long i = 0; i < long(rows) * columns; ++i) {
      if (std::isfinite(values[i])) continue;
      const int row = static_cast<int>(i / std::max(columns, 1));
      const mjtObj type = object_of(field);
      const std::string what = type == mjOBJ_UNKNOWN ? "element " + std::to_string(row)
                                                     : std::string(mju_type2Str(type)) + " '" +
                                                           sim::object_name(m, type, row) + "'";
      throw Error(source + ": " + field + " of " + what + " is " + format_double(double(values[i])) +
                  ": a model must hold finite numbers");
    }
  }
}

}  // namespace

std::vector<std::string> model_files(const std::string& path) {
  std::vector<std::string> files;
  const fs::path p(path);
  AssetDirs dirs;
  collect(p, p.parent_path().empty() ? fs::path(".") : p.parent_path(), dirs, files);
  return files;
}

void check_finite(const sim::ModelPtr& model) {
  const mjModel* m = model.get();
  const std::string& source = sim::model_source(model);
#define X(n) [[maybe_unused]] const int n = m->n;  // the sizes the arrays' rows and columns name
  MJMODEL_INTS
#undef X
#define X(type, name, nr, nc) check_array(m, source, #name, m->name, nr, nc);
  MJMODEL_POINTERS
#undef X
  const mjOption& o = m->opt;
  const double options[] = {o.timestep, o.gravity[0], o.gravity[1], o.gravity[2], o.density, o.viscosity,
                            o.impratio, o.tolerance};
  for (double v : options) {
    if (!std::isfinite(v)) throw Error(source + ": an <option> value is " + format_double(v) + ": a model must hold finite numbers");
  }
}

sim::ModelPtr load_scene(const std::string& path) {
  model_files(path);
  sim::ModelPtr model = sim::load_model(path);
  check_finite(model);
  return model;
}

}  // namespace furrow::io
