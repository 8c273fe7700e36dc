// The standard drag functions built from data/*.csv: each against values of
// its published table, G1 and G7 value for value against the independent
// copies beside the checkout, and the Mach-table interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "traj/io/error.hpp"
#include "traj/io/tables.hpp"

namespace traj {
namespace {

TEST(DragFunctionsTest, EveryFunctionIsAMachTable) {
  const std::string expected[] = {"G1", "G2", "G5", "G6", "G7", "G8", "GI", "GS", "RA4"};
  const auto names = io::standard_drag_function_names();
  ASSERT_EQ(names.size(), std::size(expected));
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], expected[i]);
    const TableCd* t = io::standard_drag_function(names[i]);
    ASSERT_NE(t, nullptr) << names[i];
    EXPECT_EQ(t->variable, CdVariable::mach) << names[i];
    EXPECT_EQ(t->x.front(), 0.0) << names[i];  // every table starts at rest
  }
  EXPECT_EQ(io::standard_drag_function("g7"), io::standard_drag_function("G7"));  // names are case-insensitive
  EXPECT_EQ(io::standard_drag_function("G9"), nullptr);
}

TEST(DragFunctionsTest, PublishedValues) {
  // (function, Mach, C_D) rows of the published tables (JBM Ballistics' Mach/C_D files).
  struct Row {
    const char* f;
    double mach, cd;
    std::size_t rows;  // the table's length
    double last;       // its last Mach number
  };
  const Row rows[] = {
      {"G1", 0.0, 0.2629, 79, 5.0},  {"G1", 1.0, 0.4805, 79, 5.0},   {"G1", 1.4, 0.6625, 79, 5.0},
      {"G1", 5.0, 0.4988, 79, 5.0},  {"G2", 1.0, 0.3983, 85, 5.0},   {"G2", 0.775, 0.1664, 85, 5.0},
      {"G5", 1.0, 0.3379, 76, 5.0},  {"G5", 1.4, 0.4406, 76, 5.0},   {"G6", 1.0, 0.3597, 79, 5.0},
      {"G6", 1.15, 0.4497, 79, 5.0}, {"G7", 0.0, 0.1198, 84, 5.0},   {"G7", 1.0, 0.3803, 84, 5.0},
      {"G7", 1.05, 0.4043, 84, 5.0}, {"G7", 2.0, 0.2980, 84, 5.0},   {"G7", 5.0, 0.1618, 84, 5.0},
      {"G8", 1.0, 0.4068, 78, 5.0},  {"G8", 1.075, 0.4493, 78, 5.0}, {"GI", 1.0, 0.4349, 81, 5.0},
      {"GI", 1.3, 0.6423, 81, 5.0},  {"GS", 1.0, 0.8140, 81, 4.0},   {"GS", 1.6, 1.0090, 81, 4.0},
      {"RA4", 1.0, 0.3975, 87, 4.0}, {"RA4", 1.15, 0.5943, 87, 4.0},
  };
  constexpr double kAtRow = 1e-15;  // the interpolant passes through every row
  for (const Row& r : rows) {
    const TableCd& t = *io::standard_drag_function(r.f);
    EXPECT_EQ(t.x.size(), r.rows) << r.f;
    EXPECT_EQ(t.x.back(), r.last) << r.f;
    EXPECT_NEAR(t.at_x(r.mach), r.cd, kAtRow) << r.f << " M" << r.mach;
    EXPECT_NEAR(t.at(0.0, r.mach), r.cd, kAtRow) << r.f << " M" << r.mach;  // a Mach table ignores Re
  }
  // Held at the end values outside the table.
  EXPECT_EQ(io::standard_drag_function("G7")->at_x(7.0), 0.1618);
  EXPECT_EQ(io::standard_drag_function("GS")->at_x(4.5), 0.9280);
}

TEST(DragFunctionsTest, MonotoneCubicBetweenRows) {
  // G7's transonic rise: strictly increasing rows from Mach 0.9 to 1.05, so the
  // interpolant must rise without overshoot and stay between neighbouring rows.
  const TableCd& g7 = *io::standard_drag_function("G7");
  double prev = g7.at_x(0.9);
  for (double m = 0.9; m <= 1.05; m += 0.0005) {
    const double c = g7.at_x(m);
    EXPECT_GE(c, prev - 1e-15) << m;
    EXPECT_LE(c, 0.4043 + 1e-15) << m;
    prev = c;
  }
}

// The same functions, value for value, against the independent copies in the
// shared directory beside the checkout (TRAJ_SHARED_DIR).
TEST(DragFunctionsTest, G1AndG7MatchTheSharedCopies) {
  const std::filesystem::path dir = std::filesystem::path(TRAJ_SHARED_DIR) / "drag_tables";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no " << dir << " (configure with -DTRAJ_SHARED_DIR=...)";
  for (const auto& [name, file] : {std::pair{"G1", "g1_table.csv"}, std::pair{"G7", "g7_table.csv"}}) {
    const TableCd shared = io::load_cd_table((dir / file).string());
    const TableCd& ours = *io::standard_drag_function(name);
    EXPECT_EQ(shared.variable, CdVariable::mach) << file;
    ASSERT_EQ(ours.x.size(), shared.x.size()) << name;
    for (std::size_t i = 0; i < ours.x.size(); ++i) {
      EXPECT_EQ(ours.x[i], shared.x[i]) << name << " row " << i;
      EXPECT_EQ(ours.cd[i], shared.cd[i]) << name << " row " << i;
    }
  }
}

TEST(CdTableTest, HeaderNamesTheVariable) {
  const TableCd re = io::parse_cd_table("re,cd\n10,0.5\n100,0.4\n", "a.csv");
  EXPECT_EQ(re.variable, CdVariable::re);
  EXPECT_NEAR(re.x[1], 2.0, 1e-15);  // log10(100)
  const TableCd bare = io::parse_cd_table("10 0.5\n100 0.4\n", "b.csv");
  EXPECT_EQ(bare.variable, CdVariable::re);  // no header: Re, as before Mach tables
  const TableCd mach = io::parse_cd_table("Mach, Cd\n0,0.5\n1.2,0.4\n", "c.csv");
  EXPECT_EQ(mach.variable, CdVariable::mach);
  EXPECT_EQ(mach.x[1], 1.2);
  EXPECT_EQ(mach.at(1e9, 1.2), 0.4);
  try {
    (void)io::parse_cd_table("speed,cd\n0,0.5\n1,0.4\n", "d.csv");
    ADD_FAILURE() << "an unknown header must be an error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "d.csv:1: expected the header \"re,cd\" or \"mach,cd\" (the variable, then Cd), got \"speed,cd\"");
  }
}

}  // namespace
}  // namespace traj
