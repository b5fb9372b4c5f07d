#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "gw/errors.h"
#include "gw/structcheck/structcheck.h"

namespace gw::structcheck {

namespace {
// Roark's Formulas for Stress and Strain, Table 11.4 case 8a (all edges fixed, uniform load),
// beta1 at the centre of the long edge; ../shared/reference/benchmarks.md "Structure".
constexpr std::array<double, 6> kAspect = {1.0, 1.2, 1.4, 1.6, 1.8, 2.0};
constexpr std::array<double, 6> kBeta = {0.3078, 0.3834, 0.4356, 0.4680, 0.4872, 0.4974};
constexpr double kBetaInf = 0.5;

struct Rect {
  double width, z0, z1;  // a rectangle of the section between heights z0 < z1
};

std::vector<Rect> rects(const Member& m) {
  std::vector<Rect> r;
  const double t = m.plate_thickness;
  r.push_back({m.effective_breadth, 0.0, t});
  r.push_back({m.web_thickness, t, t + m.web_height});
  if (m.flange_width > 0 && m.flange_thickness > 0)
    r.push_back({m.flange_width, t + m.web_height, t + m.web_height + m.flange_thickness});
  return r;
}

double area_below(const std::vector<Rect>& rs, double z) {
  double a = 0;
  for (const auto& r : rs) a += r.width * std::clamp(z - r.z0, 0.0, r.z1 - r.z0);
  return a;
}
}  // namespace

double clamped_plate_k(double aspect) {
  if (!(aspect >= 1.0))
    throw InternalError("clamped_plate_k: aspect ratio a/b must be >= 1 (a the long side), got " +
                        std::to_string(aspect));
  if (std::isinf(aspect)) return kBetaInf;
  for (size_t i = 0; i + 1 < kAspect.size(); ++i) {
    if (aspect <= kAspect[i + 1]) {
      // Exact at the nodes: the weight is 0 or 1 there.
      double w = (aspect - kAspect[i]) / (kAspect[i + 1] - kAspect[i]);
      return w == 1.0 ? kBeta[i + 1] : kBeta[i] + w * (kBeta[i + 1] - kBeta[i]);
    }
  }
  // Beyond a/b = 2 the curve approaches the long-strip value 1/2; linear in b/a keeps the
  // infinity node exact and the slope finite.
  double u = 1.0 / aspect;  // in (0, 0.5)
  return kBetaInf + (kBeta.back() - kBetaInf) * (u / 0.5);
}

SectionProps stiffener_section(const Member& m) {
  SectionProps p;
  auto rs = rects(m);
  double a = 0, s = 0;
  for (const auto& r : rs) {
    double ar = r.width * (r.z1 - r.z0);
    a += ar;
    s += ar * 0.5 * (r.z0 + r.z1);
  }
  p.area = a;
  p.z_na = s / a;
  double inertia = 0;
  for (const auto& r : rs) {
    double h = r.z1 - r.z0, zc = 0.5 * (r.z0 + r.z1);
    inertia += r.width * h * h * h / 12.0 + r.width * h * (zc - p.z_na) * (zc - p.z_na);
  }
  p.inertia = inertia;
  const double depth = rs.back().z1;
  p.y_plate = p.z_na;
  p.y_flange = depth - p.z_na;
  // Plastic neutral axis: half the area on each side (area_below is monotone; bisection).
  double lo = 0, hi = depth;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * depth; ++it) {
    double mid = 0.5 * (lo + hi);
    (area_below(rs, mid) < 0.5 * a ? lo : hi) = mid;
  }
  p.z_pna = 0.5 * (lo + hi);
  double zp = 0;
  for (const auto& r : rs) {
    // integral of |z - z_pna| over the rectangle
    auto f = [&](double z) { double d = z - p.z_pna; return 0.5 * d * std::abs(d); };
    zp += r.width * (f(r.z1) - f(r.z0));
  }
  p.plastic_modulus = zp;
  return p;
}

MemberResult check_member(const Member& m, double pressure) {
  MemberResult r;
  r.member = m.name;
  r.kind = m.kind;
  r.pressure = pressure;
  r.allowable = m.check_haz ? m.material.haz_yield_pa : m.material.yield_pa;
  if (m.kind == Kind::plate) {
    const double b = m.short_side, a = m.long_side, t = m.thickness;
    const double k = clamped_plate_k(a / b);
    const double ratio2 = (b / t) * (b / t);
    r.stress = k * pressure * ratio2;
    r.first_yield_pressure = r.allowable / (k * ratio2);
    // Yield-line collapse of a clamped rectangular plate (hinge lines along the edges and the
    // usual envelope pattern): p_c = 12 M0 / (B^2 (sqrt(3 + beta^2) - beta)^2), B = b/2,
    // beta = b/a, M0 = sigma_y t^2 / 4 per unit length (Jones, Structural Impact, ch. 2).
    const double beta = b / a, bh = 0.5 * b;
    const double m0 = r.allowable * t * t / 4.0;
    const double q = std::sqrt(3.0 + beta * beta) - beta;
    r.collapse_pressure = 12.0 * m0 / (bh * bh * q * q);
  } else {
    const SectionProps sp = stiffener_section(m);
    const double w = pressure * m.spacing;       // N/m on one stiffener
    const double l2 = m.span * m.span;
    r.moment = w * l2 / 12.0;                    // clamped ends carry the largest moment
    r.stress_flange = r.moment * sp.y_flange / sp.inertia;
    r.stress_plate = r.moment * sp.y_plate / sp.inertia;
    r.stress = std::max(r.stress_flange, r.stress_plate);
    const double ymax = std::max(sp.y_flange, sp.y_plate);
    r.first_yield_pressure = r.allowable * sp.inertia / ymax * 12.0 / (m.spacing * l2);
    // Three hinges (both ends and midspan) of a clamped-clamped beam: w_c l^2 = 16 M_p.
    r.collapse_pressure = 16.0 * r.allowable * sp.plastic_modulus / (m.spacing * l2);
  }
  r.utilisation = r.stress / r.allowable;
  r.pass = r.utilisation <= 1.0;
  return r;
}

}  // namespace gw::structcheck
