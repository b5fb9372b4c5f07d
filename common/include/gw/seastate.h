// Sea states: wave spectra, dispersion, encounter frequency and irregular-sea synthesis
// as a sum of linear (Airy) components. Equations and the sampling model: docs/seastates.md.
//
// Frames (docs/conventions.md): the earth frame is fixed; the seakeeping frame moves with the
// ship's mean velocity U along earth +x and coincides with the earth frame at t = 0, so a
// seakeeping point (x, y, z) is at earth (x + U t, y, z). Directions are the direction the
// waves travel, counter-clockwise from +x; the mean direction is the heading beta (pi = head).
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gw/units.h"

namespace gw::sea {

inline constexpr double deep = std::numeric_limits<double>::infinity();

// ---- dispersion -------------------------------------------------------------------------
// Wave number k of omega^2 = g k tanh(k h); h = deep gives k = omega^2 / g.
double wave_number(double omega, double depth = deep);
double wave_length(double omega, double depth = deep);  // 2 pi / k
// omega_e = omega - k U cos(beta): the frequency seen from the seakeeping frame.
double encounter_frequency(double omega, double k, double speed, double beta);

// ---- spectra ----------------------------------------------------------------------------
enum class Shape { bretschneider, jonswap };

struct SpectrumParams {
  double hs_m = 0;   // significant wave height 4 sqrt(m0)
  double tp_s = 0;   // modal (peak) period
  Shape shape = Shape::bretschneider;
  double gamma = 3.3;                  // JONSWAP peak enhancement (>= 1)
  double sigma_a = 0.07, sigma_b = 0.09;  // JONSWAP peak widths below / above omega_p
};

// One-sided point spectrum S(omega) [m^2 s/rad]. Bretschneider (two-parameter
// Pierson-Moskowitz) S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4); JONSWAP multiplies it by
// gamma^r and by the constant that restores m0 = Hs^2/16 exactly (found by quadrature).
class Spectrum {
 public:
  explicit Spectrum(const SpectrumParams& p);
  double operator()(double omega) const;
  double omega_p() const { return wp_; }
  const SpectrumParams& params() const { return p_; }
  // Normalisation constant applied to the JONSWAP shape (1 for Bretschneider); compare the
  // usual approximation 1 - 0.287 ln(gamma).
  double normalisation() const { return c_; }
  // Spectral moment m_n = int_0^inf w^n S dw (n <= 3), by quadrature + the analytic w^-5 tail.
  double moment(int n) const;
  // int_0^omega S dw, and its inverse as a fraction of m0 (0 < f < 1).
  double cumulative(double omega) const;
  double omega_at_fraction(double f) const;

 private:
  double shape(double omega) const;  // without c_
  SpectrumParams p_;
  double wp_ = 0, c_ = 1;
  // Tabulated cumulative energy on [0, w_max] (trapezoid-corrected Simpson), for the
  // inverse CDF used in discretisation.
  std::vector<double> w_, cum_;
  double w_max_ = 0, tail_ = 0;
};

// cos-2s spreading D(theta) = G(s) cos^{2s}(theta/2), |theta| <= pi, int D = 1.
double cos2s_density(double theta, double s);
double cos2s_normaliser(double s);

// ---- reproducible random numbers --------------------------------------------------------
// splitmix64 (seeding) and xoshiro256** (D. Blackman, S. Vigna); integer arithmetic only,
// so a seed gives the same stream on every platform and standard library.
uint64_t splitmix64(uint64_t& state);
class Rng {
 public:
  explicit Rng(uint64_t seed, uint64_t stream = 0);
  uint64_t next();
  // Uniform in [0, 1) from the top 53 bits: k * 2^-53, exactly representable.
  double uniform();
  // Uniform in (0, 1]: for logarithms.
  double uniform_pos();

 private:
  std::array<uint64_t, 4> s_;
};

// ---- synthesis --------------------------------------------------------------------------
enum class Bins {
  equal_energy,  // N bins of equal energy; frequency drawn by inverse CDF within its bin
  equal_width,   // N equal-width bins; frequency uniform (jittered) within its bin
};
enum class Amplitudes {
  deterministic,  // a = sqrt(2 E_bin) (= sqrt(2 S dw) with the bin integral)
  rayleigh,       // a^2 / 2 exponential with mean E_bin: a = sqrt(-2 E_bin ln u)
};

struct SeaParams {
  SpectrumParams spectrum;
  double heading_rad = gw::units::pi;     // mean wave direction beta (pi = head seas)
  double spreading_s = 0;                  // cos-2s exponent; 0 = long-crested
  int n_components = 200;
  Bins bins = Bins::equal_energy;
  Amplitudes amplitudes = Amplitudes::deterministic;
  // Energy left out below and above the band, each as a fraction of m0.
  double tail_fraction = 1e-4;
  double depth_m = deep;
  double speed_ms = 0;  // mean forward speed U of the seakeeping frame (along earth +x)
  uint64_t seed = 1;
};

// "key = value" lines of every parameter (for Provenance::resolved_inputs and logs).
std::string describe(const SeaParams& p);

struct Component {
  double omega = 0;      // rad/s, absolute (earth-frame) frequency
  double k = 0;          // rad/m
  double amplitude = 0;  // m
  double phase = 0;      // rad, in [0, 2 pi)
  double direction = 0;  // rad, direction of travel (earth/seakeeping axes)
  double omega_e = 0;    // encounter frequency omega - k U cos(direction)
  double bin_energy = 0; // m^2, E_bin = int_bin S dw (the amplitude's expected a^2/2)
};

enum class Frame { earth, seakeeping };

// Linear incident-wave field at a point. velocity/acceleration are of the water particles
// relative to the earth, in (earth = seakeeping) axes; acceleration is the local time
// derivative at an earth-fixed point (to linear order the particle acceleration).
// Below the calm level the Airy depth functions apply; above it (z > 0) the values at
// z = 0 are used (constant extension). p_dynamic = rho g sum a Zp(z) cos(phase) is the
// dynamic part; the total linear gauge pressure below the calm level is -rho g z + p_dynamic.
struct Kinematics {
  double eta = 0;          // free-surface elevation above the calm level at (x, y)
  double deta_dt = 0;      // d eta / dt at the earth-fixed point
  double deta_dt_frame = 0;  // d eta / dt following the frame point (= deta_dt for earth)
  Eigen::Vector2d slope = Eigen::Vector2d::Zero();  // (d eta/dx, d eta/dy)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double p_dynamic = 0;
};

class Sea {
 public:
  explicit Sea(const SeaParams& p);
  const SeaParams& params() const { return p_; }
  const Spectrum& spectrum() const { return spec_; }
  const std::vector<Component>& components() const { return c_; }
  double variance() const;  // sum a^2/2 of this realisation
  double band_low() const { return band_lo_; }
  double band_high() const { return band_hi_; }

  double elevation(double x, double y, double t, Frame f = Frame::seakeeping) const;
  Kinematics evaluate(const Eigen::Vector3d& r, double t, Frame f = Frame::seakeeping,
                      double rho = 1025.0) const;
  // Elevation at a fixed point of the frame at t0 + i dt, i < n.
  std::vector<double> elevation_series(double x, double y, double t0, double dt, size_t n,
                                       Frame f = Frame::seakeeping) const;

 private:
  SeaParams p_;
  Spectrum spec_;
  std::vector<Component> c_;
  std::vector<double> kx_, ky_;  // k cos(direction), k sin(direction)
  double band_lo_ = 0, band_hi_ = 0;
};

// A set of points fixed in one frame (e.g. panel centroids at their mean position in the
// seakeeping frame): the spatial phase k.x + eps and the depth functions of every
// (point, component) are computed once, so a time costs 2 N transcendental calls plus
// O(N n_points) multiply-adds: cos(A - w t) = cos A cos wt + sin A sin wt. Results equal
// Sea::evaluate to round-off (not bit for bit); the same inputs give the same bits.
class FixedPoints {
 public:
  FixedPoints(const Sea& sea, std::vector<Eigen::Vector3d> points, Frame f = Frame::seakeeping,
              double rho = 1025.0);
  size_t size() const { return pts_.size(); }
  const std::vector<Eigen::Vector3d>& points() const { return pts_; }
  void elevation(double t, double* out) const;    // out[size()]
  void evaluate(double t, Kinematics* out) const;  // out[size()]

 private:
  const Sea* sea_;
  std::vector<Eigen::Vector3d> pts_;
  Frame frame_;
  double rho_;
  size_t nc_;
  std::vector<double> cs_, sn_, zu_, zw_, zp_;  // [n_point * n_component]
  std::vector<double> ex_, ey_;                 // [n_component] direction cosines
};

}  // namespace gw::sea
