// DMP JSON and trajectory CSV: round trips are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "furrow/io/csv.h"
#include "furrow/io/dmp_json.h"
#include "test_util.h"

namespace furrow::io {
namespace {

Trajectory pose_demo() {
  Trajectory demo;
  demo.names = {"x", "y", "qw", "qx", "qy", "qz", "z"};
  const int n = 150;
  demo.t.resize(n);
  demo.values.resize(n, 7);
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0), a = 0.6 * s * s * (3 - 2 * s);
    demo.t(k) = 0.01 * k;
    demo.values.row(k) << 0.3 + 0.2 * s, std::sin(2 * s), std::cos(a), 0.0, std::sin(a), 0.0,
        0.5 - 0.1 * s - 0.1 * std::sin(M_PI * s);
  }
  return demo;
}

TEST(DmpJson, SavedAndReloadedModelRollsOutBitIdentically) {
  const testing::ScratchDir dir;
  for (auto f : {dmp::Formulation::kIjspeert, dmp::Formulation::kRelative,
                 dmp::Formulation::kPastor2009}) {
    dmp::DmpConfig config;
    config.formulation = f;
    config.n_basis = 37;
    const dmp::DmpParams p = dmp::fit(pose_demo(), config);
    save_dmp(dir.file("model.json"), p);
    const dmp::DmpParams q = load_dmp(dir.file("model.json"));
    EXPECT_EQ(q.column_names(), p.column_names());
    const Trajectory a = dmp::rollout(p, 0.003), b = dmp::rollout(q, 0.003);
    ASSERT_EQ(a.values.size(), b.values.size());
    EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), sizeof(double) * a.values.size()), 0)
        << dmp::to_string(f);
  }
}

TEST(DmpJson, ErrorsNameTheFileAndField) {
  const testing::ScratchDir dir;
  const dmp::DmpParams p = dmp::fit(pose_demo(), dmp::DmpConfig{});
  nlohmann::json j = dmp_to_json(p);
  j["tau"] = "long";
  try {
    dmp_from_json(j, "m.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: field 'tau': expected a number, got \"long\""),
              std::string::npos)
        << e.what();
  }
  j = dmp_to_json(p);
  j["dofs"][1]["weights"].erase(0);
  EXPECT_THROW(dmp_from_json(j, "m.json"), Error);
  j = dmp_to_json(p);
  j["tau"] = -1.0;
  EXPECT_THROW(dmp_from_json(j, "m.json"), Error);
}

TEST(TrajectoryCsv, RoundTripIsExact) {
  const testing::ScratchDir dir;
  const Trajectory demo = pose_demo();
  write_trajectory_csv(dir.file("t.csv"), demo);
  const Trajectory back = read_trajectory_csv(dir.file("t.csv"));
  EXPECT_EQ(back.names, demo.names);
  EXPECT_EQ(back.t, demo.t);
  EXPECT_EQ(back.values, demo.values);
}

}  // namespace
}  // namespace furrow::io
