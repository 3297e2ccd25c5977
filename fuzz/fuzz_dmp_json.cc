// Fuzzes the DMP model loader (io::load_dmp: the JSON that `furrow dmp fit` writes).
#include "furrow/io/dmp_json.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = furrow::fuzz::write_input("model.json", data, size);
  furrow::fuzz::expect_only_furrow_errors([&] {
    const furrow::dmp::DmpParams p = furrow::io::load_dmp(path);
    // a model that loads is a valid one: validate() again must agree, and it saves
    p.validate();
    (void)furrow::io::dmp_to_json(p).dump();
  });
  return 0;
}
