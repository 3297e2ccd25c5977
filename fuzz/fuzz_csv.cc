// Fuzzes the trajectory CSV reader (io::read_trajectory_csv: user demonstrations, demos' files).
#include "furrow/io/csv.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = furrow::fuzz::write_input("demo.csv", data, size);
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::Trajectory t = furrow::io::read_trajectory_csv(path);
    // what the reader promises: a header, >= kMinCsvSamples finite, uniformly spaced samples
    if (t.n_samples() < furrow::io::kMinCsvSamples || t.names.empty() ||
        static_cast<size_t>(t.n_columns()) != t.names.size() || !t.values.allFinite() || !t.t.allFinite() ||
        !(t.dt() > 0.0)) {
      std::fprintf(stderr, "fuzz: read_trajectory_csv accepted an invalid trajectory\n");
      std::abort();
    }
  });
  return 0;
}
