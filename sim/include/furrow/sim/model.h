#pragma once
/// \file model.h
/// Loading MJCF models and looking up MuJoCo objects by name.
///
/// All functions throw furrow::Error on bad input, with a message that names the model file
/// and the offending value, e.g.
///   "models/scenes/digging.xml: no site named 'gripper_grasp' in the model".

#include <furrow/sim/engine.h>

#include <string>

namespace furrow::sim {

/// Load and compile an MJCF (or MJB) file.
/// \param path  model file; relative <include> paths resolve against its folder.
/// \return the compiled model; its deleter's `source` is `path`.
/// \throws furrow::Error "<path>: cannot load model: <MuJoCo's message>" if the file is missing
///   or malformed. A compiler warning is reported through report_mujoco_warning().
ModelPtr load_model(const std::string& path);

/// Compile an MJCF document held in memory (tests, generated scenes).
/// \param xml   the MJCF text (no <include> of other files).
/// \param name  a file name used in messages and as MuJoCo's virtual file name (e.g. "box.xml").
/// \throws furrow::Error "<name>: cannot load model: <MuJoCo's message>".
ModelPtr load_model_from_string(const std::string& xml, const std::string& name);

/// New simulation state for `model`, at qpos0 (mj_resetData), with mj_forward applied.
/// \throws MujocoError if MuJoCo cannot allocate it.
DataPtr make_data(const ModelPtr& model);

/// The file (or in-memory name) `model` was loaded from.
inline const std::string& model_source(const ModelPtr& model) { return model.get_deleter().source; }

/// Id of the named object of `type` (mjOBJ_JOINT, mjOBJ_SITE, ...).
/// \param what  word used in the message ("joint", "site", ...).
/// \throws furrow::Error "<file>: no <what> named '<name>' in the model".
int object_id(const ModelPtr& model, mjtObj type, const std::string& name, const char* what);

/// Joint id by name. \throws furrow::Error naming the model file and `name`.
int joint_id(const ModelPtr& model, const std::string& name);
/// Site id by name. \throws furrow::Error naming the model file and `name`.
int site_id(const ModelPtr& model, const std::string& name);
/// Body id by name. \throws furrow::Error naming the model file and `name`.
int body_id(const ModelPtr& model, const std::string& name);
/// Geom id by name. \throws furrow::Error naming the model file and `name`.
int geom_id(const ModelPtr& model, const std::string& name);
/// Actuator id by name. \throws furrow::Error naming the model file and `name`.
int actuator_id(const ModelPtr& model, const std::string& name);
/// Camera id by name. \throws furrow::Error naming the model file and `name`.
int camera_id(const ModelPtr& model, const std::string& name);
/// Keyframe id by name. \throws furrow::Error naming the model file and `name`.
int keyframe_id(const ModelPtr& model, const std::string& name);

/// mj_resetDataKeyframe with the named keyframe, then mj_forward.
/// \throws furrow::Error if the model has no such keyframe.
void reset_to_keyframe(const ModelPtr& model, mjData* d, const std::string& key);

/// Name of object `id` of `type`, or "<type #id>" if it has none.
std::string object_name(const mjModel* m, mjtObj type, int id);

}  // namespace furrow::sim
