// The Earth's rotation, shooters' wind and the twist through the CLI: the
// keys, their units, --set/--vary/montecarlo reaching them, the summary
// fields, and the equivalences a user may rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_traj.hpp"

namespace traj::test {
namespace {

double field(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\":");
  if (p == std::string::npos) return NAN;
  return std::stod(json.substr(p + key.size() + 3));
}

// A field of the summary's "impact" object.
double impact(const std::string& json, const std::string& key) {
  const auto p = json.find("\"impact\":");
  return p == std::string::npos ? NAN : field(json.substr(p), key);
}

// The .308 of the shipped scenarios with a wind of its own.
std::string rifle(const std::string& wind, const std::string& body_extra = "") {
  return R"({"units":"english","body":{"mass":"168 gr","diameter":"0.308 in")" + body_extra +
         R"(},"drag":{"model":"G1","bc":0.462},"launch":{"speed":2650,"angle":0.06533,"height":100},"wind":)" + wind +
         "}";
}

TEST(WindFromTest, EqualsTheVectorExactly) {
  // from 90 (the right) blows toward -z; 0 is a headwind (-x), 180 a tailwind, 270 from the left.
  const struct {
    const char* from;
    const char* velocity;
  } cases[] = {{"90", R"([0, 0, "-10 mph"])"},
               {"\"90 deg\"", R"([0, 0, "-10 mph"])"},
               {"0", R"(["-10 mph", 0, 0])"},
               {"180", R"(["10 mph", 0, 0])"},
               {"270", R"([0, 0, "10 mph"])"},
               {"-90", R"([0, 0, "10 mph"])"},
               {"450", R"([0, 0, "-10 mph"])"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.from);
    const RunResult a = run_traj({"run", "-"}, rifle(std::string(R"({"speed":"10 mph","from":)") + c.from + "}"));
    const RunResult b = run_traj({"run", "-"}, rifle(std::string(R"({"velocity":)") + c.velocity + "}"));
    ASSERT_EQ(a.rc, 0) << a.err;
    ASSERT_EQ(b.rc, 0) << b.err;
    EXPECT_EQ(a.out, b.out);
  }
  // From the right pushes the bullet left (-z).
  const RunResult s = run_traj({"summary", "-"}, rifle(R"({"speed":"10 mph","from":90})"));
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_LT(impact(s.out, "z"), -5.0) << s.out;  // ft, at the impact
}

TEST(WindFromTest, ReachedBySetAndVary) {
  // --set writes the same keys; a sweep of `from` turns the drift around.
  const RunResult s = run_traj({"sweep", "-", "--vary", "wind.from=90,270", "--format", "csv"},
                               rifle(R"({"speed":"10 mph","from":0})"));
  ASSERT_EQ(s.rc, 0) << s.err;
  const auto ls = lines(s.out);
  ASSERT_EQ(ls.size(), 3u) << s.out;
  const double left = csv_value(ls[0], ls[1], "impact_z"), right = csv_value(ls[0], ls[2], "impact_z");
  EXPECT_LT(left, -5.0);
  EXPECT_NEAR(right, -left, 1e-9 * std::fabs(left));  // mirror images
  // Half the crosswind, about half the drift (the drift is nearly linear in a crosswind).
  const RunResult m = run_traj({"summary", "-", "--set", "wind.speed=5 mph"}, rifle(R"({"speed":"10 mph","from":90})"));
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_NEAR(impact(m.out, "z"), 0.5 * left, 0.01 * std::fabs(left));
}

// Linear drag F = -k (v - w) decouples the axes: with tau = m / k, a launch at v0
// along x gives x(t) = x0 + v0 tau (1 - e^(-t/tau)), and the lateral velocity
// relaxes toward the wind of the segment the body is in, so z(t) is known in
// closed form on each side of the switch time t_s, where x(t_s) = x0 + until.
TEST(WindSegmentsTest, SwitchAtTheGivenDownrangeDistance) {
  const double tau = 10.0, v0 = 100.0, x0 = 50.0, until = 300.0, w1 = -4.0, w2 = 3.0;
  const std::string s =
      R"({"launch":{"velocity":[100,0,0],"height":500,"x":50},"body":{"mass":1},"drag":{"linear":0.1},)"
      R"("wind":{"segments":[{"until":300,"speed":4,"from":90},{"speed":3,"from":270}]}})";
  const RunResult r = run_traj({"run", "-", "--interval", "0.25"}, s);
  ASSERT_EQ(r.rc, 0) << r.err;
  const double ts = -tau * std::log(1.0 - until / (v0 * tau));
  const auto z_at = [&](double t) {
    if (t <= ts) return w1 * (t - tau * (1.0 - std::exp(-t / tau)));
    const double zs = w1 * (ts - tau * (1.0 - std::exp(-ts / tau)));
    const double vs = w1 * (1.0 - std::exp(-ts / tau));
    return zs + w2 * (t - ts) + (vs - w2) * tau * (1.0 - std::exp(-(t - ts) / tau));
  };
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 40u);
  std::size_t before = 0, after = 0;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const double t = csv_value(ls[0], ls[i], "t");
    EXPECT_NEAR(csv_value(ls[0], ls[i], "x"), x0 + v0 * tau * (1.0 - std::exp(-t / tau)), 1e-7) << t;
    // 1e-6 m: the integrator steps across the wind's jump with its error control only.
    EXPECT_NEAR(csv_value(ls[0], ls[i], "z"), z_at(t), 1e-6) << t;
    (t < ts ? before : after) += 1;
  }
  EXPECT_GT(before, 10u);
  EXPECT_GT(after, 10u);
  // A segment's until in yd is a distance from the launch point; --vary reaches it.
  const RunResult v = run_traj({"sweep", "-", "--vary", "wind.segments.0.until=300,1e6", "--format", "csv"}, s);
  ASSERT_EQ(v.rc, 0) << v.err;
  const auto vl = lines(v.out);
  ASSERT_EQ(vl.size(), 3u);
  EXPECT_NEAR(csv_value(vl[0], vl[1], "impact_time"), csv_value(ls[0], ls.back(), "t"), 1e-9);
  EXPECT_LT(csv_value(vl[0], vl[2], "impact_z"), -10.0);  // the first segment all the way: all to the left
}

TEST(WindSegmentsTest, BeyondTheLastUntilTheTopLevelWindBlows) {
  // The top-level wind applies past the last `until`; with an open last segment it cannot act: a warning.
  const std::string base = R"({"launch":{"velocity":[100,0,0],"height":500},"body":{"mass":1},"drag":{"linear":0.1},)";
  const RunResult closed = run_traj(
      {"summary", "-"}, base + R"("wind":{"speed":3,"from":270,"segments":[{"until":300,"speed":4,"from":90}]}})");
  const RunResult open = run_traj(
      {"summary", "-"}, base + R"("wind":{"segments":[{"until":300,"speed":4,"from":90},{"speed":3,"from":270}]}})");
  ASSERT_EQ(closed.rc, 0) << closed.err;
  ASSERT_EQ(open.rc, 0) << open.err;
  EXPECT_EQ(closed.out, open.out);
  EXPECT_TRUE(closed.err.empty()) << closed.err;
  const RunResult unused = run_traj(
      {"summary", "-"}, base + R"("wind":{"speed":3,"from":270,"segments":[{"speed":4,"from":90}]}})");
  ASSERT_EQ(unused.rc, 0) << unused.err;
  EXPECT_NE(unused.err.find("wind.speed: has no effect: the last of wind.segments runs to the end of the flight"),
            std::string::npos)
      << unused.err;
}

const std::string kArtillery = source_path("scenarios/artillery_155mm_coriolis.json");

TEST(EarthCliTest, ArtilleryDriftsRightAndEastLengthens) {
  const RunResult e = run_traj({"sweep", kArtillery, "--vary", "earth.azimuth=90,270", "--format", "csv"});
  ASSERT_EQ(e.rc, 0) << e.err;
  const auto ls = lines(e.out);
  ASSERT_EQ(ls.size(), 3u);
  const RunResult off = run_traj({"summary", kArtillery, "--set", "earth.rotation=0", "--format", "csv"});
  ASSERT_EQ(off.rc, 0) << off.err;
  const auto ol = lines(off.out);
  const double range0 = csv_value(ol[0], ol[1], "impact_x");
  // 45 deg N: to the right (+z) both ways; east (Eotvos lift) longer, west shorter, by about the same.
  const double east = csv_value(ls[0], ls[1], "impact_x") - range0, west = csv_value(ls[0], ls[2], "impact_x") - range0;
  EXPECT_GT(csv_value(ls[0], ls[1], "impact_z"), 30.0);
  EXPECT_GT(csv_value(ls[0], ls[2], "impact_z"), 30.0);
  EXPECT_GT(east, 20.0);
  EXPECT_LT(west, -20.0);
  EXPECT_NEAR(east, -west, 0.05 * east);
}

TEST(EarthCliTest, ZeroRotationEqualsNoEarthBlock) {
  const std::string base = R"({"launch":{"speed":300,"angle":40},"body":{"mass":2,"diameter":0.1},"drag":{"cd":0.4})";
  const RunResult a = run_traj({"run", "-"}, base + "}");
  const RunResult b = run_traj({"run", "-"}, base + R"(,"earth":{"latitude":45,"azimuth":90,"rotation":0}})");
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(b.err.find("earth: has no effect with rotation 0"), std::string::npos) << b.err;
  // And the closed form still answers a vacuum shot with rotation 0; with the rotation on, the numeric solver does.
  const RunResult v = run_traj({"summary", "-"}, R"({"launch":{"speed":30,"angle":40},"earth":{"latitude":45,"azimuth":90,"rotation":0}})");
  EXPECT_NE(v.out.find("\"solver\":\"analytic\""), std::string::npos) << v.out;
  const RunResult n = run_traj({"summary", "-"}, R"({"launch":{"speed":30,"angle":40},"earth":{"latitude":45,"azimuth":90}})");
  EXPECT_NE(n.out.find("\"solver\":\"numeric\""), std::string::npos) << n.out;
  const RunResult an = run_traj({"summary", "-", "--solver", "analytic"},
                                R"({"launch":{"speed":30,"angle":40},"earth":{"latitude":45,"azimuth":90}})");
  EXPECT_EQ(an.rc, 2);
  EXPECT_NE(an.err.find("(the Earth's rotation is on)"), std::string::npos) << an.err;
}

TEST(EarthCliTest, LatitudeUnitsAndMonteCarlo) {
  // "0.7853981633974483 rad" is 45 deg; south of the equator the drift turns left.
  const RunResult d = run_traj({"summary", kArtillery, "--format", "csv"});
  const RunResult r = run_traj({"summary", kArtillery, "--set", "earth.latitude=0.7853981633974483 rad", "--format", "csv"});
  const RunResult s = run_traj({"summary", kArtillery, "--set", "earth.latitude=-45", "--format", "csv"});
  ASSERT_EQ(d.rc, 0) << d.err;
  ASSERT_EQ(r.rc, 0) << r.err;
  ASSERT_EQ(s.rc, 0) << s.err;
  const auto dl = lines(d.out), rl = lines(r.out), sl = lines(s.out);
  EXPECT_NEAR(csv_value(dl[0], dl[1], "impact_z"), csv_value(rl[0], rl[1], "impact_z"), 1e-9);
  EXPECT_LT(csv_value(sl[0], sl[1], "impact_z"), -30.0);
  // Monte Carlo draws reach earth.latitude and earth.azimuth.
  const RunResult m = run_traj({"montecarlo", kArtillery, "--samples", "8", "--seed", "3", "--vary-uniform",
                                "earth.latitude=40,50", "--vary-normal", "earth.azimuth=90,5"});
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_NE(m.out.find("impact"), std::string::npos) << m.out;
  // Out of range through --set: exit 2 naming the path.
  const RunResult bad = run_traj({"summary", kArtillery, "--set", "earth.latitude=91"});
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.err.find("earth.latitude: must be between -90 and 90 deg, got 91 deg"), std::string::npos) << bad.err;
  const RunResult bad_sweep = run_traj({"sweep", kArtillery, "--vary", "earth.latitude=80,100"});
  EXPECT_NE(bad_sweep.rc, 0);
  EXPECT_NE((bad_sweep.out + bad_sweep.err).find("earth.latitude"), std::string::npos);
}


TEST(TwistCliTest, StabilityFactorAndSpinDriftInTheSummary) {
  const RunResult r = run_traj({"summary", source_path("scenarios/rifle_308_spin_drift.json"), "--format", "csv"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u);
  // The two columns follow max_mach, in the JSON's order.
  EXPECT_NE(ls[0].find(",max_mach,stability_factor,spin_drift,"), std::string::npos) << ls[0];
  const double sg = csv_value(ls[0], ls[1], "stability_factor");
  EXPECT_NEAR(sg, 1.70774, 1e-4);  // Miller, 2650 ft/s, 59 degF and 29.92 inHg (tests/unit/spin_drift_test.cpp)
  // The run ends on the target plane (1000 yd): the drift there, in inches as the range table's.
  const double t = csv_value(ls[0], ls[1], "target_time");
  // Litz: 1.25 (Sg + 1.2) t^1.83 in, to the right.
  EXPECT_NEAR(csv_value(ls[0], ls[1], "target_spin_drift"), 1.25 * (sg + 1.2) * std::pow(t, 1.83), 1e-12);
  // JSON: the same fields; left-hand twist drifts left.
  const RunResult j = run_traj({"summary", source_path("scenarios/rifle_308_spin_drift.json"), "--set",
                                "body.twist_direction=left"});
  ASSERT_EQ(j.rc, 0) << j.err;
  EXPECT_NEAR(field(j.out, "stability_factor"), sg, 1e-12);
  EXPECT_NEAR(field(j.out, "spin_drift"), -csv_value(ls[0], ls[1], "target_spin_drift"), 1e-12);
  // No twist: empty fields, no JSON keys.
  const RunResult n = run_traj({"summary", source_path("scenarios/rifle_308_g1.json")});
  ASSERT_EQ(n.rc, 0) << n.err;
  EXPECT_EQ(n.out.find("stability_factor"), std::string::npos) << n.out;
  EXPECT_EQ(n.out.find("spin_drift"), std::string::npos) << n.out;
}

TEST(TwistCliTest, TwistSpellings) {
  // "1:12 in", "12 in", "1 ft" and a bare 1 (feet, in an English scenario) are one twist; --vary reaches it.
  double sg = NAN;
  for (const char* twist : {"\"1:12 in\"", "\"12 in\"", "\"1 ft\"", "1", "\"1:304.8 mm\""}) {
    SCOPED_TRACE(twist);
    const RunResult r = run_traj(
        {"summary", "-"}, rifle(R"({"speed":0,"from":0})", std::string(R"(,"length":"1.215 in","twist":)") + twist));
    ASSERT_EQ(r.rc, 0) << r.err;
    const double v = field(r.out, "stability_factor");
    if (std::isnan(sg)) sg = v;
    EXPECT_NEAR(v, sg, 1e-12 * sg);
  }
  const RunResult v = run_traj({"sweep", source_path("scenarios/rifle_308_spin_drift.json"), "--vary",
                                "body.twist=10 in,12 in", "--format", "csv"});
  ASSERT_EQ(v.rc, 0) << v.err;
  const auto vl = lines(v.out);
  ASSERT_EQ(vl.size(), 3u) << v.out;
  // Sg goes as 1 / twist^2.
  EXPECT_NEAR(csv_value(vl[0], vl[1], "stability_factor") / csv_value(vl[0], vl[2], "stability_factor"), 1.44, 1e-12);
}

TEST(TwistCliTest, WarningsForTwistsThatCannotAct) {
  // Without drag the twist does nothing; a slow twist that cannot stabilise the bullet is flagged.
  const RunResult a = run_traj(
      {"summary", "-"},
      R"({"launch":{"speed":800},"body":{"mass":0.01,"diameter":0.0078,"length":0.03,"twist":"1:10 in"}})");
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_NE(a.err.find("body.twist: has no effect without drag"), std::string::npos) << a.err;
  EXPECT_EQ(a.out.find("spin_drift"), std::string::npos) << a.out;
  const RunResult b = run_traj({"summary", source_path("scenarios/rifle_308_spin_drift.json"), "--set",
                                "body.twist=\"1:20 in\""});
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_NE(b.err.find("body.twist: stability factor 0.615 < 1"), std::string::npos) << b.err;
}

}  // namespace
}  // namespace traj::test
