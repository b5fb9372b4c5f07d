// Peak definition, the report's three statistics, the GPD fit and the most probable
// maximum against closed forms and samples of a known distribution.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gw/loads/loads.h"

using namespace gw::loads;

TEST(Peaks, OnePerUpcrossing) {
  std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<double> x = {2, 3, 0, 1, 5, 4, 5, 0, 0, 7};
  auto p = find_peaks(t, x, 1.0);
  // Excursions above 1: [0,1] (starts above), [4,6] (x = 1 at t = 3 is not above), [9] (open at end).
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].value, 3);
  EXPECT_EQ(p[0].time, 1);
  EXPECT_EQ(p[1].value, 5);
  EXPECT_EQ(p[1].time, 4);  // first of equal maxima
  EXPECT_EQ(p[2].value, 7);
}

TEST(Peaks, ThreeStatistics) {
  std::vector<double> t, x;
  // Seven triangular events of heights 1..7 separated by zeros.
  for (int e = 1; e <= 7; ++e)
    for (double v : {0.0, 0.5 * e, double(e), 0.5 * e}) {
      t.push_back(double(t.size()));
      x.push_back(v);
    }
  PeakOptions o;
  auto s = peak_stats(t, x, o);
  ASSERT_EQ(s.peaks.size(), 7u);  // threshold 0.05 * 7 = 0.35 < every event
  EXPECT_EQ(s.peaks.front(), 7);
  EXPECT_EQ(s.peaks.back(), 1);
  EXPECT_EQ(s.maximum, 7);
  EXPECT_DOUBLE_EQ(s.mean_highest_third, (7 + 6 + 5) / 3.0);  // ceil(7/3) = 3 peaks
  EXPECT_FALSE(s.fitted);  // fewer than 20 peaks, as in SSC-423
  auto dry = peak_stats(t, std::vector<double>(t.size(), 0.0), o);
  EXPECT_TRUE(dry.peaks.empty());
  EXPECT_EQ(dry.maximum, 0);
}

TEST(Gpd, PwmRecoversKnownParameters) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double xi : {-0.2, 0.0, 0.2}) {
    Gpd g{xi, 3.0};
    std::vector<double> y(20000);
    for (auto& v : y) v = gpd_excess(g, 1.0 - u(rng));
    auto f = fit_gpd_pwm(y);
    // PWM standard errors at n = 2e4 are ~0.01 for xi and ~1 % for sigma; 4 sigma bounds.
    EXPECT_NEAR(f.shape, xi, 0.04) << xi;
    EXPECT_NEAR(f.scale, 3.0, 0.12) << xi;
  }
}

TEST(Gpd, MostProbableMaximumClosedForms) {
  // Exponential excesses: the mode of the largest of N is sigma ln N.
  EXPECT_NEAR(gpd_most_probable_max_excess({0.0, 2.0}, 1000.0), 2.0 * std::log(1000.0), 1e-12);
  // General xi: the mode maximises N f F^(N-1); check against a fine scan.
  Gpd g{0.25, 1.5};
  const double n = 300;
  auto logpdf_max = [&](double y) {
    double z = 1 + g.shape * y / g.scale;
    double s = std::pow(z, -1 / g.shape);
    return std::log(n) - std::log(g.scale) - (1 / g.shape + 1) * std::log(z) + (n - 1) * std::log1p(-s);
  };
  double best = 0, bv = -INFINITY;
  for (double y = 0.001; y < 200; y += 0.001)
    if (logpdf_max(y) > bv) {
      bv = logpdf_max(y);
      best = y;
    }
  EXPECT_NEAR(gpd_most_probable_max_excess(g, n), best, 0.002);
  EXPECT_EQ(gpd_most_probable_max_excess(g, 0.5), 0.0);
  // Uniform excesses (xi = -1) on [0, sigma]: the largest of N is most probably sigma.
  EXPECT_EQ(gpd_most_probable_max_excess({-1.0, 2.0}, 50.0), 2.0);
}

namespace {
// 60 events over 1800 s with GPD-distributed heights above a small base.
void record(std::vector<double>& t, std::vector<double>& x, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dt = 0.1;
  for (int e = 0; e < 60; ++e) {
    double h = 1.0 + gpd_excess({0.1, 2.0}, 1.0 - u(rng));
    for (int k = 0; k < 300; ++k) {
      double s = k < 20 ? std::sin(3.14159265358979 * k / 20) : 0.0;
      t.push_back(dt * double(t.size()));
      x.push_back(h * s * s);
    }
  }
}
}  // namespace

TEST(Stats, FitAndDeterministicBootstrap) {
  std::vector<double> t, x;
  record(t, x, 11);
  PeakOptions o;
  o.threshold_fraction = 0.01;
  auto a = peak_stats(t, x, o);
  ASSERT_EQ(a.peaks.size(), 60u);
  ASSERT_TRUE(a.fitted);
  EXPECT_NEAR(a.peak_rate, 60 / (t.back() - t.front()), 1e-12);
  // The 3-hour maximum lies above the half-hour maximum (six times as many peaks) ...
  EXPECT_GT(a.mpm, a.mean_highest_third);
  // ... and inside its own interval.
  EXPECT_LE(a.ci_lo, a.mpm);
  EXPECT_GE(a.ci_hi, a.mpm);
  EXPECT_LT(a.ci_lo, a.ci_hi);
  // Same seed, bit-identical; another seed moves the interval.
  auto b = peak_stats(t, x, o);
  EXPECT_EQ(a.ci_lo, b.ci_lo);
  EXPECT_EQ(a.ci_hi, b.ci_hi);
  o.seed = 1;
  auto c = peak_stats(t, x, o);
  EXPECT_NE(a.ci_lo, c.ci_lo);
  EXPECT_EQ(a.mpm, c.mpm);
}
