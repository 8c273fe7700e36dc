// DenseSegment's nested form (n = 4, 5, 8) and locate_crossing's Newton
// iteration against polynomials with known values, slopes and roots.
#include <gtest/gtest.h>

#include <cmath>

#include "events.hpp"
#include "integrators/dense.hpp"

namespace traj {
namespace {

constexpr double kValueTol = 1e-13;  // dimensionless, polynomial values of order 1
constexpr double kTimeTol = 1e-13;   // s, event tolerance passed to locate_crossing

// A segment on [t0, t0 + h] with pseudo-random coefficients in every slot.
DenseSegment segment(int n, double t0, double h) {
  DenseSegment d;
  d.t0 = t0;
  d.h = h;
  d.n = n;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < 8; ++i) d.r[k][i] = std::sin(1.3 * k + 0.7 * i + 0.1);
  return d;
}

// The nested form written out term by term.
double reference(const DenseSegment& d, double t, int i) {
  const double th = (t - d.t0) / d.h, th1 = 1.0 - th;
  double acc = d.r[d.n - 1][i];
  for (int k = d.n - 2; k >= 0; --k) acc = d.r[k][i] + (k % 2 == 0 ? th : th1) * acc;
  return acc;
}

TEST(DenseEventsTest, NestedFormAndSlopeForEachDegree) {
  for (int n : {4, 5, 8}) {
    SCOPED_TRACE(n);
    const DenseSegment d = segment(n, 2.0, 0.5);
    for (double t : {2.0, 2.1, 2.37, 2.5}) {
      for (int i : {0, 3, 6}) {
        EXPECT_NEAR(d.at(t, i), reference(d, t, i), kValueTol);
        EXPECT_NEAR(d.at(t)[i], reference(d, t, i), kValueTol);
        const double dt = 1e-6;  // s, central difference step
        const double fd = (reference(d, t + dt, i) - reference(d, t - dt, i)) / (2 * dt);
        EXPECT_NEAR(d.at_with_slope(t, i).second, fd, 1e-6 * (1.0 + std::fabs(fd)));
        EXPECT_NEAR(d.at_with_slope(t, i).first, reference(d, t, i), kValueTol);
      }
    }
  }
}

TEST(DenseEventsTest, HermiteReproducesCubicAndEndPoints) {
  // y(t) = 1 + 2t - 3t^2 + 0.5t^3 on [0, 2] is reproduced exactly by the cubic Hermite.
  auto y = [](double t) { return 1 + 2 * t - 3 * t * t + 0.5 * t * t * t; };
  auto dy = [](double t) { return 2 - 6 * t + 1.5 * t * t; };
  StateVec x0 = StateVec::Zero(), f0 = StateVec::Zero(), x1 = StateVec::Zero(), f1 = StateVec::Zero();
  x0[1] = y(0);
  f0[1] = dy(0);
  x1[1] = y(2);
  f1[1] = dy(2);
  const DenseSegment d = DenseSegment::hermite(0.0, 2.0, x0, f0, x1, f1);
  for (double t : {0.0, 0.3, 1.1, 2.0}) EXPECT_NEAR(d.at(t, 1), y(t), kValueTol);
  // y(1) = 0.5, y(2) = -3: one root in [1, 2]; the reference is bisection on y itself.
  double lo = 1.0, hi = 2.0;
  for (int k = 0; k < 200; ++k) (y(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(locate_crossing(d, 1, 0.0, 1.0, 2.0, kTimeTol), 0.5 * (lo + hi), 10 * kTimeTol);
  // A level crossed from below (y rising on [0, 0.3]).
  const double level = y(0.2);
  EXPECT_NEAR(locate_crossing(d, 1, level, 0.0, 0.3, kTimeTol), 0.2, 10 * kTimeTol);
}

TEST(DenseEventsTest, CrossingAtAnEndAndNoCrossing) {
  StateVec x0 = StateVec::Zero(), f = StateVec::Zero(), x1 = StateVec::Zero();
  x0[1] = 1.0;
  x1[1] = -1.0;
  f[1] = -2.0;  // y = 1 - 2t on [0, 1]
  const DenseSegment d = DenseSegment::hermite(0.0, 1.0, x0, f, x1, f);
  EXPECT_NEAR(locate_crossing(d, 1, 0.0, 0.0, 1.0, kTimeTol), 0.5, kTimeTol);
  EXPECT_EQ(locate_crossing(d, 1, 1.0, 0.0, 1.0, kTimeTol), 0.0);   // level at the start
  EXPECT_EQ(locate_crossing(d, 1, -1.0, 0.0, 1.0, kTimeTol), 1.0);  // level at the end
  EXPECT_EQ(locate_crossing(d, 1, 5.0, 0.0, 1.0, kTimeTol), 0.0);   // never reached: the nearer end
}

}  // namespace
}  // namespace traj
