#pragma once
/// \file model_check.h
/// MJCF scenes as bad input: files they reach outside their folders, numbers that are not finite.

#include <string>
#include <vector>

#include "furrow/sim/engine.h"

namespace furrow::io {

/// The MJCF file `path` and every file it names (<include>, mesh, hfield, skin, texture `file`
/// attributes, read where MuJoCo 2.2 reads them: a mesh's in meshdir, a texture's in texturedir,
/// each against the main file's folder), recursively; what does not exist is left out (MuJoCo
/// reports it). Each must resolve inside models/ or inside the folder of `path`.
/// \throws furrow::Error naming the file, its line and the path that leaves.
std::vector<std::string> model_files(const std::string& path);

/// \throws furrow::Error naming the model's file, the field and the element when a compiled
/// model holds a NaN or an infinite number.
void check_finite(const sim::ModelPtr& model);

/// sim::load_model after model_files' check, then check_finite: a scene a user may hand over.
sim::ModelPtr load_scene(const std::string& path);

}  // namespace furrow::io
