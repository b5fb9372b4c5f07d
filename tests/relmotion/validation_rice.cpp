// Counting on a synthesised Gaussian sea against Rice's formula (S. O. Rice 1944/45): a
// stationary Gaussian process with moments m0, m2 up-crosses the level f at the mean rate
// (1/2 pi) sqrt(m2/m0) exp(-f^2 / (2 m0)). Relative elevation = SS7 wave elevation at a
// point minus a "freeboard" f; with no hysteresis, events are the up-crossings of f.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/relmotion.h"
#include "gw/seastate.h"
#include "gw/units.h"

using namespace gw;

TEST(RiceValidation, EventsOfASynthesisedSea) {
  sea::SeaParams p;
  p.spectrum.hs_m = units::ft_to_m(24.6);
  p.spectrum.tp_s = 15;
  p.seed = 99;
  p.amplitudes = sea::Amplitudes::rayleigh;  // Gaussian-like process
  p.n_components = 400;
  sea::Sea s(p);
  double m0 = 0, m2 = 0;
  for (const auto& c : s.components()) {
    m0 += 0.5 * c.amplitude * c.amplitude;
    m2 += 0.5 * c.amplitude * c.amplitude * c.omega * c.omega;
  }
  const double dt = 0.17, T = 6 * 3600.0;
  const size_t n = static_cast<size_t>(T / dt) + 1;
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = i * dt;
  sea::FixedPoints fp(s, {Eigen::Vector3d::Zero()}, sea::Frame::earth);
  const double sigma = std::sqrt(m0);
  const double levels[] = {0.0, 1.0 * sigma, 2.0 * sigma};
  std::vector<double> rel(n * 3);
  for (size_t i = 0; i < n; ++i) {
    double eta = 0;
    fp.elevation(t[i], &eta);
    for (int j = 0; j < 3; ++j) rel[i * 3 + j] = eta - levels[j];
  }
  relmotion::Params rp;
  rp.hysteresis_m = 0;
  const auto a = relmotion::analyse(t, rel, 3, rp);
  for (int j = 0; j < 3; ++j) {
    const double expected = (t.back() - t.front()) / (2 * units::pi) * std::sqrt(m2 / m0) *
                            std::exp(-levels[j] * levels[j] / (2 * m0));
    std::printf("level %.2f m (%.0f sigma): %d events, Rice %.1f, file-based Rice %.1f\n", levels[j], levels[j] / sigma,
                a.points[j].events, expected, a.points[j].rice_events);
    // Tolerance 4 / sqrt(expected): 3 Poisson standard deviations of the count plus a margin
    // for the clustering of up-crossings in wave groups (about 2000, 1200, 270 here).
    EXPECT_NEAR(a.points[j].events / expected, 1.0, 4 / std::sqrt(expected)) << j;
    // The file-side estimate (moments of the sampled record) agrees with the spectral one.
    EXPECT_NEAR(a.points[j].rice_events / expected, 1.0, 0.05) << j;
  }
}
