#include <furrow/sim/model.h>

#include <cstring>
#include <fstream>

namespace furrow::sim {
namespace {

constexpr int kErrorBufferSize = 1024;

// MuJoCo's message on one line: its lines (the error, then "Element 'geom', line 8") joined by
// "; ", blank ones dropped, so that the CLI prints a one-line error
std::string trim(const std::string& s) {
  std::string out, line;
  const auto flush = [&] {
    const size_t a = line.find_first_not_of(" \t\r");
    const size_t b = line.find_last_not_of(" \t\r");
    // (a lone quote closes the message of an <include>d file)
    if (a != std::string::npos && line.substr(a, b - a + 1) != "'") {
      out += (out.empty() ? "" : "; ") + line.substr(a, b - a + 1);
    }
    line.clear();
  };
  for (const char c : s) {
    if (c == '\n') {
      flush();
    } else {
      line += c;
    }
  }
  flush();
  return out;
}

// compile result -> owning pointer, or furrow::Error naming the source
ModelPtr finish_load(mjModel* m, const char* error, const std::string& source) {
  if (!m) {
    throw furrow::Error(source + ": cannot load model: " +
                        (error[0] ? trim(error) : std::string("unknown MuJoCo error")));
  }
  // a non-empty buffer with a model is a compiler warning
  if (error[0]) report_mujoco_warning(source + ": " + trim(error));
  return ModelPtr(m, ModelDeleter{source});
}

}  // namespace

ModelPtr load_model(const std::string& path) {
  install_mujoco_handlers();
  // check readability first: MuJoCo's message for a missing file is terse
  if (!std::ifstream(path).good()) {
    throw furrow::Error(path + ": cannot load model: file not found or not readable");
  }
  char error[kErrorBufferSize] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, kErrorBufferSize);
  return finish_load(m, error, path);
}

ModelPtr load_model_from_string(const std::string& xml, const std::string& name) {
  install_mujoco_handlers();
  // mjVFS is a ~2 MB fixed-size struct in 2.2.2: keep it off the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw furrow::Error(name + ": cannot load model: cannot create a virtual file of " +
                        std::to_string(xml.size()) + " bytes");
  }
  const int i = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[kErrorBufferSize] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, kErrorBufferSize);
  mj_deleteVFS(vfs.get());
  return finish_load(m, error, name);
}

DataPtr make_data(const ModelPtr& model) {
  install_mujoco_handlers();
  mjData* d = mj_makeData(model.get());
  if (!d) throw MujocoError(model_source(model) + ": mj_makeData failed");
  mj_forward(model.get(), d);
  return DataPtr(d);
}

int object_id(const ModelPtr& model, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(model.get(), type, name.c_str());
  if (id < 0) {
    throw furrow::Error(model_source(model) + ": no " + what + " named '" + name +
                        "' in the model");
  }
  return id;
}

int joint_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_JOINT, name, "joint");
}
int site_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_SITE, name, "site");
}
int body_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_BODY, name, "body");
}
int geom_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_GEOM, name, "geom");
}
int actuator_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_ACTUATOR, name, "actuator");
}
int camera_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_CAMERA, name, "camera");
}
int keyframe_id(const ModelPtr& model, const std::string& name) {
  return object_id(model, mjOBJ_KEY, name, "keyframe");
}

void reset_to_keyframe(const ModelPtr& model, mjData* d, const std::string& key) {
  mj_resetDataKeyframe(model.get(), d, keyframe_id(model, key));
  mj_forward(model.get(), d);
}

std::string object_name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  if (name && name[0]) return name;
  return "<" + std::string(mju_type2Str(type)) + " #" + std::to_string(id) + ">";
}

}  // namespace furrow::sim
