// Fuzzes the suite loader (suite::load_suite: models/suites/*.yaml and the user's own suites).
#include "furrow/suite/suite.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // an absolute path: load_suite takes a name or a path, and a path that exists wins
  const std::string& path = furrow::fuzz::write_input("suite.yaml", data, size);
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::suite::SuiteSpec s = furrow::suite::load_suite(path);
    if (s.sessions.empty() || s.tasks.empty() || s.methods.empty() || s.demo_seeds.empty() || s.guards.empty()) {
      std::fprintf(stderr, "fuzz: load_suite accepted an incomplete suite\n");
      std::abort();
    }
  });
  return 0;
}
