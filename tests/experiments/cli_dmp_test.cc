// `furrow dmp ...` end to end through the binary: the user's own CSV in, CSV/JSON out, and every
// bad-input case of the DMP issue: a one-line error naming the file, row or column and the value,
// exit code 2, and no output file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "furrow/io/csv.h"
#include "furrow/planner/metrics.h"
#include "test_util.h"

namespace furrow {
namespace {

using testing::read_file;
using testing::run_furrow;
using testing::ScratchDir;

constexpr int kBadInput = 2;

/// A demo as a spreadsheet would export it: CRLF line ends, 4 decimals, a 0.05 s step.
std::string spreadsheet_csv(int n = 41, double dt = 0.05) {
  std::string text = "t,x,y,z\r\n";
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    const double mj = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    char row[128];
    std::snprintf(row, sizeof(row), "%.2f,%.4f,%.4f,%.4f\r\n", k * dt, 0.4 + 0.3 * mj,
                  -0.2 - 0.3 * mj + 0.08 * std::sin(M_PI * s), 0.9 - 0.4 * mj);
    text += row;
  }
  return text;
}

/// Expects exit code 2, a message containing every fragment, and no file at `out`.
void expect_bad_input(const std::string& args, const std::string& out,
                      std::initializer_list<std::string> fragments) {
  const testing::RunResult r = run_furrow(args);
  EXPECT_EQ(r.exit_code, kBadInput) << args << "\n" << r.output;
  for (const std::string& f : fragments) {
    EXPECT_NE(r.output.find(f), std::string::npos) << "missing '" << f << "' in: " << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "partial output " << out;
}

TEST(DmpCli, FitsAndReproducesASpreadsheetDemo) {
  const ScratchDir dir;
  const std::string demo = dir.write("demo.csv", spreadsheet_csv());
  const auto fit = run_furrow("dmp fit " + demo + " --out " + dir.file("m.json"));
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  const auto roll = run_furrow("dmp rollout " + dir.file("m.json") + " --out " + dir.file("r.csv"));
  ASSERT_EQ(roll.exit_code, 0) << roll.output;
  const Trajectory d = io::read_trajectory_csv(demo), r = io::read_trajectory_csv(dir.file("r.csv"));
  ASSERT_EQ(r.names, d.names);
  ASSERT_EQ(r.n_samples(), d.n_samples());
  EXPECT_LT(metrics::npe(r.values, d.values), 1e-2);  // 41 samples, 4 decimals
}

TEST(DmpCli, RolloutTakesANewStartGoalTauAndDt) {
  const ScratchDir dir;
  const std::string demo = dir.write("demo.csv", spreadsheet_csv());
  ASSERT_EQ(run_furrow("dmp fit " + demo + " --formulation relative --out " + dir.file("m.json")).exit_code, 0);
  const auto roll = run_furrow("dmp rollout " + dir.file("m.json") + " --out " + dir.file("r.csv") +
                               " --start 0.5 -0.1 1.0 --goal 0.8 -0.6 0.4 --tau 3 --dt 0.01 --duration 9");
  ASSERT_EQ(roll.exit_code, 0) << roll.output;
  const Trajectory r = io::read_trajectory_csv(dir.file("r.csv"));
  EXPECT_EQ(r.n_samples(), 901);
  EXPECT_DOUBLE_EQ(r.values(0, 0), 0.5);
  EXPECT_NEAR(r.values(r.n_samples() - 1, 1), -0.6, 1e-3 * 0.5);  // goal at 3 tau
}

TEST(DmpCli, GeneralizeRunsEachMethod) {
  const ScratchDir dir;
  const std::string a = dir.write("a.csv", spreadsheet_csv());
  std::string shifted = "t,x,y,z\n";
  for (int k = 0; k < 41; ++k) {
    const double s = k / 40.0, mj = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    shifted += io::format_double(k * 0.05) + "," + io::format_double(0.4 + 0.5 * mj) + "," +
               io::format_double(-0.2 - 0.1 * mj + 0.08 * std::sin(M_PI * s)) + "," +
               io::format_double(0.9 - 0.3 * mj) + "\n";
  }
  const std::string b = dir.write("b.csv", shifted);
  for (const std::string m : {"conventional-1", "pastor2009-1"}) {
    const auto r = run_furrow("dmp generalize --method " + m + " --demo " + a +
                              " --goal 0.75 -0.4 0.55 --out " + dir.file(m + ".csv"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir.file(m + ".csv")));
  }
  const auto p = run_furrow("dmp generalize --method proposed-2 --demo " + a + " --demo " + b +
                            " --goal 0.75 -0.4 0.55 --out " + dir.file("p.csv"));
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_EQ(p.output.find("warning"), std::string::npos) << p.output;
  const Trajectory r = io::read_trajectory_csv(dir.file("p.csv"));
  EXPECT_NEAR(r.values(r.n_samples() - 1, 0), 0.75, 0.01);
}

TEST(DmpCli, ProposedWarnsWhenTwoDemosShareAGoalOnADof) {
  const ScratchDir dir;
  const std::string a = dir.write("a.csv", spreadsheet_csv());
  const std::string b = dir.write("b.csv", spreadsheet_csv());
  const auto r = run_furrow("dmp generalize --method proposed-2 --demo " + a + " --demo " + b +
                            " --goal 0.75 -0.4 0.55 --out " + dir.file("p.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: proposed-2: DoF 'x': both demonstrations end at"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("using the first demonstration's weights"), std::string::npos);
}

TEST(DmpCliBadInput, MissingFile) {
  const ScratchDir dir;
  expect_bad_input("dmp fit " + dir.file("nope.csv") + " --out " + dir.file("m.json"),
                   dir.file("m.json"), {"nope.csv", "cannot open file"});
}

TEST(DmpCliBadInput, RaggedRow) {
  const ScratchDir dir;
  std::string text = spreadsheet_csv();
  text.replace(text.find("\r\n0.15,") + 2, 5, "0.15,1,");  // an extra cell on line 5
  const std::string demo = dir.write("ragged.csv", text);
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"ragged.csv: line 5", "expected 4 cells, got 5"});
}

/// The spreadsheet demo with the x cell of line 6 (t = 0.20) replaced by `cell`.
std::string csv_with_x_cell(const std::string& cell) {
  std::string text = spreadsheet_csv();
  const size_t row = text.find("\r\n0.20,") + 7;
  return text.replace(row, text.find(',', row) - row, cell);
}

TEST(DmpCliBadInput, NonNumericCell) {
  const ScratchDir dir;
  const std::string demo = dir.write("cell.csv", csv_with_x_cell("abc"));
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"cell.csv: line 6", "column 'x'", "expected a number, got 'abc'"});
}

TEST(DmpCliBadInput, NaNCell) {
  const ScratchDir dir;
  const std::string demo = dir.write("nan.csv", csv_with_x_cell("nan"));
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"nan.csv: line 6", "column 'x'", "nan"});
}

TEST(DmpCliBadInput, NonIncreasingTime) {
  const ScratchDir dir;
  std::string text = spreadsheet_csv();
  text.replace(text.find("\r\n0.25,") + 2, 4, "0.15");
  const std::string demo = dir.write("time.csv", text);
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"time.csv: line 7", "column 't'", "0.15 is not greater than the previous 0.2"});
}

TEST(DmpCliBadInput, NonUniformTime) {
  const ScratchDir dir;
  std::string text = spreadsheet_csv();
  text.replace(text.find("\r\n0.25,") + 2, 4, "0.27");
  const std::string demo = dir.write("uneven.csv", text);
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"uneven.csv: line 7", "column 't'", "uniformly spaced"});
}

TEST(DmpCliBadInput, FewerThanTenSamples) {
  const ScratchDir dir;
  const std::string demo = dir.write("short.csv", spreadsheet_csv(5));
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"short.csv", "expected at least 10 samples, got 5"});
}

TEST(DmpCliBadInput, IjspeertDofWithStartEqualToGoal) {
  const ScratchDir dir;
  std::string text = "t,x,z\n";
  for (int k = 0; k < 20; ++k) {
    text += io::format_double(0.1 * k) + "," + io::format_double(0.01 * k) + "," +
            io::format_double(0.5 - 0.1 * std::sin(M_PI * k / 19.0)) + "\n";
  }
  const std::string demo = dir.write("scoop.csv", text);
  expect_bad_input("dmp fit " + demo + " --out " + dir.file("m.json"), dir.file("m.json"),
                   {"scoop.csv", "DoF 'z': start equals goal (0.5)", "Eq. 2"});
  EXPECT_EQ(run_furrow("dmp fit " + demo + " --formulation pastor2009 --out " + dir.file("ok.json")).exit_code, 0);
}

TEST(DmpCliBadInput, GoalOfTheWrongLength) {
  const ScratchDir dir;
  const std::string demo = dir.write("demo.csv", spreadsheet_csv());
  ASSERT_EQ(run_furrow("dmp fit " + demo + " --out " + dir.file("m.json")).exit_code, 0);
  expect_bad_input("dmp rollout " + dir.file("m.json") + " --goal 0.1 0.2 --out " + dir.file("r.csv"),
                   dir.file("r.csv"), {"--goal: expected 3 values (x y z), got 2"});
  expect_bad_input("dmp generalize --method conventional-1 --demo " + demo +
                       " --goal 1 2 3 4 --out " + dir.file("g.csv"),
                   dir.file("g.csv"), {"--goal: expected 3 values (x y z), got 4"});
}

TEST(DmpCliBadInput, MalformedModelJsonAndUnknownNames) {
  const ScratchDir dir;
  const std::string model = dir.write("m.json", "{\"format\": \"furrow-dmp\", ");
  expect_bad_input("dmp rollout " + model + " --out " + dir.file("r.csv"), dir.file("r.csv"),
                   {"m.json: malformed JSON"});
  const std::string demo = dir.write("demo.csv", spreadsheet_csv());
  expect_bad_input("dmp fit " + demo + " --formulation hoffmann --out " + dir.file("x.json"),
                   dir.file("x.json"), {"formulation", "'hoffmann'"});
  expect_bad_input("dmp generalize --method nearest --demo " + demo + " --goal 1 2 3 --out " +
                       dir.file("g.csv"),
                   dir.file("g.csv"), {"method", "'nearest'"});
  expect_bad_input("dmp fit " + demo + " --kernels many --out " + dir.file("k.json"),
                   dir.file("k.json"), {"--kernels"});
}

}  // namespace
}  // namespace furrow
