#include "gw/seastate.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "gw/errors.h"
#include "gw/units.h"

namespace gw::sea {

using gw::units::g;
using gw::units::pi;

// ---- dispersion -------------------------------------------------------------------------
double wave_number(double omega, double depth) {
  if (!(omega >= 0) || !std::isfinite(omega)) throw InternalError(fmt::format("wave_number: omega = {}", omega));
  if (!(depth > 0)) throw InternalError(fmt::format("wave_number: depth = {}", depth));
  const double k0 = omega * omega / g;
  if (omega == 0 || std::isinf(depth) || k0 * depth > 40) return k0;  // tanh(kh) = 1 to round-off
  // Newton on f(k) = g k tanh(kh) - w^2 from k0 / sqrt(tanh(k0 h)) (within a few % everywhere).
  double k = k0 / std::sqrt(std::tanh(k0 * depth));
  for (int it = 0; it < 60; ++it) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1 - th * th);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-15 * k) return k;
  }
  return k;  // converged to round-off oscillation
}

double wave_length(double omega, double depth) { return 2 * pi / wave_number(omega, depth); }

double encounter_frequency(double omega, double k, double speed, double beta) {
  return omega - k * speed * std::cos(beta);
}

// ---- spectra ----------------------------------------------------------------------------
namespace {
constexpr int n_table = 24000;     // quadrature intervals on [0, w_max]
constexpr double w_max_over_wp = 30.0;
}  // namespace

Spectrum::Spectrum(const SpectrumParams& p) : p_(p) {
  if (!(p.hs_m > 0) || !(p.tp_s > 0) || !std::isfinite(p.hs_m) || !std::isfinite(p.tp_s))
    throw InternalError(fmt::format("Spectrum: Hs = {} m, Tp = {} s (both must be > 0)", p.hs_m, p.tp_s));
  if (p.shape == Shape::jonswap && !(p.gamma >= 1 && p.sigma_a > 0 && p.sigma_b > 0))
    throw InternalError(fmt::format("Spectrum: JONSWAP gamma = {} (>= 1), sigma = {}, {}", p.gamma, p.sigma_a,
                                    p.sigma_b));
  wp_ = 2 * pi / p.tp_s;
  w_max_ = w_max_over_wp * wp_;
  // Beyond w_max the JONSWAP enhancement is 1 to round-off, and int_w^inf A w^-5 exp(-B w^-4)
  // = A/(4B) (1 - exp(-B w^-4)) exactly.
  const double A = 5.0 / 16.0 * p.hs_m * p.hs_m * std::pow(wp_, 4);
  const double B = 1.25 * std::pow(wp_, 4);
  const double tail_raw = A / (4 * B) * -std::expm1(-B / std::pow(w_max_, 4));
  w_.resize(n_table + 1);
  cum_.resize(n_table + 1);
  const double h = w_max_ / n_table;
  cum_[0] = 0;
  w_[0] = 0;
  double prev = shape(0);
  for (int i = 1; i <= n_table; ++i) {
    w_[i] = i * h;
    const double mid = shape((i - 0.5) * h), cur = shape(w_[i]);
    cum_[i] = cum_[i - 1] + h / 6 * (prev + 4 * mid + cur);  // Simpson per interval
    prev = cur;
  }
  const double m0_raw = cum_.back() + tail_raw;
  c_ = p.shape == Shape::jonswap ? (p.hs_m * p.hs_m / 16) / m0_raw : 1.0;
  for (double& v : cum_) v *= c_;
  tail_ = tail_raw * c_;
}

double Spectrum::shape(double w) const {
  if (w <= 0) return 0;
  const double r4 = std::pow(wp_ / w, 4);
  if (r4 > 700) return 0;  // exp underflow
  double s = 5.0 / 16.0 * p_.hs_m * p_.hs_m * r4 / w * std::exp(-1.25 * r4);
  if (p_.shape == Shape::jonswap) {
    const double sig = w <= wp_ ? p_.sigma_a : p_.sigma_b;
    const double d = (w - wp_) / (sig * wp_);
    s *= std::pow(p_.gamma, std::exp(-0.5 * d * d));
  }
  return s;
}

double Spectrum::operator()(double w) const { return c_ * shape(w); }

double Spectrum::moment(int n) const {
  if (n < 0 || n > 3) throw InternalError(fmt::format("Spectrum::moment: n = {} (0..3)", n));
  if (n == 0) return cum_.back() + tail_;
  const double h = w_max_ / n_table;
  auto f = [&](double w) { return std::pow(w, n) * (*this)(w); };
  double sum = 0, prev = 0;
  for (int i = 1; i <= n_table; ++i) {
    const double cur = f(i * h);
    sum += h / 6 * (prev + 4 * f((i - 0.5) * h) + cur);
    prev = cur;
  }
  // Tail: c A w^{n-5} (1 - B w^-4 + ...) integrated from w_max.
  const double A = c_ * 5.0 / 16.0 * p_.hs_m * p_.hs_m * std::pow(wp_, 4);
  const double B = 1.25 * std::pow(wp_, 4);
  sum += A * (std::pow(w_max_, n - 4) / (4 - n) - B * std::pow(w_max_, n - 8) / (8 - n));
  return sum;
}

double Spectrum::cumulative(double w) const {
  if (w <= 0) return 0;
  const double m0 = cum_.back() + tail_;
  if (w >= w_max_) {
    const double B = 1.25 * std::pow(wp_, 4);
    const double A = c_ * 5.0 / 16.0 * p_.hs_m * p_.hs_m * std::pow(wp_, 4);
    return m0 - A / (4 * B) * -std::expm1(-B / std::pow(w, 4));
  }
  const double h = w_max_ / n_table;
  const size_t i = std::min<size_t>(static_cast<size_t>(w / h), n_table - 1);
  const double a = w_[i], d = w - a;
  return cum_[i] + d / 6 * ((*this)(a) + 4 * (*this)(a + d / 2) + (*this)(w));
}

double Spectrum::omega_at_fraction(double f) const {
  if (!(f > 0 && f < 1)) throw InternalError(fmt::format("omega_at_fraction: f = {} (0 < f < 1)", f));
  const double m0 = cum_.back() + tail_;
  const double target = f * m0;
  if (target >= cum_.back()) {
    // Invert the analytic tail: m0 - target = A/(4B) (1 - exp(-B w^-4)).
    const double A = c_ * 5.0 / 16.0 * p_.hs_m * p_.hs_m * std::pow(wp_, 4);
    const double B = 1.25 * std::pow(wp_, 4);
    const double rem = (m0 - target) / (A / (4 * B));
    return std::pow(B / -std::log1p(-rem), 0.25);
  }
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), target);
  const size_t i = static_cast<size_t>(it - cum_.begin()) - 1;
  // Start from linear interpolation, then two Newton steps on cumulative(w) = target.
  double w = w_[i] + (w_[i + 1] - w_[i]) * (target - cum_[i]) / (cum_[i + 1] - cum_[i]);
  for (int it2 = 0; it2 < 3; ++it2) {
    const double s = (*this)(w);
    if (!(s > 0)) break;
    w = std::clamp(w - (cumulative(w) - target) / s, w_[i], w_[i + 1]);
  }
  return w;
}

double cos2s_normaliser(double s) {
  // G(s) = 2^{2s-1} Gamma(s+1)^2 / (pi Gamma(2s+1)), via lgamma to stay finite for large s.
  return std::exp((2 * s - 1) * std::log(2.0) + 2 * std::lgamma(s + 1) - std::lgamma(2 * s + 1)) / pi;
}

double cos2s_density(double theta, double s) {
  if (std::abs(theta) > pi) return 0;
  return cos2s_normaliser(s) * std::pow(std::cos(theta / 2), 2 * s);
}

// ---- random numbers ---------------------------------------------------------------------
uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Rng::Rng(uint64_t seed, uint64_t stream) {
  // Hash seed and stream separately so streams of one seed do not share splitmix states.
  uint64_t a = seed, b = stream ^ 0xD1B54A32D192ED03ull;
  uint64_t x = splitmix64(a) ^ (splitmix64(b) * 0xFF51AFD7ED558CCDull);
  for (auto& w : s_) w = splitmix64(x);
}

static inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
double Rng::uniform_pos() { return static_cast<double>((next() >> 11) + 1) * 0x1.0p-53; }

// ---- synthesis --------------------------------------------------------------------------
namespace {
enum Stream : uint64_t { phases = 1, frequencies = 2, amplitudes = 3, directions = 4 };

// Inverse CDF of cos-2s spreading, tabulated (the table is normalised numerically).
class SpreadingSampler {
 public:
  explicit SpreadingSampler(double s) {
    const int n = 4000;
    th_.resize(n + 1);
    cdf_.resize(n + 1);
    cdf_[0] = 0;
    th_[0] = -pi;
    auto d = [&](double t) { return std::pow(std::cos(t / 2), 2 * s); };
    const double h = 2 * pi / n;
    for (int i = 1; i <= n; ++i) {
      th_[i] = -pi + i * h;
      cdf_[i] = cdf_[i - 1] + h / 6 * (d(th_[i - 1]) + 4 * d(th_[i] - h / 2) + d(th_[i]));
    }
    for (double& c : cdf_) c /= cdf_.back();
  }
  double operator()(double u) const {
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    const size_t i = std::clamp<size_t>(static_cast<size_t>(it - cdf_.begin()), 1, cdf_.size() - 1) - 1;
    const double span = cdf_[i + 1] - cdf_[i];
    return th_[i] + (span > 0 ? (u - cdf_[i]) / span : 0.5) * (th_[i + 1] - th_[i]);
  }

 private:
  std::vector<double> th_, cdf_;
};
}  // namespace

std::string describe(const SeaParams& p) {
  const auto& s = p.spectrum;
  std::string out = fmt::format("sea.hs_m = {}\nsea.tp_s = {}\nsea.spectrum = \"{}\"\n", s.hs_m, s.tp_s,
                                s.shape == Shape::jonswap ? "jonswap" : "bretschneider");
  if (s.shape == Shape::jonswap)
    out += fmt::format("sea.jonswap_gamma = {}\nsea.sigma_a = {}\nsea.sigma_b = {}\n", s.gamma, s.sigma_a, s.sigma_b);
  out += fmt::format(
      "sea.heading_rad = {}\nsea.spreading_s = {}\nsea.n_components = {}\nsea.bins = \"{}\"\n"
      "sea.amplitudes = \"{}\"\nsea.tail_fraction = {}\nsea.depth_m = {}\nsea.speed_ms = {}\nsea.seed = {}\n",
      p.heading_rad, p.spreading_s, p.n_components, p.bins == Bins::equal_width ? "equal_width" : "equal_energy",
      p.amplitudes == Amplitudes::rayleigh ? "rayleigh" : "deterministic", p.tail_fraction,
      std::isinf(p.depth_m) ? std::string("inf") : fmt::format("{}", p.depth_m), p.speed_ms, p.seed);
  return out;
}

Sea::Sea(const SeaParams& p) : p_(p), spec_(p.spectrum) {
  if (p.n_components < 1) throw InternalError("Sea: n_components < 1");
  if (!(p.tail_fraction > 0 && p.tail_fraction < 0.1)) throw InternalError("Sea: tail_fraction not in (0, 0.1)");
  if (!(p.spreading_s >= 0)) throw InternalError("Sea: spreading_s < 0");
  const int n = p.n_components;
  const double m0 = spec_.moment(0);
  const double f_lo = p.tail_fraction, f_hi = 1 - p.tail_fraction;
  band_lo_ = spec_.omega_at_fraction(f_lo);
  band_hi_ = spec_.omega_at_fraction(f_hi);
  Rng r_phase(p.seed, phases), r_freq(p.seed, frequencies), r_amp(p.seed, amplitudes), r_dir(p.seed, directions);
  std::optional<SpreadingSampler> spread;
  if (p.spreading_s > 0) spread.emplace(p.spreading_s);
  c_.resize(n);
  for (int i = 0; i < n; ++i) {
    Component& c = c_[i];
    const double u = r_freq.uniform();
    if (p.bins == Bins::equal_energy) {
      // Stratified sampling of the energy distribution: bin i holds fractions
      // [f_lo + i df, f_lo + (i+1) df]; the frequency is the inverse CDF of a uniform point in it.
      const double df = (f_hi - f_lo) / n;
      c.omega = spec_.omega_at_fraction(f_lo + (i + u) * df);
      c.bin_energy = df * m0;
    } else {
      const double dw = (band_hi_ - band_lo_) / n;
      const double lo = band_lo_ + i * dw, hi = i + 1 == n ? band_hi_ : lo + dw;
      c.omega = lo + u * (hi - lo);
      c.bin_energy = spec_.cumulative(hi) - spec_.cumulative(lo);
    }
    c.amplitude = p.amplitudes == Amplitudes::deterministic ? std::sqrt(2 * c.bin_energy)
                                                            : std::sqrt(-2 * c.bin_energy * std::log(r_amp.uniform_pos()));
    c.phase = 2 * pi * r_phase.uniform();
    c.direction = p.heading_rad + (spread ? (*spread)(r_dir.uniform()) : 0.0);
    c.k = wave_number(c.omega, p.depth_m);
    c.omega_e = encounter_frequency(c.omega, c.k, p.speed_ms, c.direction);
  }
  kx_.resize(n);
  ky_.resize(n);
  for (int i = 0; i < n; ++i) {
    kx_[i] = c_[i].k * std::cos(c_[i].direction);
    ky_[i] = c_[i].k * std::sin(c_[i].direction);
  }
}

double Sea::variance() const {
  double v = 0;
  for (const auto& c : c_) v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

double Sea::elevation(double x, double y, double t, Frame f) const {
  double eta = 0;
  const bool sk = f == Frame::seakeeping;
  for (size_t i = 0; i < c_.size(); ++i) {
    const double w = sk ? c_[i].omega_e : c_[i].omega;
    eta += c_[i].amplitude * std::cos(kx_[i] * x + ky_[i] * y - w * t + c_[i].phase);
  }
  return eta;
}

std::vector<double> Sea::elevation_series(double x, double y, double t0, double dt, size_t n, Frame f) const {
  std::vector<double> out(n);
  for (size_t j = 0; j < n; ++j) out[j] = elevation(x, y, t0 + static_cast<double>(j) * dt, f);
  return out;
}

namespace {
struct DepthFactors {
  double zu, zw, zp;
};
// Airy depth functions: horizontal/pressure cosh k(z+h)/sinh kh, cosh k(z+h)/cosh kh,
// vertical sinh k(z+h)/sinh kh; deep water (or kh > 20, equal to round-off) e^{kz}.
DepthFactors depth_factors(double k, double z, double h) {
  if (std::isinf(h) || k * h > 20) {
    const double e = std::exp(k * z);
    return {e, e, e};
  }
  const double sh = std::sinh(k * h);
  return {std::cosh(k * (z + h)) / sh, std::sinh(k * (z + h)) / sh, std::cosh(k * (z + h)) / std::cosh(k * h)};
}
double clamp_depth(double z, double h) { return std::clamp(z, std::isinf(h) ? -deep : -h, 0.0); }
}  // namespace

Kinematics Sea::evaluate(const Eigen::Vector3d& r, double t, Frame f, double rho) const {
  Kinematics K;
  const bool sk = f == Frame::seakeeping;
  const double h = p_.depth_m;
  const double z = clamp_depth(r.z(), h);
  for (size_t i = 0; i < c_.size(); ++i) {
    const Component& c = c_[i];
    const double we = sk ? c.omega_e : c.omega;
    const double ph = kx_[i] * r.x() + ky_[i] * r.y() - we * t + c.phase;
    const double cp = std::cos(ph), sp = std::sin(ph);
    const auto [zu, zw, zp] = depth_factors(c.k, z, h);
    const double a = c.amplitude, w = c.omega;
    const double ex = std::cos(c.direction), ey = std::sin(c.direction);
    K.eta += a * cp;
    K.deta_dt += a * w * sp;
    K.deta_dt_frame += a * we * sp;
    K.slope += Eigen::Vector2d(-a * kx_[i] * sp, -a * ky_[i] * sp);
    const double uh = a * w * zu * cp, duh = a * w * w * zu * sp;
    K.velocity += Eigen::Vector3d(uh * ex, uh * ey, a * w * zw * sp);
    K.acceleration += Eigen::Vector3d(duh * ex, duh * ey, -a * w * w * zw * cp);
    K.p_dynamic += rho * g * a * zp * cp;
  }
  return K;
}

FixedPoints::FixedPoints(const Sea& sea, std::vector<Eigen::Vector3d> points, Frame f, double rho)
    : sea_(&sea), pts_(std::move(points)), frame_(f), rho_(rho), nc_(sea.components().size()) {
  const auto& c = sea.components();
  const size_t n = pts_.size() * nc_;
  cs_.resize(n), sn_.resize(n), zu_.resize(n), zw_.resize(n), zp_.resize(n);
  for (const auto& k : c) ex_.push_back(std::cos(k.direction)), ey_.push_back(std::sin(k.direction));
  for (size_t p = 0; p < pts_.size(); ++p) {
    const Eigen::Vector3d& r = pts_[p];
    const double z = clamp_depth(r.z(), sea.params().depth_m);
    for (size_t i = 0; i < nc_; ++i) {
      const double a = c[i].k * ex_[i] * r.x() + c[i].k * ey_[i] * r.y() + c[i].phase;
      const size_t q = p * nc_ + i;
      cs_[q] = std::cos(a);
      sn_[q] = std::sin(a);
      const auto d = depth_factors(c[i].k, z, sea.params().depth_m);
      zu_[q] = d.zu, zw_[q] = d.zw, zp_[q] = d.zp;
    }
  }
}

void FixedPoints::elevation(double t, double* out) const {
  const auto& c = sea_->components();
  std::vector<double> act(nc_), ast(nc_);
  for (size_t i = 0; i < nc_; ++i) {
    const double w = frame_ == Frame::seakeeping ? c[i].omega_e : c[i].omega;
    act[i] = c[i].amplitude * std::cos(w * t);
    ast[i] = c[i].amplitude * std::sin(w * t);
  }
  for (size_t p = 0; p < pts_.size(); ++p) {
    const double* cs = &cs_[p * nc_];
    const double* sn = &sn_[p * nc_];
    double eta = 0;
    for (size_t i = 0; i < nc_; ++i) eta += cs[i] * act[i] + sn[i] * ast[i];
    out[p] = eta;
  }
}

void FixedPoints::evaluate(double t, Kinematics* out) const {
  const auto& c = sea_->components();
  std::vector<double> ct(nc_), st(nc_);
  for (size_t i = 0; i < nc_; ++i) {
    const double w = frame_ == Frame::seakeeping ? c[i].omega_e : c[i].omega;
    ct[i] = std::cos(w * t);
    st[i] = std::sin(w * t);
  }
  for (size_t p = 0; p < pts_.size(); ++p) {
    Kinematics K;
    for (size_t i = 0; i < nc_; ++i) {
      const size_t q = p * nc_ + i;
      // phase = A - w t: cos = cos A cos wt + sin A sin wt, sin = sin A cos wt - cos A sin wt.
      const double cp = cs_[q] * ct[i] + sn_[q] * st[i];
      const double sp = sn_[q] * ct[i] - cs_[q] * st[i];
      const double a = c[i].amplitude, w = c[i].omega;
      const double we = frame_ == Frame::seakeeping ? c[i].omega_e : w;
      const double ex = ex_[i], ey = ey_[i];
      K.eta += a * cp;
      K.deta_dt += a * w * sp;
      K.deta_dt_frame += a * we * sp;
      K.slope += Eigen::Vector2d(-a * c[i].k * ex * sp, -a * c[i].k * ey * sp);
      const double uh = a * w * zu_[q] * cp, duh = a * w * w * zu_[q] * sp;
      K.velocity += Eigen::Vector3d(uh * ex, uh * ey, a * w * zw_[q] * sp);
      K.acceleration += Eigen::Vector3d(duh * ex, duh * ey, -a * w * w * zw_[q] * cp);
      K.p_dynamic += rho_ * units::g * a * zp_[q] * cp;
    }
    out[p] = K;
  }
}

}  // namespace gw::sea
