// Regression test on success rate: the quick suite's session-2 SR per task and method against
// tests/baselines/quick.json. Runs are deterministic on one machine, so the baseline's tolerance
// is 0 episodes; `./furrow run quick --update-baseline` rewrites it (README: when that is right).
#include <gtest/gtest.h>

#include <fstream>

#include "furrow/suite/suite.h"
#include "test_util.h"

namespace furrow {
namespace {

TEST(Regression, QuickSuiteSuccessRatesMatchTheBaseline) {
  const testing::ScratchDir dir;
  const auto r = testing::run_furrow("run quick --jobs 2 --out " + dir.file("quick"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream summary_file(dir.file("quick/summary.json"));
  std::ifstream baseline_file(std::string(FURROW_TESTDATA_DIR) + "/../baselines/quick.json");
  ASSERT_TRUE(summary_file && baseline_file);
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  const nlohmann::json baseline = nlohmann::json::parse(baseline_file);
  ASSERT_GT(baseline.at("sr").size(), 0u);
  const std::string table = suite::compare_with_baseline(summary, baseline);
  EXPECT_TRUE(table.empty()) << "success rates changed against tests/baselines/quick.json:\n" << table;
}

TEST(Regression, ADifferenceIsReportedAsATable) {
  nlohmann::json summary, baseline;
  summary["sessions"]["2"]["seeding"]["proposed-2"] = {{"sr", 60.0}, {"n", 5}};
  baseline["tolerance_episodes"] = 0;
  baseline["sr"]["seeding"]["proposed-2"] = 100.0;
  baseline["n"]["seeding"]["proposed-2"] = 5;
  const std::string table = suite::compare_with_baseline(summary, baseline);
  EXPECT_NE(table.find("seeding"), std::string::npos) << table;
  EXPECT_NE(table.find("-40.0"), std::string::npos) << table;
  summary["sessions"]["2"]["seeding"]["proposed-2"]["sr"] = 100.0;
  EXPECT_TRUE(suite::compare_with_baseline(summary, baseline).empty());
}

}  // namespace
}  // namespace furrow
