#include "gw/deckflow/solver.h"

#include <omp.h>

#include <time.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gw/deckflow/riemann.h"
#include "gw/errors.h"

namespace gw::deckflow {

namespace {
// CPU time of the calling thread (the phase timers are diagnostics for bench/, not results).
double thread_cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

std::vector<BoundaryFace> Domain::boundary_candidates() const {
  std::vector<BoundaryFace> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!is_fluid(i, j)) continue;
      auto add = [&](int dir, int side) {
        BoundaryFace f;
        f.i = i, f.j = j, f.dir = dir, f.side = side;
        out.push_back(f);
      };
      if (!is_fluid(i - 1, j)) add(0, -1);
      if (!is_fluid(i + 1, j)) add(0, +1);
      if (!is_fluid(i, j - 1)) add(1, -1);
      if (!is_fluid(i, j + 1)) add(1, +1);
    }
  return out;
}

namespace {

inline double minmod(double a, double b) {
  // Written so that minmod(-b, -a) == -minmod(a, b) bit for bit (mirror symmetry).
  const double m = std::abs(a) < std::abs(b) ? a : b;
  return a * b > 0.0 ? m : 0.0;
}

// Monotonised-central limiter (van Leer 1977): |slope| <= 2 min(|a|, |b|), so the face depths
// h_i -+ slope/2 stay >= 0 like with minmod, but fronts and rarefactions stay sharper.
inline double mclim(double a, double b) {
  const double m = std::min(std::min(2.0 * std::abs(a), 2.0 * std::abs(b)), 0.5 * std::abs(a + b));
  return a * b > 0.0 ? (a > 0.0 ? m : -m) : 0.0;
}

inline double limit(double a, double b, bool mc) { return mc ? mclim(a, b) : minmod(a, b); }

// HLLC flux with hydrostatic reconstruction on one face, normal direction n, tangential t.
// L/R: reconstructed surface eta, depth h, velocities; hc, dz: the cell-centre depth and
// (face bed - centre bed) of each side, for the centred bed-slope term (Audusse et al. 2004,
// second order). fnL / fnR: normal-momentum flux as seen by the left / right cell.
// The expressions are arranged so that mirroring the face (swap sides, negate normal
// velocities) negates fh and ft and keeps fnL <-> fnR exactly.
inline void face_flux(double etaL, double hL, double unL, double utL, double hcL, double dzL, double etaR, double hR,
                      double unR, double utR, double hcR, double dzR, double g, double hdry, double& fh, double& fnL,
                      double& fnR, double& ft, double& smax) {
  const double zL = etaL - hL, zR = etaR - hR;
  const double zs = std::max(zL, zR);
  const double hLs = std::max(0.0, etaL - zs), hRs = std::max(0.0, etaR - zs);
  const double cL = std::sqrt(g * hLs), cR = std::sqrt(g * hRs);
  const double ustar = 0.5 * (unL + unR) + (cL - cR);
  const double cstar = 0.5 * (cL + cR) + 0.25 * (unL - unR);
  // A side shallower than hdry counts as dry for the wave speeds (front speed u + 2c of the
  // wet side), so the near-empty cells ahead of a wet/dry front do not slow it down. Every
  // case bounds the speeds of both states, which keeps HLL positive.
  const bool wL = hLs > hdry, wR = hRs > hdry;
  const double SLw = std::min(unL - cL, ustar - cstar), SRw = std::max(unR + cR, ustar + cstar);
  const double SLl = std::min(unL - cL, unR - cR), SRl = std::max(unL + 2.0 * cL, unR + cR);  // R nearly dry
  const double SLr = std::min(unR - 2.0 * cR, unL - cL), SRr = std::max(unR + cR, unL + cL);  // L nearly dry
  const double SLd = std::min(unL - cL, unR - cR), SRd = std::max(unL + cL, unR + cR);        // both
  const double SL = wL ? (wR ? SLw : SLl) : (wR ? SLr : SLd);
  const double SR = wL ? (wR ? SRw : SRl) : (wR ? SRr : SRd);
  const double qL = hLs * unL, qR = hRs * unR;
  const double FnL = qL * unL + 0.5 * g * hLs * hLs;
  const double FnR = qR * unR + 0.5 * g * hRs * hRs;
  const double den = SR - SL;
  const double inv = den > 0.0 ? 1.0 / den : 0.0;
  const double SLSR = SL * SR;
  const double fh_hll = ((SR * qL - SL * qR) + SLSR * (hRs - hLs)) * inv;
  const double fn_hll = ((SR * FnL - SL * FnR) + SLSR * (qR - qL)) * inv;
  const bool any = hLs > 0.0 || hRs > 0.0;
  const double fh0 = SL >= 0.0 ? qL : (SR <= 0.0 ? qR : fh_hll);
  const double fn0 = SL >= 0.0 ? FnL : (SR <= 0.0 ? FnR : fn_hll);
  fh = any ? fh0 : 0.0;
  const double fn = any ? fn0 : 0.0;
  // HLLC contact: the tangential velocity is carried upwind of the mass flux.
  ft = fh * (fh >= 0.0 ? utL : utR);
  fnL = fn + 0.5 * g * ((hL * hL) - (hLs * hLs)) + g * hcL * dzL;
  fnR = fn + 0.5 * g * ((hR * hR) - (hRs * hRs)) + g * hcR * dzR;
  smax = any ? std::max(std::abs(SL), std::abs(SR)) : 0.0;
}

}  // namespace

struct Solver::Impl {
  int nx, ny, NX, NY;
  size_t N;
  int nt;
  std::vector<double> fl, zb, zeff, h, hu, hv, h0, hu0, hv0, u, v, eta, gn, w;
  std::vector<double> sxe, sxh, sxu, sxv, sye, syh, syu, syv;
  std::vector<double> fxh, fxnL, fxnR, fxt, fyh, fynL, fynR, fyt;
  std::vector<double> xc, yc;  // padded centres
  std::vector<double> rowmax_x, rowmax_y, rowbuf, rowmin;
  std::vector<double> elev, evx, evy;
  std::vector<size_t> bcell, bface;  // padded cell and face index per boundary face
  std::vector<double> blen;
  Eigen::Vector3d rref = Eigen::Vector3d::Zero();
  // forcing of the current stage
  Field F;
  double ax_ref = 0, ay_ref = 0, gn_ref = 9.81;
  double in_rate = 0, out_rate = 0;
  int r0 = 0, r1 = -1;
  Timing timing;
  std::vector<double> load_d, load_w, load_ww;  // loads_update() buffers
  mutable std::vector<size_t> pcell;            // padded index of each deck panel
  size_t P(int i, int j) const { return size_t(j + 2) * NX + size_t(i + 2); }
};

Solver::Solver(Domain d, Params p, const Environment& env) : d_(std::move(d)), p_(p), env_(env), m_(new Impl) {
  Impl& m = *m_;
  if (d_.nx < 1 || d_.ny < 1) throw InternalError("deckflow: empty grid");
  if (d_.fluid.size() != size_t(d_.nx) * d_.ny || d_.zb.size() != d_.fluid.size())
    throw InternalError("deckflow: grid arrays do not match nx * ny");
  m.nx = d_.nx, m.ny = d_.ny, m.NX = d_.nx + 4, m.NY = d_.ny + 4;
  m.N = size_t(m.NX) * m.NY;
  // Small grids run on one thread: fork/join would cost more than the work.
  m.nt = p_.threads > 0 ? p_.threads : (m.N < 16384 ? 1 : omp_get_max_threads());
  for (auto* a : {&m.fl, &m.zb, &m.zeff, &m.h, &m.hu, &m.hv, &m.h0, &m.hu0, &m.hv0, &m.u, &m.v, &m.eta, &m.gn, &m.w,
                  &m.sxe, &m.sxh, &m.sxu, &m.sxv, &m.sye, &m.syh, &m.syu, &m.syv, &m.fxh, &m.fxnL, &m.fxnR, &m.fxt,
                  &m.fyh, &m.fynL, &m.fynR, &m.fyt})
    a->assign(m.N, 0.0);
  m.xc.resize(m.N), m.yc.resize(m.N);
  double sx = 0, sy = 0, sz = 0;
  long nf = 0;
  for (int j = -2; j < m.ny + 2; ++j)
    for (int i = -2; i < m.nx + 2; ++i) {
      size_t k = m.P(i, j);
      m.xc[k] = d_.xc(i), m.yc[k] = d_.yc(j);
      if (d_.is_fluid(i, j)) {
        m.fl[k] = 1.0;
        m.zb[k] = d_.zb[size_t(j) * d_.nx + i];
        sx += m.xc[k], sy += m.yc[k], sz += m.zb[k];
        ++nf;
        deck_cells_.push_back(j * d_.nx + i);
      }
    }
  if (nf == 0) throw InternalError("deckflow: no fluid cell in the grid");
  m.rref = Eigen::Vector3d(sx / nf, sy / nf, sz / nf);
  m.rowmax_x.assign(m.NY, 0), m.rowmax_y.assign(m.NY, 0), m.rowbuf.assign(m.NY, 0), m.rowmin.assign(m.NY, 0);
  for (const auto& f : d_.faces) {
    if (!d_.is_fluid(f.i, f.j)) throw InternalError("deckflow: boundary face on a non-fluid cell");
    size_t c = m.P(f.i, f.j);
    size_t fk = f.side > 0 ? c : (f.dir == 0 ? c - 1 : c - m.NX);
    m.bcell.push_back(c), m.bface.push_back(fk);
    m.blen.push_back(f.dir == 0 ? d_.dy : d_.dx);
    if (f.kind == FaceKind::edge && f.edge_a >= 0 &&
        (f.edge_a >= env.n_edge_points() || f.edge_b < 0 || f.edge_b >= env.n_edge_points()))
      throw InternalError("deckflow: edge face without deck-edge points");
  }
  // Every fluid/non-fluid contact must be a boundary face, or water would flow into solids.
  auto cand = d_.boundary_candidates();
  if (cand.size() != d_.faces.size()) throw InternalError("deckflow: boundary faces do not cover the fluid region");
  m.elev.assign(env.n_edge_points(), 0), m.evx = m.elev, m.evy = m.elev;
  deck_fmax_.assign(deck_cells_.size(), 0.0);
  wall_fmax_.assign(d_.wall_panels.size(), 0.0);
  wall_wet_.assign(d_.wall_panels.size(), 0.0);
  m.r0 = 0, m.r1 = m.ny - 1;
}

Solver::~Solver() { delete m_; }

void Solver::set_state(const std::vector<double>& h, const std::vector<double>& hu, const std::vector<double>& hv) {
  Impl& m = *m_;
  size_t n = size_t(m.nx) * m.ny;
  if (h.size() != n || hu.size() != n || hv.size() != n) throw InternalError("deckflow: state size mismatch");
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      size_t k = m.P(i, j), s = size_t(j) * m.nx + i;
      const bool f = m.fl[k] > 0;
      m.h[k] = f ? std::max(0.0, h[s]) : 0.0;
      m.hu[k] = f && m.h[k] > p_.h_min ? hu[s] : 0.0;
      m.hv[k] = f && m.h[k] > p_.h_min ? hv[s] : 0.0;
    }
  v0_ = volume();
  inflow_ = outflow_ = clipped_ = film_ = 0;
}

void Solver::set_at_rest(double level) {
  Impl& m = *m_;
  Field F = env_.field(t_);
  Eigen::Vector3d gr = F.c0 + F.M * m.rref;
  const double gnr = std::max(-gr.z(), p_.gn_floor);
  std::vector<double> h(size_t(m.nx) * m.ny, 0.0), z(h.size(), 0.0);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      size_t k = m.P(i, j);
      const double ze = m.zb[k] - (gr.x() * (m.xc[k] - m.rref.x()) + gr.y() * (m.yc[k] - m.rref.y())) / gnr;
      h[size_t(j) * m.nx + i] = m.fl[k] > 0 ? std::max(0.0, level - ze) : 0.0;
    }
  set_state(h, z, z);
}

std::vector<double> Solver::h() const {
  std::vector<double> o(size_t(m_->nx) * m_->ny);
  for (int j = 0; j < m_->ny; ++j)
    for (int i = 0; i < m_->nx; ++i) o[size_t(j) * m_->nx + i] = m_->h[m_->P(i, j)];
  return o;
}
std::vector<double> Solver::hu() const {
  std::vector<double> o(size_t(m_->nx) * m_->ny);
  for (int j = 0; j < m_->ny; ++j)
    for (int i = 0; i < m_->nx; ++i) o[size_t(j) * m_->nx + i] = m_->hu[m_->P(i, j)];
  return o;
}
std::vector<double> Solver::hv() const {
  std::vector<double> o(size_t(m_->nx) * m_->ny);
  for (int j = 0; j < m_->ny; ++j)
    for (int i = 0; i < m_->nx; ++i) o[size_t(j) * m_->nx + i] = m_->hv[m_->P(i, j)];
  return o;
}
double Solver::h_at(int i, int j) const { return m_->h[m_->P(i, j)]; }
double Solver::hu_at(int i, int j) const { return m_->hu[m_->P(i, j)]; }
double Solver::hv_at(int i, int j) const { return m_->hv[m_->P(i, j)]; }

double Solver::volume() const {
  const Impl& m = *m_;
  // Row sums then a fixed-order total: the same at any thread count.
  double v = 0;
  for (int j = 0; j < m.ny; ++j) {
    const double* h = m.h.data() + m.P(0, j);
    double s = 0;
    for (int i = 0; i < m.nx; ++i) s += h[i];
    v += s;
  }
  return v * d_.dx * d_.dy;
}

namespace {

struct StageOut {
  double rate = 0;  // max over faces of |S|/dx + |S|/dy (1/s)
  double in = 0, out = 0;  // boundary volume rates, m^3/s
  double min_gn = 1e300;
};

}  // namespace

// One right-hand-side evaluation at time t on the current state (m.h, m.hu, m.hv): fluxes
// of every face of the active rows, boundary faces overridden.
static StageOut compute_fluxes(Solver::Impl& m, const Domain& d, const Params& p, const Environment& env, double t) {
  StageOut so;
  m.F = env.field(t);
  const Field& F = m.F;
  const Eigen::Vector3d gr = F.c0 + F.M * m.rref;
  m.ax_ref = gr.x(), m.ay_ref = gr.y();
  m.gn_ref = std::max(-gr.z(), p.gn_floor);
  const double c0x = F.c0.x(), c0y = F.c0.y(), c0z = F.c0.z();
  (void)c0x, (void)c0y;
  const double M20 = F.M(2, 0), M21 = F.M(2, 1), M22 = F.M(2, 2);
  const double wx = F.omega.x(), wy = F.omega.y();
  const double xr = m.rref.x(), yr = m.rref.y();
  const double axr = m.ax_ref, ayr = m.ay_ref, ign = 1.0 / m.gn_ref;
  const double hmin = p.h_min, gfloor = p.gn_floor;
  const int NX = m.NX;
  const int jp0 = std::max(-2, m.r0 - 2), jp1 = std::min(m.ny + 1, m.r1 + 2);
  double tc = thread_cpu();
  auto lap = [&](double& acc) {
    const double n = thread_cpu();
    acc += n - tc;
    tc = n;
  };
  // 1. primitives, effective bed, normal gravity
#pragma omp parallel for num_threads(m.nt) schedule(static)
  for (int j = jp0; j <= jp1; ++j) {
    const size_t b = size_t(j + 2) * NX;
    const double* __restrict fl = m.fl.data() + b;
    const double* __restrict zb = m.zb.data() + b;
    const double* __restrict h = m.h.data() + b;
    const double* __restrict hu = m.hu.data() + b;
    const double* __restrict hv = m.hv.data() + b;
    const double* __restrict xc = m.xc.data() + b;
    const double* __restrict yc = m.yc.data() + b;
    double* __restrict u = m.u.data() + b;
    double* __restrict v = m.v.data() + b;
    double* __restrict eta = m.eta.data() + b;
    double* __restrict ze = m.zeff.data() + b;
    double* __restrict gn = m.gn.data() + b;
    double* __restrict w = m.w.data() + b;
    double mn = 1e300;
#pragma omp simd reduction(min : mn)
    for (int i = 0; i < NX; ++i) {
      const bool wet = fl[i] > 0.0 && h[i] > hmin;
      const double ih = wet ? 1.0 / h[i] : 0.0;
      const double uu = hu[i] * ih, vv = hv[i] * ih;
      u[i] = uu, v[i] = vv;
      w[i] = wet ? 1.0 : 0.0;
      const double gz = c0z + M20 * xc[i] + M21 * yc[i] + M22 * zb[i];
      const double gnr = -gz + 2.0 * (wx * vv - wy * uu);
      gn[i] = std::max(gnr, gfloor);
      mn = std::min(mn, h[i] > 0.0 ? gnr : 1e300);
      const double z = zb[i] - (axr * (xc[i] - xr) + ayr * (yc[i] - yr)) * ign;
      ze[i] = z;
      eta[i] = h[i] + z;
    }
    m.rowmin[j + 2] = mn;
  }
  for (int j = jp0; j <= jp1; ++j) so.min_gn = std::min(so.min_gn, m.rowmin[j + 2]);
  lap(m.timing.primitives);
  // 2. limited slopes where the whole stencil is wet (first order next to dry cells and walls)
  if (p.order >= 2) {
    const int js0 = std::max(-1, m.r0 - 1), js1 = std::min(m.ny, m.r1 + 1);
    const bool mc = p.limiter == Limiter::mc;
#pragma omp parallel for num_threads(m.nt) schedule(static)
    for (int j = js0; j <= js1; ++j) {
      const size_t b = size_t(j + 2) * NX;
      const double* __restrict w = m.w.data();
      const double* __restrict e = m.eta.data();
      const double* __restrict h = m.h.data();
      const double* __restrict u = m.u.data();
      const double* __restrict v = m.v.data();
      double* __restrict sxe = m.sxe.data();
      double* __restrict sxh = m.sxh.data();
      double* __restrict sxu = m.sxu.data();
      double* __restrict sxv = m.sxv.data();
      double* __restrict sye = m.sye.data();
      double* __restrict syh = m.syh.data();
      double* __restrict syu = m.syu.data();
      double* __restrict syv = m.syv.data();
#pragma omp simd
      for (int i = 1; i < NX - 1; ++i) {
        const size_t k = b + i;
        const double ox = w[k - 1] * w[k] * w[k + 1];
        const double oy = w[k - NX] * w[k] * w[k + NX];
        sxe[k] = ox * limit(e[k] - e[k - 1], e[k + 1] - e[k], mc);
        sxh[k] = ox * limit(h[k] - h[k - 1], h[k + 1] - h[k], mc);
        sxu[k] = ox * limit(u[k] - u[k - 1], u[k + 1] - u[k], mc);
        sxv[k] = ox * limit(v[k] - v[k - 1], v[k + 1] - v[k], mc);
        sye[k] = oy * limit(e[k] - e[k - NX], e[k + NX] - e[k], mc);
        syh[k] = oy * limit(h[k] - h[k - NX], h[k + NX] - h[k], mc);
        syu[k] = oy * limit(u[k] - u[k - NX], u[k + NX] - u[k], mc);
        syv[k] = oy * limit(v[k] - v[k - NX], v[k + NX] - v[k], mc);
      }
    }
  }
  lap(m.timing.slopes);
  // 3. x-faces of the active rows: face k lies between cells k and k + 1
  const double* __restrict gn = m.gn.data();
#pragma omp parallel for num_threads(m.nt) schedule(static)
  for (int j = m.r0; j <= m.r1; ++j) {
    const double* __restrict e = m.eta.data();
    const double* __restrict h = m.h.data();
    const double* __restrict u = m.u.data();
    const double* __restrict v = m.v.data();
    const double* __restrict se = m.sxe.data();
    const double* __restrict sh = m.sxh.data();
    const double* __restrict su = m.sxu.data();
    const double* __restrict sv = m.sxv.data();
    double* __restrict fh = m.fxh.data();
    double* __restrict fnL = m.fxnL.data();
    double* __restrict fnR = m.fxnR.data();
    double* __restrict ft = m.fxt.data();
    const size_t k0 = m.P(-1, j), k1 = m.P(m.nx - 1, j);
    double smax = 0;
#pragma omp simd reduction(max : smax)
    for (size_t k = k0; k <= k1; ++k) {
      const size_t r = k + 1;
      double s;
      face_flux(e[k] + 0.5 * se[k], h[k] + 0.5 * sh[k], u[k] + 0.5 * su[k], v[k] + 0.5 * sv[k], h[k],
                0.5 * (se[k] - sh[k]), e[r] - 0.5 * se[r], h[r] - 0.5 * sh[r], u[r] - 0.5 * su[r], v[r] - 0.5 * sv[r],
                h[r], -0.5 * (se[r] - sh[r]), 0.5 * (gn[k] + gn[r]), hmin, fh[k], fnL[k], fnR[k], ft[k], s);
      smax = std::max(smax, s);
    }
    m.rowmax_x[j + 2] = smax;
  }
  lap(m.timing.faces);
  // 4. y-faces: face k lies between cells k and k + NX (rows r and r + 1)
#pragma omp parallel for num_threads(m.nt) schedule(static)
  for (int j = m.r0 - 1; j <= m.r1; ++j) {
    const double* __restrict e = m.eta.data();
    const double* __restrict h = m.h.data();
    const double* __restrict u = m.u.data();
    const double* __restrict v = m.v.data();
    const double* __restrict se = m.sye.data();
    const double* __restrict sh = m.syh.data();
    const double* __restrict su = m.syu.data();
    const double* __restrict sv = m.syv.data();
    double* __restrict fh = m.fyh.data();
    double* __restrict fnL = m.fynL.data();
    double* __restrict fnR = m.fynR.data();
    double* __restrict ft = m.fyt.data();
    const size_t k0 = m.P(0, j), k1 = m.P(m.nx - 1, j);
    double smax = 0;
#pragma omp simd reduction(max : smax)
    for (size_t k = k0; k <= k1; ++k) {
      const size_t r = k + NX;
      double s;
      face_flux(e[k] + 0.5 * se[k], h[k] + 0.5 * sh[k], v[k] + 0.5 * sv[k], u[k] + 0.5 * su[k], h[k],
                0.5 * (se[k] - sh[k]), e[r] - 0.5 * se[r], h[r] - 0.5 * sh[r], v[r] - 0.5 * sv[r], u[r] - 0.5 * su[r],
                h[r], -0.5 * (se[r] - sh[r]), 0.5 * (gn[k] + gn[r]), hmin, fh[k], fnL[k], fnR[k], ft[k], s);
      smax = std::max(smax, s);
    }
    m.rowmax_y[j + 2] = smax;
  }
  double sx = 0, sy = 0;
  for (int j = m.r0; j <= m.r1; ++j) sx = std::max(sx, m.rowmax_x[j + 2]);
  for (int j = m.r0 - 1; j <= m.r1; ++j) sy = std::max(sy, m.rowmax_y[j + 2]);
  lap(m.timing.faces);
  // 5. boundary faces (exact Riemann solutions), in list order
  if (env.n_edge_points() > 0) env.edge(t, m.elev.data(), m.evx.data(), m.evy.data());
  double bs = 0;
  for (size_t n = 0; n < d.faces.size(); ++n) {
    const BoundaryFace& f = d.faces[n];
    if (f.j < m.r0 || f.j > m.r1) continue;
    const size_t c = m.bcell[n], fk = m.bface[n];
    const double g = m.gn[c];
    const double h = m.h[c];
    const double sgn = f.side;
    const double un = sgn * (f.dir == 0 ? m.u[c] : m.v[c]);
    const double ut = f.dir == 0 ? m.v[c] : m.u[c];
    double qo = 0, mo = 0, to = 0, hext = 0;
    switch (f.kind) {
      case FaceKind::wall: {
        const double hs = wall_depth(h, un, g);
        mo = 0.5 * g * hs * hs;
        break;
      }
      case FaceKind::open: {
        if (un >= 0) {
          qo = h * un, mo = qo * un + 0.5 * g * h * h, to = qo * ut;
        } else {
          const double hs = wall_depth(h, un, g);
          mo = 0.5 * g * hs * hs;
        }
        break;
      }
      case FaceKind::inflow: {
        RiemannState r = exact_riemann(h, un, f.in_h, f.in_un, g);
        hext = f.in_h;
        qo = r.h * r.u, mo = qo * r.u + 0.5 * g * r.h * r.h, to = qo * (r.from_left ? ut : f.in_ut);
        break;
      }
      case FaceKind::edge: {
        const double b = f.crest;
        // edge_a < 0: no sea outside (a free-fall edge of a validation tank).
        const bool sea = f.edge_a >= 0;
        const double ex = sea ? f.edge_w * m.elev[f.edge_a] + (1.0 - f.edge_w) * m.elev[f.edge_b] - b : -1.0;
        const double vt = !sea ? 0.0
                          : f.dir == 0 ? f.edge_w * m.evy[f.edge_a] + (1.0 - f.edge_w) * m.evy[f.edge_b]
                                       : f.edge_w * m.evx[f.edge_a] + (1.0 - f.edge_w) * m.evx[f.edge_b];
        // The water above the crest meets the sea reservoir (depth = exceedance, at rest
        // normal to the edge): inflow by the dam-break analogy, or free fall into a dry ghost.
        const double ho = std::max(0.0, h - b);
        RiemannState r = exact_riemann(ho, un, std::max(0.0, ex), 0.0, g);
        hext = std::max(0.0, ex);
        qo = r.h * r.u, mo = qo * r.u + 0.5 * g * r.h * r.h, to = qo * (r.from_left ? ut : vt);
        if (b > 0) {  // hydrostatic wall-face pressure on the bulwark below its top
          const double hs = wall_depth(h, un, g);
          const double mm = std::min(hs, b);
          mo += g * (hs * mm - 0.5 * mm * mm);
        }
        break;
      }
    }
    if (f.dir == 0) {
      m.fxh[fk] = sgn * qo, m.fxnL[fk] = mo, m.fxnR[fk] = mo, m.fxt[fk] = sgn * to;
    } else {
      m.fyh[fk] = sgn * qo, m.fynL[fk] = mo, m.fynR[fk] = mo, m.fyt[fk] = sgn * to;
    }
    const double vol = qo * m.blen[n];
    if (vol > 0) so.out += vol;
    else so.in -= vol;
    // Boundary wave speeds (the wall and edge states move at most at |un| + 2c).
    bs = std::max(bs, std::max(std::abs(un), std::abs(f.in_un)) + 2.0 * std::sqrt(g * std::max(h, hext)));
  }
  // Boundary faces: their states move at most at |un| + 2c; a cell may have two of them.
  so.rate = std::max(sx / d.dx + sy / d.dy, bs * (1.0 / d.dx + 1.0 / d.dy));
  lap(m.timing.boundary);
  return so;
}

// u_out = a * u_base + b * (u + dt L(u)) for the active rows; returns the clipped volume.
static double update(Solver::Impl& m, const Domain& d, const Params& p, double dt, bool second) {
  const double tc = thread_cpu();
  const int NX = m.NX;
  const double rx = dt / d.dx, ry = dt / d.dy;
  const Field& F = m.F;
  const double c0x = F.c0.x(), c0y = F.c0.y();
  const double M00 = F.M(0, 0), M01 = F.M(0, 1), M02 = F.M(0, 2), M10 = F.M(1, 0), M11 = F.M(1, 1),
               M12 = F.M(1, 2);
  const double wz2 = 2.0 * F.omega.z();
  const double axr = m.ax_ref, ayr = m.ay_ref;
  const double hmin = p.h_min;
#pragma omp parallel for num_threads(m.nt) schedule(static)
  for (int j = m.r0; j <= m.r1; ++j) {
    const size_t k0 = m.P(0, j), k1 = m.P(m.nx - 1, j);
    const double* __restrict fl = m.fl.data();
    const double* __restrict fxh = m.fxh.data();
    const double* __restrict fxnL = m.fxnL.data();
    const double* __restrict fxnR = m.fxnR.data();
    const double* __restrict fxt = m.fxt.data();
    const double* __restrict fyh = m.fyh.data();
    const double* __restrict fynL = m.fynL.data();
    const double* __restrict fynR = m.fynR.data();
    const double* __restrict fyt = m.fyt.data();
    const double* __restrict xc = m.xc.data();
    const double* __restrict yc = m.yc.data();
    const double* __restrict zb = m.zb.data();
    const double* __restrict u = m.u.data();
    const double* __restrict v = m.v.data();
    const double* __restrict h0 = m.h0.data();
    const double* __restrict hu0 = m.hu0.data();
    const double* __restrict hv0 = m.hv0.data();
    double* __restrict h = m.h.data();
    double* __restrict hu = m.hu.data();
    double* __restrict hv = m.hv.data();
    double clip = 0;
#pragma omp simd reduction(+ : clip)
    for (size_t k = k0; k <= k1; ++k) {
      const double dh = rx * (fxh[k] - fxh[k - 1]) + ry * (fyh[k] - fyh[k - NX]);
      const double ax = c0x + M00 * xc[k] + M01 * yc[k] + M02 * zb[k] - axr;
      const double ay = c0y + M10 * xc[k] + M11 * yc[k] + M12 * zb[k] - ayr;
      const double su = h[k] * (ax + wz2 * v[k]);
      const double sv = h[k] * (ay - wz2 * u[k]);
      const double dhu = (rx * (fxnR[k - 1] - fxnL[k]) + ry * (fyt[k - NX] - fyt[k])) + dt * su;
      const double dhv = (rx * (fxt[k - 1] - fxt[k]) + ry * (fynR[k - NX] - fynL[k])) + dt * sv;
      double hn = h[k] - dh, hun = hu[k] + dhu, hvn = hv[k] + dhv;
      if (second) {
        hn = 0.5 * (h0[k] + hn), hun = 0.5 * (hu0[k] + hun), hvn = 0.5 * (hv0[k] + hvn);
      }
      hn *= fl[k], hun *= fl[k], hvn *= fl[k];
      clip += hn < 0.0 ? -hn : 0.0;
      hn = std::max(hn, 0.0);
      const bool moving = hn > hmin;
      h[k] = hn;
      hu[k] = moving ? hun : 0.0;
      hv[k] = moving ? hvn : 0.0;
    }
    m.rowbuf[j + 2] = clip;
  }
  double c = 0;
  for (int j = m.r0; j <= m.r1; ++j) c += m.rowbuf[j + 2];
  m.timing.update += thread_cpu() - tc;
  return c * d.dx * d.dy;
}

void Solver::advance_to(double T) {
  Impl& m = *m_;
  if (!(T > t_)) return;
  long steps = 0;
  double dt_cap = 1e300;
  // Deck-edge faces where the sea may exceed the crest during [t, T] (relative elevation is
  // linear in time between motion samples, so both ends decide), and prescribed inflows.
  int jin0 = m.ny, jin1 = -1;
  if (env_.n_edge_points() > 0) {
    std::vector<double> ea(m.elev.size()), eb(m.elev.size()), dum(m.elev.size());
    env_.edge(t_, ea.data(), dum.data(), dum.data());
    env_.edge(T, eb.data(), dum.data(), dum.data());
    for (const auto& f : d_.faces)
      if (f.kind == FaceKind::edge && f.edge_a >= 0) {
        const double a = f.edge_w * ea[f.edge_a] + (1 - f.edge_w) * ea[f.edge_b] - f.crest;
        const double b = f.edge_w * eb[f.edge_a] + (1 - f.edge_w) * eb[f.edge_b] - f.crest;
        if (a > 0 || b > 0) jin0 = std::min(jin0, f.j), jin1 = std::max(jin1, f.j);
      }
  }
  for (const auto& f : d_.faces)
    if (f.kind == FaceKind::inflow && f.in_h > 0) jin0 = std::min(jin0, f.j), jin1 = std::max(jin1, f.j);
  const bool inflow_possible = jin1 >= 0;
  // Rows of boundary faces that can bring water in whatever the deck holds.
  while (t_ < T) {
    // Active rows: rows holding water, widened by the stencil and the distance water can
    // travel in one step (< 1 cell per stage), plus rows where inflow is possible.
    int jmin = m.ny, jmax = -1;
    double hmax = 0;
    for (int j = 0; j < m.ny; ++j) {
      const double* h = m.h.data() + m.P(0, j);
      double mx = 0;
      for (int i = 0; i < m.nx; ++i) mx = std::max(mx, h[i]);
      if (mx > 0) jmin = std::min(jmin, j), jmax = std::max(jmax, j);
      hmax = std::max(hmax, mx);
    }
    if (inflow_possible) jmin = std::min(jmin, jin0), jmax = std::max(jmax, jin1);
    if (!inflow_possible && hmax > 0 && hmax < p_.h_min && p_.drain_film) {
      // Only a film thinner than h_min is left (it carries no momentum and would drain over
      // the edges forever): it is removed and booked as drained film, so the deck is dry and
      // costs nothing until water comes again.
      film_ += volume();
      std::fill(m.h.begin(), m.h.end(), 0.0);
      std::fill(m.hu.begin(), m.hu.end(), 0.0);
      std::fill(m.hv.begin(), m.hv.end(), 0.0);
      jmax = -1;
    }
    if (jmax < 0) {  // dry deck and nothing can come in: nothing to compute
      stats_.skipped_dry = true;
      t_ = T;
      break;
    }
    m.r0 = std::max(0, jmin - 3), m.r1 = std::min(m.ny - 1, jmax + 3);
    const size_t a0 = m.P(-2, m.r0), a1 = m.P(m.nx + 1, m.r1) + 1;
    std::copy(m.h.begin() + a0, m.h.begin() + a1, m.h0.begin() + a0);
    std::copy(m.hu.begin() + a0, m.hu.begin() + a1, m.hu0.begin() + a0);
    std::copy(m.hv.begin() + a0, m.hv.begin() + a1, m.hv0.begin() + a0);
    StageOut s1 = compute_fluxes(m, d_, p_, env_, t_);
    double dtc = s1.rate > 0 ? p_.cfl / s1.rate : (T - t_);
    dtc = std::min(dtc, dt_cap);
    const double rem = T - t_;
    const double nsteps = std::ceil(rem / dtc * (1.0 - 1e-12));
    if (!(nsteps < 1e12)) throw NumericalFailure(fmt::format("deckflow: time step collapsed at t = {} s", t_));
    const bool last = nsteps <= 1.0;
    const double dt = last ? rem : rem / nsteps;
    double clip = update(m, d_, p_, dt, false);
    StageOut s2 = compute_fluxes(m, d_, p_, env_, t_ + dt);
    if (dt * s2.rate > p_.cfl_max) {  // stage 2 too fast for positivity: redo with a shorter step
      std::copy(m.h0.begin() + a0, m.h0.begin() + a1, m.h.begin() + a0);
      std::copy(m.hu0.begin() + a0, m.hu0.begin() + a1, m.hu.begin() + a0);
      std::copy(m.hv0.begin() + a0, m.hv0.begin() + a1, m.hv.begin() + a0);
      dt_cap = p_.cfl / s2.rate;
      if (++steps > p_.max_substeps)
        throw NumericalFailure(fmt::format(
            "deckflow: CFL limit cannot be met: more than {} sub-steps between t = {} s and {} s (dt = {:.3g} s); "
            "raise numerics.max_substeps or coarsen the grid",
            p_.max_substeps, t_, T, dt_cap));
      continue;
    }
    clip += update(m, d_, p_, dt, true);
    dt_cap = 1e300;
    inflow_ += 0.5 * dt * (s1.in + s2.in);
    outflow_ += 0.5 * dt * (s1.out + s2.out);
    clipped_ += clip;
    stats_.min_gn = std::min(stats_.min_gn, std::min(s1.min_gn, s2.min_gn));
    if (std::min(s1.min_gn, s2.min_gn) <= 0) stats_.gn_nonpositive = true;
    t_ = last ? T : t_ + dt;
    ++total_steps_, ++stats_.substeps;
    if (++steps > p_.max_substeps)
      throw NumericalFailure(fmt::format(
          "deckflow: CFL limit cannot be met: more than {} sub-steps between t = {} s and {} s (dt = {:.3g} s); "
          "raise numerics.max_substeps or coarsen the grid",
          p_.max_substeps, t_, T, dt));
    loads_update();
  }
}

void Solver::deck_forces_now(std::vector<double>& force) const {
  const Impl& m = *m_;
  Field F = env_.field(t_);
  force.assign(deck_cells_.size(), 0.0);
  const double A = d_.dx * d_.dy;
  if (m.pcell.empty())
    for (int c : deck_cells_) m.pcell.push_back(m.P(c % d_.nx, c / d_.nx));
  for (size_t n = 0; n < deck_cells_.size(); ++n) {
    const size_t k = m.pcell[n];
    const double h = m.h[k];
    if (h <= 0) continue;
    const double uu = h > p_.h_min ? m.hu[k] / h : 0, vv = h > p_.h_min ? m.hv[k] / h : 0;
    const double gz = F.c0.z() + F.M(2, 0) * m.xc[k] + F.M(2, 1) * m.yc[k] + F.M(2, 2) * m.zb[k];
    const double gn = -gz + 2.0 * (F.omega.x() * vv - F.omega.y() * uu);
    force[n] = d_.rho * std::max(gn, 0.0) * h * A;  // g_n <= 0: the water is not pressed on the deck
  }
}

void Solver::wall_forces_now(std::vector<double>& force, std::vector<double>& wetted) const {
  const Impl& m = *m_;
  Field F = env_.field(t_);
  force.assign(d_.wall_panels.size(), 0.0);
  wetted.assign(d_.wall_panels.size(), 0.0);
  for (size_t n = 0; n < d_.faces.size(); ++n) {
    const BoundaryFace& f = d_.faces[n];
    if (f.panel < 0) continue;
    const size_t c = m.bcell[n];
    const double h = m.h[c];
    if (h <= 0) continue;
    const double uu = h > p_.h_min ? m.hu[c] / h : 0, vv = h > p_.h_min ? m.hv[c] / h : 0;
    const double gz = F.c0.z() + F.M(2, 0) * m.xc[c] + F.M(2, 1) * m.yc[c] + F.M(2, 2) * m.zb[c];
    const double gnr = -gz + 2.0 * (F.omega.x() * vv - F.omega.y() * uu);
    const double g = std::max(gnr, p_.gn_floor);
    const double un = f.side * (f.dir == 0 ? uu : vv);
    // The solver's own wall-face state: depth h* of the Riemann problem against the wall.
    const double hs = wall_depth(h, un, g);
    const double mm = std::min(hs, f.crest);
    const double len = m.blen[n];
    force[f.panel] += d_.rho * std::max(gnr, 0.0) * (hs * mm - 0.5 * mm * mm) * len;
    wetted[f.panel] += mm * len;
  }
}

const Timing& Solver::timing() const { return m_->timing; }

void Solver::loads_update() {
  const double tc = thread_cpu();
  std::vector<double>& fd = m_->load_d;
  std::vector<double>& fw = m_->load_w;
  std::vector<double>& ww = m_->load_ww;
  deck_forces_now(fd);
  wall_forces_now(fw, ww);
  for (size_t n = 0; n < fd.size(); ++n) deck_fmax_[n] = std::max(deck_fmax_[n], fd[n]);
  for (size_t n = 0; n < fw.size(); ++n)
    if (fw[n] > wall_fmax_[n]) wall_fmax_[n] = fw[n], wall_wet_[n] = ww[n];
  double hm = 0;
  for (int j = 0; j < d_.ny; ++j) {
    const double* h = m_->h.data() + m_->P(0, j);
    for (int i = 0; i < d_.nx; ++i) hm = std::max(hm, h[i]);
  }
  if (!std::isfinite(hm)) throw NumericalFailure(fmt::format("deckflow: depth is not finite at t = {} s", t_));
  stats_.max_depth = std::max(stats_.max_depth, hm);
  if (hm > p_.h_valid_max) stats_.depth_exceeded = true;
  m_->timing.loads += thread_cpu() - tc;
}

void Solver::reset_interval(bool include_current) {
  stats_ = IntervalStats{};
  std::fill(deck_fmax_.begin(), deck_fmax_.end(), 0.0);
  std::fill(wall_fmax_.begin(), wall_fmax_.end(), 0.0);
  std::fill(wall_wet_.begin(), wall_wet_.end(), 0.0);
  if (include_current) loads_update();
}

}  // namespace gw::deckflow
