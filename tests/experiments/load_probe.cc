// load_probe: runs one of furrow's loaders on a file, for the inputs no furrow subcommand takes
// directly (a URDF: the CLI always loads models/tiago/tiago.urdf). Same contract as the furrow
// binary (experiments/cli/main.cc): furrow::Error -> "furrow: error: <what>" on stderr, exit code 2.
//
//   load_probe urdf FILE ROOT_LINK TIP_LINK
#include <cstdio>
#include <exception>
#include <string>

#include "furrow/kinematics/chain.h"
#include "furrow/planner/error.h"

int main(int argc, char** argv) {
  try {
    const std::string kind = argc > 1 ? argv[1] : "";
    if (kind == "urdf" && argc == 5) {
      const furrow::kinematics::Chain chain = furrow::kinematics::Chain::from_urdf_file(argv[2], argv[3], argv[4]);
      std::printf("%s: a chain of %d joint(s) from '%s' to '%s'\n", argv[2], chain.n_joints(), argv[3], argv[4]);
      return 0;
    }
    std::fprintf(stderr, "usage: load_probe urdf FILE ROOT_LINK TIP_LINK\n");
    return 64;
  } catch (const furrow::Error& e) {
    std::fprintf(stderr, "furrow: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow: internal error: %s\n", e.what());
    return 1;
  }
}
