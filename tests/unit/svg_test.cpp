// The SVG writer and the trajectory column table: ticks, escaping, layout.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "traj/io/columns.hpp"
#include "traj/io/csv.hpp"
#include "traj/io/svg.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace traj::io {
namespace {

constexpr double kTickTol = 1e-12;  // relative, on tick values
constexpr double kPxTol = 0.011;    // px: coordinates are printed with two decimals

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// Every (x, y) pair in the d attributes of the trajectory paths, in order.
std::vector<std::array<double, 2>> path_points(const std::string& svg) {
  std::vector<std::array<double, 2>> out;
  const std::regex path(R"re(class="trajectory"[^>]* d="([^"]*)")re");
  const std::regex pair(R"re([ML](-?[0-9.]+),(-?[0-9.]+))re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string d = (*it)[1];
    for (auto jt = std::sregex_iterator(d.begin(), d.end(), pair); jt != std::sregex_iterator(); ++jt) {
      out.push_back({std::stod((*jt)[1]), std::stod((*jt)[2])});
    }
  }
  return out;
}

TEST(NiceTicksTest, OneTwoFiveSteps) {
  struct Case {
    double lo, hi;
    int target;
    double step, tlo, thi;
  };
  const Case cases[] = {{0, 255.1, 6, 50, 0, 300},        {0, 1243.24, 8, 200, 0, 1400},
                        {-107.25, 0, 6, 20, -120, 0},     {0.013, 0.087, 6, 0.01, 0.01, 0.09},
                        {-3.2, 7.9, 5, 2, -4, 8},         {1e5, 3.1e5, 6, 5e4, 1e5, 3.5e5}};
  for (const Case& c : cases) {
    const Ticks t = nice_ticks(c.lo, c.hi, c.target);
    EXPECT_NEAR(t.step, c.step, kTickTol * c.step) << c.lo << ".." << c.hi;
    EXPECT_NEAR(t.lo, c.tlo, kTickTol * c.step) << c.lo << ".." << c.hi;
    EXPECT_NEAR(t.hi, c.thi, kTickTol * c.step) << c.lo << ".." << c.hi;
  }
}

TEST(NiceTicksTest, DegenerateRangesBecomeDrawable) {
  const Ticks zero = nice_ticks(0.0, 0.0);
  EXPECT_LE(zero.lo, -1.0);
  EXPECT_GE(zero.hi, 1.0);
  const Ticks five = nice_ticks(5.0, 5.0);
  EXPECT_LE(five.lo, 4.5);
  EXPECT_GE(five.hi, 5.5);
  EXPECT_GT(five.step, 0.0);
  const Ticks bad = nice_ticks(std::nan(""), 1.0);
  EXPECT_TRUE(std::isfinite(bad.lo) && std::isfinite(bad.hi) && bad.step > 0.0);
}

TEST(XmlEscapeTest, SpecialCharactersAndBadBytes) {
  std::string out;
  append_xml_escaped(out, "a<b&c>\"d'");
  EXPECT_EQ(out, "a&lt;b&amp;c&gt;&quot;d&apos;");
  out.clear();
  append_xml_escaped(out, "45\xC2\xB0 \x01x\xFFy\xED\xA0\x80z");  // degree sign kept; control, stray, surrogate replaced
  EXPECT_EQ(out, "45\xC2\xB0 \xEF\xBF\xBDx\xEF\xBF\xBDy\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBDz");
}

TEST(WriteSvgTest, OnePathPerSeriesAndEverythingInsideTheFrame) {
  PlotSeries a{"a & b", {{0, 0}, {50, 30}, {100, 0}}, PlotPoint{50, 30}, PlotPoint{100, 0}, {}};
  PlotSeries b{"<c>", {{0, 0}, {20, 10}, {40, 0}}, std::nullopt, PlotPoint{40, 0}, {}};
  PlotOptions opt;
  opt.x_label = "x (m)";
  opt.y_label = "y (m)";
  const std::string svg = write_svg({a, b}, opt);
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 2u);
  EXPECT_EQ(count(svg, "id=\"trajectory-1\""), 1u);
  EXPECT_EQ(count(svg, "id=\"trajectory-2\""), 1u);
  EXPECT_EQ(count(svg, "class=\"apex\""), 1u);
  EXPECT_EQ(count(svg, "class=\"impact\""), 2u);
  EXPECT_NE(svg.find(">x (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">y (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">a &amp; b</text>"), std::string::npos);
  EXPECT_NE(svg.find(">&lt;c&gt;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("<c>"), std::string::npos);
  const PlotFrame f = plot_frame(opt);
  const auto pts = path_points(svg);
  ASSERT_EQ(pts.size(), 6u);
  for (const auto& p : pts) {
    EXPECT_GT(p[0], f.left);
    EXPECT_LT(p[0], f.left + f.width);
    EXPECT_GT(p[1], f.top);
    EXPECT_LT(p[1], f.top + f.height);
  }
  // Same data, same pixel: both curves start at (0, 0); y grows upward.
  EXPECT_NEAR(pts[0][0], pts[3][0], kPxTol);
  EXPECT_NEAR(pts[0][1], pts[3][1], kPxTol);
  EXPECT_LT(pts[1][1], pts[0][1]);
}

TEST(WriteSvgTest, NonFinitePointsBreakTheLineAndNeverPrint) {
  const double nan = std::nan("");
  PlotSeries s{"s", {{0, 0}, {1, 1}, {nan, 2}, {3, HUGE_VAL}, {1e200, -1e300}, {4, 4}, {5, 5}}, PlotPoint{nan, 1},
               PlotPoint{1e200, 0}, {}};
  const std::string svg = write_svg({s}, PlotOptions{});
  EXPECT_EQ(svg.find("class=\"apex\""), std::string::npos);
  EXPECT_EQ(svg.find("class=\"impact\""), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_EQ(path_points(svg).size(), 4u);
  const std::size_t d = svg.find(" d=\"", svg.find("class=\"trajectory\""));
  const std::string path = svg.substr(d, svg.find('"', d + 4) - d);
  EXPECT_EQ(count(path, "M"), 2u) << path;
}

TEST(WriteSvgTest, EqualScaleKeepsShapes) {
  // (0,0) -> (100,0) -> (100,10): 100 units across, 10 up.
  PlotSeries s{"s", {{0, 0}, {100, 0}, {100, 10}}, std::nullopt, std::nullopt, {}};
  PlotOptions opt;
  opt.equal_scale = true;
  const auto pts = path_points(write_svg({s}, opt));
  ASSERT_EQ(pts.size(), 3u);
  const double across = pts[1][0] - pts[0][0], up = pts[1][1] - pts[2][1];
  EXPECT_NEAR(across / up, 10.0, 10.0 * 2.0 * kPxTol / up);
}

TEST(WriteSvgTest, ColoursDifferAndCycle) {
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < 9; ++i) seen.insert(series_colour(i));
  EXPECT_EQ(seen.size(), 9u);
  EXPECT_EQ(series_colour(9), series_colour(0));
}

TEST(WriteSvgTest, LongLegendIsCut) {
  std::vector<PlotSeries> many;
  for (int i = 0; i < 15; ++i) many.push_back({fmt::format("s{}", i), {{0, 0}, {1, double(i)}}, {}, {}, {}});
  many[0].name = std::string(60, 'n');
  const std::string svg = write_svg(many, PlotOptions{});
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 15u);
  EXPECT_EQ(count(svg, "class=\"swatch\""), 11u);
  EXPECT_NE(svg.find(">and 4 more</text>"), std::string::npos);
  EXPECT_NE(svg.find(">" + std::string(47, 'n') + "\xE2\x80\xA6</text>"), std::string::npos);
}

TEST(CsvTest, QuotedFieldsAndSeries) {
  const CsvTable t = parse_csv("t,x,y,scenario\r\n0,0,0,\"a, \"\"b\"\"\"\n1,1,,\"a, \"\"b\"\"\"\n0,0,0,\"c\nd\"\n\n", "f.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][3], "a, \"b\"");
  EXPECT_EQ(t.rows[2][3], "c\nd");
  EXPECT_EQ(t.lines[2], 4u);
  EXPECT_TRUE(std::isnan(csv_number(t, 1, 2)));
  const auto series = csv_series(t, "x", "y", "f");
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].name, "a, \"b\"");
  EXPECT_EQ(series[0].points.size(), 2u);
  EXPECT_EQ(series[1].name, "c\nd");
}

TEST(ColumnsTest, CsvHeaderIsTheDocumentedOrder) {
  // docs/scenario-format.md "Output": the column order scripts depend on.
  EXPECT_EQ(trajectory_csv_header(Columns::all(), true), "t,x,y,z,vx,vy,vz,speed,re,cd,mach,spin,cl,mass,thrust,scenario,event\n");
  Columns drag_only;
  drag_only.mask = 0xFFu | 0x700u;  // the 8 state columns, re, cd, mach
  EXPECT_EQ(trajectory_csv_header(drag_only, false), "t,x,y,z,vx,vy,vz,speed,re,cd,mach\n");
}

TEST(ColumnsTest, LookupAndLabels) {
  const TrajectoryColumn* vy = find_trajectory_column("vy");
  ASSERT_NE(vy, nullptr);
  EXPECT_EQ(column_label(*vy, UnitSystem::english), "vy (ft/s)");
  EXPECT_EQ(column_label(*find_trajectory_column("x"), UnitSystem::si), "x (m)");
  EXPECT_EQ(column_label(*find_trajectory_column("t"), UnitSystem::english), "t (s)");
  EXPECT_EQ(column_label(*find_trajectory_column("re"), UnitSystem::si), "re");
  EXPECT_EQ(find_trajectory_column("vq"), nullptr);
}

TEST(TrajectorySeriesTest, MarkersAtApexAndImpactInScenarioUnits) {
  constexpr double kFtTol = 1e-6;  // ft
  const std::vector<Scenario> batch =
      parse_scenarios(R"({"units":"english","launch":{"speed":190,"angle":30}})", {"t", ""}, {});
  ASSERT_EQ(batch.size(), 1u);
  const Scenario& sc = batch.front();
  std::vector<Sample> rows;
  const Summary sum = solve(sc.problem, SolveOptions{0.1}, [&](const Sample& r) { rows.push_back(r); });
  const PlotSeries s =
      trajectory_series(sc, sum, rows, *find_trajectory_column("x"), *find_trajectory_column("y"), sc.units);
  ASSERT_TRUE(s.impact && s.apex);
  EXPECT_NEAR(s.impact->x, 970.91667939, kFtTol);  // the book's Table 6-1 range, ft
  EXPECT_NEAR(s.impact->y, 0.0, kFtTol);
  EXPECT_NEAR(s.apex->y, from_si(sum.apex.value().x[1], Dim::length, UnitSystem::english), kFtTol);
  EXPECT_NEAR(s.points.back().x, s.impact->x, kFtTol);
  EXPECT_EQ(s.points.size(), rows.size());
}

}  // namespace
}  // namespace traj::io
