// `furrow scene render`: a PNG of a task scene with the robot at home (OSMesa, no display).
#include <cstdio>
#include <filesystem>

#include "furrow/cli/cli.h"
#include "furrow/io/csv.h"
#include "furrow/io/files.h"
#include "furrow/io/model_check.h"
#include "furrow/planner/error.h"
#include "furrow/sim/render.h"

namespace furrow::cli {
namespace {

struct SceneOptions {
  std::string scene, camera = "front", out;
  int width = 640, height = 480;
};

}  // namespace

std::string resolve_scene(const std::string& scene) {
  if (io::path_exists(scene)) return scene;
  const std::string named = std::string(FURROW_MODEL_DIR) + "/scenes/" + scene + ".xml";
  if (io::path_exists(named)) return named;
  throw Error("scene '" + scene + "': no such file, and no models/scenes/" + scene +
              ".xml (digging, seeding, irrigation, harvesting, harvesting_plant)");
}

void add_scene_commands(CLI::App& app) {
  CLI::App* scene = app.add_subcommand("scene", "Look at the task scenes");
  scene->require_subcommand(1);
  auto o = std::make_shared<SceneOptions>();
  CLI::App* render = scene->add_subcommand("render", "Render a scene with the robot at home to PNG");
  render->add_option("scene", o->scene, "Scene name (digging, seeding, ...) or MJCF file")->required();
  render->add_option("--camera", o->camera, "Camera: front, side or top")->capture_default_str();
  render->add_option("--out", o->out, "PNG to write (default: <scene>_<camera>.png)");
  render->add_option("--width", o->width, "Width [px]")->capture_default_str();
  render->add_option("--height", o->height, "Height [px]")->capture_default_str();
  render->callback([o] {
    const std::string path = resolve_scene(o->scene);
    const std::string out = o->out.empty()
        ? std::filesystem::path(path).stem().string() + "_" + o->camera + ".png" : o->out;
    io::load_scene(path);  // its files inside its folder (or models/), finite numbers
    io::refuse_overwriting_input(out, {path}, "--out");
    io::refuse_symlink(out);
    sim::render_scene_png(path, o->camera, out, o->width, o->height);
    std::printf("rendered %s from camera '%s' (%dx%d); wrote %s\n", path.c_str(),
                o->camera.c_str(), o->width, o->height, out.c_str());
  });
}

}  // namespace furrow::cli
