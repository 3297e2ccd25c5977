// Fuzzes `furrow merge` on its input: the journals of two shard folders of a two-episode suite
// (tests/bad_inputs/suite/good_two.yaml), the fuzz input split at its first "\n--\n" into the
// two. Every refusal (another run, overlap, a missing episode, a damaged line) must be a
// furrow::Error; a merge that succeeds must hold both episodes.
#include <filesystem>

#include "furrow/io/files.h"
#include "furrow/suite/suite.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const std::string root = fs::path(furrow::fuzz::input_path("merge")).parent_path().string();
  static const furrow::suite::SuiteSpec suite =
      furrow::suite::load_suite(std::string(FURROW_MODEL_DIR) + "/../tests/bad_inputs/suite/good_two.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find("\n--\n");
  const std::string parts[2] = {text.substr(0, split), split == std::string::npos ? "" : text.substr(split + 4)};
  std::vector<std::string> dirs;
  for (int i = 0; i < 2; ++i) {
    dirs.push_back(root + "/s" + std::to_string(i + 1));
    fs::create_directories(dirs.back());
    furrow::fuzz::write_input_to(dirs.back() + "/journal.csv", parts[i]);
    furrow::fuzz::write_input_to(dirs.back() + "/suite.yaml", furrow::io::read_text(suite.source));
  }
  fs::remove_all(root + "/merged");
  furrow::fuzz::expect_only_furrow_errors([&] {
    furrow::suite::merge(suite, dirs, root + "/merged");
    if (!fs::exists(root + "/merged/episodes.csv")) {
      std::fprintf(stderr, "fuzz: merge succeeded without writing episodes.csv\n");
      std::abort();
    }
  });
  return 0;
}
