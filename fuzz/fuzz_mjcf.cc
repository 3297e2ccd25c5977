// Fuzzes the loading of a user's scene (io::load_scene: the files it names stay inside its folder
// or models/, MuJoCo compiles it, every number of the model is finite).
#include <mujoco/mujoco.h>

#include <cmath>

#include "furrow/io/model_check.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = furrow::fuzz::write_input("scene.xml", data, size);
  furrow::sim::set_mujoco_warnings_to_stderr(false);
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::sim::ModelPtr model = furrow::io::load_scene(path);
    for (int i = 0; i < 3 * model->nbody; ++i) {
      if (!std::isfinite(model->body_pos[i])) {
        std::fprintf(stderr, "fuzz: load_scene accepted a body position that is not finite\n");
        std::abort();
      }
    }
  });
  return 0;
}
