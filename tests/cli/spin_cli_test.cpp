// traj with spin, as a user runs it: columns, summary fields, bad spin input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <algorithm>
#include <sstream>
#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kSpinFactorAbs = 1e-12;  // dimensionless

std::vector<std::string> with_ball(std::vector<std::string> extra) {
  std::vector<std::string> args = {"--set", "body.mass=0.145", "--set", "body.diameter=0.074",
                                   "--set", "launch.speed=40", "--set", "launch.angle=20"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<std::string> cmd(const char* sub, std::vector<std::string> extra) {
  std::vector<std::string> args = with_ball(std::move(extra));
  args.insert(args.begin(), sub);
  return args;
}

TEST(SpinCliTest, RunCsvHasSpinAndClColumns) {
  const RunResult r = run_traj(cmd("run", {"--set", "spin.rate=60 rps", "--set", "spin.model=sawicki", "--set",
                                           "drag.cd=0.35"}));
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 2u);
  EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,re,cd,mach,spin,cl");
  // 60 rps = 120 pi rad/s = 376.99111843077515 rad/s at launch.
  EXPECT_NE(ls[1].find(",376.99111843077"), std::string::npos) << ls[1];
}

TEST(SpinCliTest, SummaryReportsSpinFactorAndCdModel) {
  // S = r omega / v = 0.037 * 400 / 40 = 0.37.
  const RunResult r = run_traj(cmd("summary", {"--set", "spin.rate=400", "--set", "spin.model=nathan", "--set",
                                               "drag.cd=0.35"}));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"spin_model\":\"nathan\""), std::string::npos) << r.out;
  const auto sf = r.out.find("\"spin_factor\":");
  ASSERT_NE(sf, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(sf + 14)), 0.37, kSpinFactorAbs) << r.out;
  EXPECT_NE(r.out.find("\"cd_model\":\"nathan\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"solver\":\"numeric\""), std::string::npos) << r.out;
  // Without a drag block there is no drag to replace.
  const RunResult r2 = run_traj(cmd("summary", {"--set", "spin.rate=400", "--set", "spin.model=nathan"}));
  ASSERT_EQ(r2.rc, 0) << r2.err;
  EXPECT_EQ(r2.out.find("cd_model"), std::string::npos) << r2.out;
}

TEST(SpinCliTest, SummaryCsvHasSpinFactorColumn) {
  const RunResult r = run_traj(cmd("summary", {"--format", "csv", "--set", "spin.rate=400", "--set", "spin.model=kutta_sphere"}));
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u);
  EXPECT_NEAR(csv_value(ls[0], ls[1], "spin_factor"), 0.37, kSpinFactorAbs) << ls[1];
}

TEST(SpinCliTest, AnalyticSolverRefusedWithSpin) {
  const RunResult r = run_traj(cmd("summary", {"--solver", "analytic", "--set", "spin.rate=100", "--set", "spin.model=kutta_sphere"}));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("closed form does not apply"), std::string::npos) << r.err;
}

TEST(SpinCliTest, ShippedGolfSliceCurvesRight) {
  const RunResult r = run_traj({"summary", source_path("scenarios/golf_slice.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto at = r.out.find("\"impact\":{");
  ASSERT_NE(at, std::string::npos);
  const auto z = r.out.find("\"z\":", at);
  ASSERT_NE(z, std::string::npos);
  EXPECT_GT(std::stod(r.out.substr(z + 4)), 50.0) << r.out;  // ft to the right
}

struct BadSpin {
  const char* name;
  std::vector<std::string> args;
  std::string stdin_text;
  const char* message;
};

void PrintTo(const BadSpin& b, std::ostream* os) { *os << b.name; }

class SpinBadInputTest : public ::testing::TestWithParam<BadSpin> {};

TEST_P(SpinBadInputTest, ExitTwoNamingThePath) {
  const BadSpin& b = GetParam();
  const RunResult r = run_traj(b.args, b.stdin_text);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
}

const BadSpin kBadSpin[] = {
    {"UnknownModel", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=nathen"}), "",
     "spin.model: unknown model \"nathen\" (did you mean \"nathan\"?)"},
    {"UnknownModelNoHint", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=wing"}), "",
     "spin.model: unknown model \"wing\" (expected kutta_sphere"},
    {"MissingCl", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=cl"}), "",
     "spin.cl: required with model \"cl\""},
    {"ClWithOtherModel", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=nathan", "--set", "spin.cl=0.2"}), "",
     "spin.cl: only used with model \"cl\""},
    {"CylinderWithoutLength", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=kutta_cylinder"}), "",
     "body.length: required by spin.model \"kutta_cylinder\""},
    {"ZeroAxis", cmd("run", {"--set", "spin.rate=10", "--set", "spin.axis=[0,0,0]"}), "",
     "spin.axis: must be a non-zero, finite vector"},
    {"AxisNotVector", cmd("run", {"--set", "spin.rate=10", "--set", "spin.axis=[0,1]"}), "",
     "spin.axis: expected an array of 3 numbers"},
    {"MissingRate", cmd("run", {"--set", "spin.model=sawicki"}), "", "spin.rate: required"},
    {"RateWrongUnit", cmd("run", {"--set", "spin.rate=3000 m"}), "",
     "spin.rate: unit \"m\" is a length, expected a"},
    {"NonPositiveDecay", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=sawicki", "--set", "spin.decay_time=0"}), "",
     "spin.decay_time: must be > 0"},
    {"UseModelCdOnSawicki", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=sawicki", "--set",
                                        "spin.use_model_cd=false"}),
     "", "spin.use_model_cd: only used with a model that has a C_D fit"},
    {"NathanWithLinearDrag", cmd("run", {"--set", "spin.rate=10", "--set", "spin.model=nathan", "--set",
                                         "drag.linear=0.01"}),
     "", "spin.model: \"nathan\" sets C_D, which needs quadratic drag"},
    {"NoBodySize", {"run", "--set", "body.mass=0.1", "--set", "launch.speed=10", "--set", "spin.rate=10", "--set", "spin.model=sawicki"}, "",
     "body.diameter: required by spin.model \"sawicki\""},
    {"NoMass", {"run", "--set", "launch.speed=10", "--set", "spin.rate=10"}, "", "body: required when drag or spin"},
    {"SpinUnknownKey", cmd("run", {"--set", "spin.rate=10", "--set", "spin.rpm=10"}), "",
     "spin.rpm: unknown key"},
    {"SpinNotObject", cmd("run", {"--set", "spin=3"}), "", "spin: expected an object"},
    {"BatchPath", {"run", "-"},  // summary reports batch errors in place (exit 4); run rejects the batch
     R"([{"launch":{"speed":10}},{"body":{"mass":0.1,"diameter":0.05},"launch":{"speed":10},"spin":{"rate":1,"axis":[0,0,0]}}])",
     "[1].spin.axis: must be a non-zero, finite vector"},
};

INSTANTIATE_TEST_SUITE_P(Spin, SpinBadInputTest, ::testing::ValuesIn(kBadSpin),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace traj::test
