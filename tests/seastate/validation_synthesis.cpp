// Irregular-sea synthesis: 4 sigma of a 3-hour record against the sampling scatter of the
// amplitude model (derivation in docs/seastates.md, "Sampling scatter"), reproducibility bit
// for bit, and no repetition within 1800 s. Sea state SS7 of SSC-423 Table 3 (24.6 ft, 15 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "gw/seastate.h"
#include "gw/units.h"

using namespace gw::sea;
using gw::units::pi;

namespace {
constexpr double T_record = 3 * 3600.0, dt = 0.5;
constexpr size_t M = static_cast<size_t>(T_record / dt);

SeaParams ss7(uint64_t seed, Amplitudes a) {
  SeaParams p;
  p.spectrum.hs_m = gw::units::ft_to_m(24.6);
  p.spectrum.tp_s = 15.0;
  p.amplitudes = a;
  p.seed = seed;
  p.speed_ms = 0;
  return p;
}

// Mean of cos(W t_j + psi) over t_j = j dt, j < M, has modulus D(W) <= 1 (Dirichlet kernel).
double dirichlet(double W) {
  const double x = 0.5 * W * dt;
  const double s = std::sin(x);
  if (std::abs(s) < 1e-300) return 1.0;
  return std::abs(std::sin(M * x) / (M * s));
}

// Variance of the sample variance (1/M) sum eta_j^2 over the random phases (and, for the
// Rayleigh model, amplitudes), given the component frequencies: docs/seastates.md eq. (S1)/(S2).
double predicted_var_of_variance(const Sea& sea) {
  const auto& c = sea.components();
  const bool ray = sea.params().amplitudes == Amplitudes::rayleigh;
  double v = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    const double Ei = c[i].bin_energy, D2 = std::pow(dirichlet(2 * c[i].omega), 2);
    v += ray ? Ei * Ei * (1 + D2) : 0.5 * Ei * Ei * D2;
    for (size_t j = i + 1; j < c.size(); ++j)
      v += 2 * Ei * c[j].bin_energy *
           (std::pow(dirichlet(c[i].omega - c[j].omega), 2) + std::pow(dirichlet(c[i].omega + c[j].omega), 2));
  }
  return v;
}

double expected_variance(const Sea& sea) {
  double e = 0;
  for (const auto& c : sea.components()) e += c.bin_energy;
  return e;
}

double sample_hs(const Sea& sea) {
  const auto eta = sea.elevation_series(0, 0, 0, dt, M);
  double s2 = 0;
  for (double e : eta) s2 += e * e;
  return 4 * std::sqrt(s2 / M);  // about the known zero mean
}
}  // namespace

TEST(Synthesis, ThreeHourHsWithinSamplingScatter) {
  for (Amplitudes am : {Amplitudes::deterministic, Amplitudes::rayleigh}) {
    const int n_seed = 24;
    double sum = 0, sum2 = 0, var_pred = 0, e_mean = 0;
    for (int s = 1; s <= n_seed; ++s) {
      Sea sea(ss7(static_cast<uint64_t>(s), am));
      const double E = expected_variance(sea);
      // Equal-energy bins leave 2 x 1e-4 of m0 outside the band: the expectation is 4 sqrt(E).
      EXPECT_NEAR(E / sea.spectrum().moment(0), 1 - 2e-4, 1e-9);
      const double hs_expected = 4 * std::sqrt(E);
      // Delta method: sd(4 sigma) = 4 sd(sigma^2) / (2 sigma).
      const double sd = 2 * std::sqrt(predicted_var_of_variance(sea)) / std::sqrt(E);
      const double hs = sample_hs(sea);
      // issue 2: within three times the expected sampling scatter of the amplitude model.
      EXPECT_LT(std::abs(hs - hs_expected), 3 * sd)
          << (am == Amplitudes::rayleigh ? "rayleigh" : "deterministic") << " seed " << s << " hs " << hs
          << " expected " << hs_expected << " sd " << sd;
      sum += hs - hs_expected, sum2 += (hs - hs_expected) * (hs - hs_expected);
      var_pred += sd * sd, e_mean += hs_expected;
    }
    const double mean = sum / n_seed, sd_emp = std::sqrt(sum2 / n_seed - mean * mean);
    const double sd_pred = std::sqrt(var_pred / n_seed);
    std::printf("%s: Hs %.4f m, 3-h record 4 sigma: mean dev %+.4f m, sd %.4f m (predicted %.4f m, %.2f %%)\n",
                am == Amplitudes::rayleigh ? "rayleigh" : "deterministic", e_mean / n_seed, mean, sd_emp, sd_pred,
                100 * sd_pred / (e_mean / n_seed));
    // The scatter over 24 seeds agrees with the prediction: the sample sd of 24 draws is
    // within +-0.15 of the true sd (relative, one standard error); allow 3 of them.
    EXPECT_GT(sd_emp / sd_pred, 0.55);
    EXPECT_LT(sd_emp / sd_pred, 1.45);
    EXPECT_LT(std::abs(mean), 3 * sd_pred / std::sqrt(double(n_seed)));
  }
}

TEST(Synthesis, SameSeedBitForBit) {
  for (Bins b : {Bins::equal_energy, Bins::equal_width}) {
    SeaParams p = ss7(20030423, Amplitudes::rayleigh);
    p.bins = b;
    p.spreading_s = 3;
    p.speed_ms = 7.7;
    p.depth_m = 80;
    Sea a(p), c(p);
    const auto x = a.elevation_series(10, 2, 0, 0.17, 5000), y = c.elevation_series(10, 2, 0, 0.17, 5000);
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0);
    const auto ka = a.evaluate({3, 4, -5}, 77.7), kc = c.evaluate({3, 4, -5}, 77.7);
    // Member by member (the struct has alignment padding).
    auto same = [](const auto& u, const auto& v) { return std::memcmp(&u, &v, sizeof u) == 0; };
    EXPECT_TRUE(same(ka.eta, kc.eta) && same(ka.deta_dt, kc.deta_dt) && same(ka.deta_dt_frame, kc.deta_dt_frame) &&
                same(ka.p_dynamic, kc.p_dynamic));
    EXPECT_TRUE(std::memcmp(ka.velocity.data(), kc.velocity.data(), 3 * sizeof(double)) == 0 &&
                std::memcmp(ka.acceleration.data(), kc.acceleration.data(), 3 * sizeof(double)) == 0 &&
                std::memcmp(ka.slope.data(), kc.slope.data(), 2 * sizeof(double)) == 0);
    p.seed += 1;
    Sea d(p);
    EXPECT_NE(d.elevation_series(10, 2, 0, 0.17, 10), a.elevation_series(10, 2, 0, 0.17, 10));
  }
}

namespace {
// Largest |normalised autocorrelation| of a record for lags in [lag_min, lag_max].
double max_autocorrelation(const std::vector<double>& x, double lag_min, double lag_max, double* at) {
  const size_t n = x.size();
  const size_t k0 = static_cast<size_t>(lag_min / dt), k1 = static_cast<size_t>(lag_max / dt);
  double best = 0;
  for (size_t k = k0; k <= k1; ++k) {
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t j = 0; j + k < n; ++j) sxy += x[j] * x[j + k], sxx += x[j] * x[j], syy += x[j + k] * x[j + k];
    const double r = sxy / std::sqrt(sxx * syy);
    if (std::abs(r) > best) best = std::abs(r), *at = k * dt;
  }
  return best;
}
}  // namespace

// benchmarks.md: N equally spaced components repeat after 2 pi / d omega. Jittered frequencies
// do not repeat: the autocorrelation stays small for every lag up to 1800 s (a repeat gives 1).
TEST(Synthesis, NoRepetitionWithin1800s) {
  const size_t n = static_cast<size_t>(3600 / dt);
  for (Bins b : {Bins::equal_energy, Bins::equal_width}) {
    SeaParams p = ss7(5, Amplitudes::deterministic);
    p.bins = b;
    // Equal-width bins put most of the energy in the few bins near the peak; with 200 of them
    // the record is made of ~20 effective components and its autocorrelation is large by
    // chance (not by repetition), so that option is tested with 1000.
    if (b == Bins::equal_width) p.n_components = 1000;
    Sea sea(p);
    double e1 = 0, e2 = 0;
    for (const auto& c : sea.components()) e1 += c.bin_energy, e2 += c.bin_energy * c.bin_energy;
    const auto x = sea.elevation_series(0, 0, 0, dt, n);
    double at = 0;
    const double r = max_autocorrelation(x, 60, 1800, &at);
    std::printf("%s bins, N = %d (effective %.0f): max |autocorrelation| for lags 60..1800 s = %.3f at %.1f s\n",
                b == Bins::equal_energy ? "equal-energy" : "equal-width", p.n_components, e1 * e1 / e2, r, at);
    EXPECT_LT(r, 0.35);
    // Control: the same components moved to the harmonics of d omega = 2 pi / 900 s repeat
    // at 900 s, and the detector sees it.
    const double dw = 2 * pi / 900;
    std::vector<double> y(n, 0.0);
    for (const auto& c : sea.components()) {
      const double w = std::max(1.0, std::round(c.omega / dw)) * dw;
      for (size_t j = 0; j < n; ++j) y[j] += c.amplitude * std::cos(w * j * dt + c.phase);
    }
    EXPECT_GT(max_autocorrelation(y, 60, 1200, &at), 0.99);
    EXPECT_NEAR(at, 900.0, dt);
  }
}
