// Exact Riemann solver of the 1-D shallow-water equations (Toro 2001, "Shock-capturing
// methods for free-surface shallow flows", ch. 5), sampled on the interface x/t = 0.
// Used only on boundary faces (walls, deck edge, open and inflow boundaries), which are
// few; interior faces use the vectorised HLLC flux in solver.cpp.
#pragma once

namespace gw::deckflow {

struct RiemannState {
  double h = 0, u = 0;  // depth and normal velocity at x/t = 0
  bool from_left = true;  // the contact lies right of x = 0 (tangential velocity from the left)
};

// Left state (hL, uL), right state (hR, uR), gravity g > 0. Dry states (h = 0) allowed.
RiemannState exact_riemann(double hL, double uL, double hR, double uR, double g);

// Depth h* on a reflecting wall hit by water of depth h moving towards the wall with
// normal velocity un (> 0: towards the wall; < 0: away, rarefaction, possibly dry):
// the Riemann problem (h, un) | (h, -un) has u* = 0 and f(h*) = un.
double wall_depth(double h, double un, double g);

// wall_depth() of n states at once (h[k], un[k], g[k] -> hs[k]): lane by lane the same
// operations and iterations as wall_depth(), so the same value bit for bit, vectorised over
// the states (the boundary faces and wall loads of a step solve a few hundred of them).
void wall_depth_n(int n, const double* h, const double* un, const double* g, double* hs);

}  // namespace gw::deckflow
