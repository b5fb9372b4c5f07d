// Spectrum moments, JONSWAP normalisation, cos-2s spreading, dispersion and encounter
// frequency against the closed forms in ../shared/reference/benchmarks.md ("Waves").
#include <gtest/gtest.h>

#include <cmath>

#include "gw/seastate.h"
#include "gw/units.h"

using namespace gw::sea;
using gw::units::pi;

namespace {
SpectrumParams bret(double hs, double tp) {
  SpectrumParams p;
  p.hs_m = hs;
  p.tp_s = tp;
  return p;
}
}  // namespace

// benchmarks.md: 4 sqrt(m0) = Hs for the Bretschneider spectrum; tolerance 0.1 % (issue 2).
TEST(Spectrum, BretschneiderHsFromM0) {
  for (double tp : {10.0, 12.0, 15.0, 17.0}) {
    const double hs = gw::units::ft_to_m(24.6);
    Spectrum s(bret(hs, tp));
    EXPECT_NEAR(4 * std::sqrt(s.moment(0)) / hs, 1.0, 1e-3) << "Tp " << tp;
  }
}

// benchmarks.md: T1 = 2 pi m0/m1 = 0.7718 Tp and Tz = 2 pi sqrt(m0/m2) = 0.7104 Tp (4 figures).
TEST(Spectrum, BretschneiderPeriodRatios) {
  Spectrum s(bret(7.5, 15.0));
  const double t1 = 2 * pi * s.moment(0) / s.moment(1);
  const double tz = 2 * pi * std::sqrt(s.moment(0) / s.moment(2));
  EXPECT_NEAR(t1 / 15.0, 0.7718, 0.00005 + 1e-6);
  EXPECT_NEAR(tz / 15.0, 0.7104, 0.00005 + 1e-6);
  // Closed forms from m_n = A/4 B^{(n-4)/4} Gamma(1 - n/4): T1/Tp = 1.25^{-1/4}/Gamma(3/4),
  // Tz/Tp = 1.25^{-1/4}/pi^{1/4}.
  EXPECT_NEAR(t1 / 15.0, std::pow(1.25, -0.25) / std::tgamma(0.75), 1e-6);
  EXPECT_NEAR(tz / 15.0, std::pow(1.25, -0.25) / std::sqrt(std::sqrt(pi)), 1e-6);
}

// The spectrum peaks at the modal period for both shapes.
TEST(Spectrum, PeakAtModalFrequency) {
  for (Shape sh : {Shape::bretschneider, Shape::jonswap}) {
    SpectrumParams p = bret(5.0, 12.0);
    p.shape = sh;
    Spectrum s(p);
    const double wp = 2 * pi / 12.0;
    EXPECT_GT(s(wp), s(wp * 0.995));
    EXPECT_GT(s(wp), s(wp * 1.005));
  }
}

// issue 2 / benchmarks.md: JONSWAP Hs within 0.1 % after normalisation. The usual factor
// 1 - 0.287 ln(gamma) is within about 0.1 % at gamma = 3.3 (benchmarks.md); ours is exact.
TEST(Spectrum, JonswapNormalised) {
  for (double gamma : {1.0, 2.0, 3.3, 5.0, 7.0}) {
    SpectrumParams p = bret(7.5, 15.0);
    p.shape = Shape::jonswap;
    p.gamma = gamma;
    Spectrum s(p);
    EXPECT_NEAR(4 * std::sqrt(s.moment(0)) / 7.5, 1.0, 1e-3) << gamma;
    // The normalisation found by quadrature is within 0.3 % (in m0) of 1 - 0.287 ln(gamma) at 3.3.
    if (gamma == 3.3) {
      EXPECT_NEAR(s.normalisation() / (1 - 0.287 * std::log(gamma)), 1.0, 3e-3);
    }
    if (gamma == 1.0) {
      EXPECT_NEAR(s.normalisation(), 1.0, 1e-6);
    }
  }
  // Peak enhancement: S(wp) is gamma times the Bretschneider value, times the normalisation.
  SpectrumParams p = bret(7.5, 15.0);
  Spectrum b(p);
  p.shape = Shape::jonswap;
  Spectrum j(p);
  const double wp = 2 * pi / 15.0;
  EXPECT_NEAR(j(wp) / b(wp), 3.3 * j.normalisation(), 1e-9);
}

TEST(Spectrum, CumulativeInverse) {
  Spectrum s(bret(7.5, 15.0));
  const double m0 = s.moment(0);
  for (double f : {1e-5, 1e-3, 0.1, 0.5, 0.9, 0.999, 0.99999}) {
    const double w = s.omega_at_fraction(f);
    EXPECT_NEAR(s.cumulative(w) / m0, f, 1e-9 + 1e-7 * f) << f;
  }
  // Median of the Bretschneider energy: exp(-B w^-4) = 1/2 -> w = wp (1.25/ln 2)^{1/4}.
  const double wp = 2 * pi / 15.0;
  EXPECT_NEAR(s.omega_at_fraction(0.5), wp * std::pow(1.25 / std::log(2.0), 0.25), 1e-7);
}

TEST(Spreading, Cos2sIntegratesToOne) {
  for (double s : {1.0, 2.0, 10.0, 75.0}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += cos2s_density(-pi + (i + 0.5) * 2 * pi / n, s) * 2 * pi / n;
    EXPECT_NEAR(sum, 1.0, 1e-6) << s;
  }
  EXPECT_NEAR(cos2s_normaliser(1.0), 1.0 / pi, 1e-12);  // G(1) = 2 Gamma(2)^2 / (pi Gamma(3)) = 1/pi
}

// benchmarks.md: deep water T = 10 s -> k = 0.04024 rad/m, lambda = 156.13 m; T = 6 s ->
// lambda = 56.21 m; h = 10 m, T = 10 s -> lambda = 92.37 m (rounding of the published figures).
TEST(Dispersion, BenchmarkNumbers) {
  EXPECT_NEAR(wave_number(2 * pi / 10), 0.04024, 0.000005);
  EXPECT_NEAR(wave_length(2 * pi / 10), 156.13, 0.005);
  EXPECT_NEAR(wave_length(2 * pi / 6), 56.21, 0.005);
  EXPECT_NEAR(wave_length(2 * pi / 10, 10.0), 92.37, 0.005);
  // The root satisfies the dispersion relation to round-off, and tends to deep water.
  const double w = 0.8, k = wave_number(w, 25.0);
  EXPECT_NEAR(gw::units::g * k * std::tanh(k * 25.0), w * w, 1e-13);
  EXPECT_NEAR(wave_number(w, 1e4), w * w / gw::units::g, 1e-15);
  // Shallow-water limit: k -> w / sqrt(g h).
  EXPECT_NEAR(wave_number(0.01, 2.0) / (0.01 / std::sqrt(gw::units::g * 2.0)), 1.0, 1e-5);
}

// benchmarks.md: omega_e = omega - k U cos(beta); head seas (180 deg) raise it; in following
// seas omega_e peaks at g/(4U), reached at omega = g/(2U).
TEST(Encounter, HeadAndFollowingSeas) {
  const double U = gw::units::kn_to_ms(18), w = 0.5, k = wave_number(w);
  EXPECT_NEAR(encounter_frequency(w, k, U, pi), w + k * U, 1e-15);
  EXPECT_NEAR(encounter_frequency(w, k, U, pi / 2), w, 1e-15);
  const double g = gw::units::g;
  double best = -1, best_w = 0;
  for (int i = 1; i < 200000; ++i) {
    const double wi = i * 1e-5 * 2;
    const double we = encounter_frequency(wi, wave_number(wi), U, 0.0);
    if (we > best) best = we, best_w = wi;
  }
  EXPECT_NEAR(best, g / (4 * U), 1e-9);
  EXPECT_NEAR(best_w, g / (2 * U), 2e-5);
}

TEST(Describe, EchoesEveryParameter) {
  SeaParams p;
  p.spectrum = bret(7.5, 15.0);
  p.seed = 12345;
  const std::string d = describe(p);
  for (const char* k : {"sea.hs_m = 7.5", "sea.tp_s = 15", "sea.spectrum = \"bretschneider\"", "sea.seed = 12345",
                        "sea.depth_m = inf", "sea.n_components = 200", "sea.amplitudes = \"deterministic\""})
    EXPECT_NE(d.find(k), std::string::npos) << k << "\n" << d;
}
