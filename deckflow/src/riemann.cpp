#include "gw/deckflow/riemann.h"

#include <algorithm>
#include <cmath>

namespace gw::deckflow {

namespace {

// f_K(h) and its derivative: the velocity jump across the K wave for star depth h
// (shock branch for h > hK, rarefaction branch otherwise).
inline void fk(double h, double hK, double cK, double g, double& f, double& df) {
  if (h > hK) {
    const double gk = std::sqrt(0.5 * g * (h + hK) / (h * hK));
    f = (h - hK) * gk;
    df = gk - g * (h - hK) / (4.0 * gk * h * h);
  } else {
    const double c = std::sqrt(g * h);
    f = 2.0 * (c - cK);
    df = g / c;
  }
}

double star_depth(double hL, double uL, double hR, double uR, double g) {
  const double cL = std::sqrt(g * hL), cR = std::sqrt(g * hR);
  // Two-rarefaction estimate as the initial guess (exact when both waves are rarefactions).
  double c0 = 0.5 * (cL + cR) - 0.25 * (uR - uL);
  double h = std::max(c0 * c0 / g, 1e-12 * std::max(hL, hR));
  for (int it = 0; it < 60; ++it) {
    double fL, dL, fR, dR;
    fk(h, hL, cL, g, fL, dL);
    fk(h, hR, cR, g, fR, dR);
    const double f = fL + fR + uR - uL;
    double hn = h - f / (dL + dR);
    if (hn <= 0) hn = 0.5 * h;
    const bool done = std::abs(hn - h) <= 1e-14 * (hn + h);
    h = hn;
    if (done) break;
  }
  return h;
}

}  // namespace

RiemannState exact_riemann(double hL, double uL, double hR, double uR, double g) {
  RiemannState s;
  if (hL <= 0 && hR <= 0) return s;
  const double cL = std::sqrt(g * std::max(hL, 0.0)), cR = std::sqrt(g * std::max(hR, 0.0));
  if (hL <= 0) {  // right rarefaction into a dry left bed; front at uR - 2cR
    s.from_left = false;
    if (0.0 <= uR - 2.0 * cR) return s;
    if (0.0 >= uR + cR) {
      s.h = hR, s.u = uR;
      return s;
    }
    const double c = (2.0 * cR - uR) / 3.0;
    s.h = c * c / g, s.u = -c;
    return s;
  }
  if (hR <= 0) {  // left rarefaction into a dry right bed; front at uL + 2cL
    if (0.0 >= uL + 2.0 * cL) return s;
    if (0.0 <= uL - cL) {
      s.h = hL, s.u = uL;
      return s;
    }
    const double c = (uL + 2.0 * cL) / 3.0;
    s.h = c * c / g, s.u = c;
    return s;
  }
  if (2.0 * (cL + cR) <= uR - uL) {  // the two rarefactions open a dry middle region
    if (0.0 <= uL - cL) return {hL, uL, true};
    if (0.0 < uL + 2.0 * cL) {
      const double c = (uL + 2.0 * cL) / 3.0;
      return {c * c / g, c, true};
    }
    if (0.0 <= uR - 2.0 * cR) return {0.0, 0.0, true};
    if (0.0 < uR + cR) {
      const double c = (2.0 * cR - uR) / 3.0;
      return {c * c / g, -c, false};
    }
    return {hR, uR, false};
  }
  const double hs = star_depth(hL, uL, hR, uR, g);
  double fL, dL, fR, dR;
  fk(hs, hL, cL, g, fL, dL);
  fk(hs, hR, cR, g, fR, dR);
  const double us = 0.5 * (uL + uR) + 0.5 * (fR - fL);
  const double cs = std::sqrt(g * hs);
  if (0.0 <= us) {  // x = 0 left of the contact
    if (hs > hL) {
      const double SL = uL - cL * std::sqrt(0.5 * (hs + hL) * hs / (hL * hL));
      return 0.0 <= SL ? RiemannState{hL, uL, true} : RiemannState{hs, us, true};
    }
    if (0.0 <= uL - cL) return {hL, uL, true};
    if (0.0 >= us - cs) return {hs, us, true};
    const double c = (uL + 2.0 * cL) / 3.0;
    return {c * c / g, c, true};
  }
  if (hs > hR) {
    const double SR = uR + cR * std::sqrt(0.5 * (hs + hR) * hs / (hR * hR));
    return 0.0 >= SR ? RiemannState{hR, uR, false} : RiemannState{hs, us, false};
  }
  if (0.0 >= uR + cR) return {hR, uR, false};
  if (0.0 <= us + cs) return {hs, us, false};
  const double c = (2.0 * cR - uR) / 3.0;
  return {c * c / g, -c, false};
}

double wall_depth(double h, double un, double g) {
  if (h <= 0) return 0.0;
  const double c = std::sqrt(g * h);
  if (un <= 0) {  // rarefaction: u* = 0 = un - 2 (c* - c), so c* = c + un/2 (dry if < 0)
    const double cs = c + 0.5 * un;
    return cs > 0 ? cs * cs / g : 0.0;
  }
  // shock: (h* - h) sqrt(g/2 (h* + h)/(h* h)) = un
  double hs = h + un * std::sqrt(h / g) + 0.25 * un * un / g;  // above the root: f convex-ish
  for (int it = 0; it < 60; ++it) {
    double f, df;
    fk(hs, h, c, g, f, df);
    double hn = hs - (f - un) / df;
    if (hn <= h) hn = 0.5 * (hs + h);
    const bool done = std::abs(hn - hs) <= 1e-15 * hn;
    hs = hn;
    if (done) break;
  }
  return hs;
}

void wall_depth_n(int n, const double* h, const double* un, const double* g, double* hs) {
  // Dry, still and receding water have closed forms; the states moving towards the wall (a
  // shock: Newton on f(h*) = un) are gathered in chunks of 8 and iterated together while any of
  // them has not converged, a lane that has keeping its value (the scalar loop's break). Spare
  // lanes repeat the first state.
  constexpr int W = 8;
  int idx[W];
  int k = 0;
  while (k < n) {
    int m = 0;
    for (; k < n && m < W; ++k) {
      const double hh = h[k], uu = un[k], gg = g[k];
      if (hh <= 0) {
        hs[k] = 0.0;
      } else if (uu <= 0) {
        const double c = std::sqrt(gg * hh);
        const double cs = c + 0.5 * uu;
        hs[k] = cs > 0 ? cs * cs / gg : 0.0;
      } else {
        idx[m++] = k;
      }
    }
    if (m == 0) continue;
    double H[W], U[W], G[W], C[W], X[W], A[W];
    for (int l = 0; l < W; ++l) {
      const int s = idx[l < m ? l : 0];
      H[l] = h[s], U[l] = un[s], G[l] = g[s];
    }
#pragma omp simd
    for (int l = 0; l < W; ++l) {
      const double hh = H[l], uu = U[l], gg = G[l];
      C[l] = std::sqrt(gg * hh);
      X[l] = hh + uu * std::sqrt(hh / gg) + 0.25 * uu * uu / gg;
      A[l] = 1.0;
    }
    for (int it = 0; it < 60; ++it) {
      double any = 0;
#pragma omp simd reduction(+ : any)
      for (int l = 0; l < W; ++l) {
        const double x = X[l], hK = H[l], gg = G[l];
        // fk(x, hK, cK, g): shock branch for x > hK, rarefaction otherwise.
        const double gk = std::sqrt(0.5 * gg * (x + hK) / (x * hK));
        const double fs = (x - hK) * gk, dfs = gk - gg * (x - hK) / (4.0 * gk * x * x);
        const double cr = std::sqrt(gg * x);
        const double fr = 2.0 * (cr - C[l]), dfr = gg / cr;
        const bool shock = x > hK;
        const double f = shock ? fs : fr, df = shock ? dfs : dfr;
        double hn = x - (f - U[l]) / df;
        hn = hn <= hK ? 0.5 * (x + hK) : hn;
        const bool done = std::abs(hn - x) <= 1e-15 * hn;
        const bool a = A[l] > 0;
        X[l] = a ? hn : x;
        A[l] = a && !done ? 1.0 : 0.0;
        any += A[l];
      }
      if (!(any > 0)) break;
    }
    for (int l = 0; l < m; ++l) hs[idx[l]] = X[l];
  }
}

}  // namespace gw::deckflow
