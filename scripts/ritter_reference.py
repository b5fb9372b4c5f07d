#!/usr/bin/python3
"""Independent 1-D reference of deckflow's scheme on Ritter's dry-bed dam break (numpy).

deckflow/src/solver.cpp written again from its description in docs/deckflow.md, to tell a
property of the method from a bug, with the choices that decide the front switchable:
  flux   hll    HLL with the dry-front speeds u + 2c (the solver before the two-rarefaction state)
         trrs   the solver's flux: the Godunov flux of the two-rarefaction state where the wave
                at x/t = 0 is a rarefaction or one side is dry, HLL otherwise
  front  first  first order in every cell next to a dry one (the solver before)
         ghost  the solver's slopes: h takes part with the dry neighbour (h = 0), u uses the
                ghost velocity u_b +- 2 c_b of the dry-bed Riemann problem
MUSCL on (h, u) with the monotonised-central limiter, SSP-RK2, CFL 0.4, h0 = 10 m, t = 1 s.
It prints how far the front where h = eps h0 (eps = 0.002, exact x = (2 c0 - 3 sqrt(g eps h0)) t,
benchmarks.md) lags, in cells, and the L1 error of h.
Usage: /usr/bin/python3 scripts/ritter_reference.py [hll|trrs] [first|ghost] [cfl]
"""
import sys

import numpy as np

G = 9.81


def mc(a, b):
    m = np.minimum(np.minimum(2 * abs(a), 2 * abs(b)), 0.5 * abs(a + b))
    return np.where(a * b > 0, np.sign(a) * m, 0.0)


def hll(hL, uL, hR, uR, hdry):
    cL, cR = np.sqrt(G * hL), np.sqrt(G * hR)
    qL, qR = hL * uL, hR * uR
    us = 0.5 * (uL + uR) + cL - cR
    cs = 0.5 * (cL + cR) + 0.25 * (uL - uR)
    wl, wr = hL > hdry, hR > hdry
    SL = np.where(wl, np.where(wr, np.minimum(uL - cL, us - cs), np.minimum(uL - cL, uR - cR)), uR - 2 * cR)
    SR = np.where(wr, np.where(wl, np.maximum(uR + cR, us + cs), np.maximum(uR + cR, uL + cL)), uL + 2 * cL)
    FL = np.array([qL, qL * uL + 0.5 * G * hL**2])
    FR = np.array([qR, qR * uR + 0.5 * G * hR**2])
    UL, UR = np.array([hL, qL]), np.array([hR, qR])
    den = np.where(SR - SL > 0, SR - SL, 1.0)
    F = np.where(SL >= 0, FL, np.where(SR <= 0, FR, (SR * FL - SL * FR + SL * SR * (UR - UL)) / den))
    return np.where(wl | wr, F, 0.0), np.max(np.maximum(abs(SL), abs(SR)))


def trrs(hL, uL, hR, uR, hdry):
    F, smax = hll(hL, uL, hR, uR, hdry)
    wl, wr = hL > hdry, hR > hdry
    hL, hR = np.where(wl, hL, 0.0), np.where(wr, hR, 0.0)
    uL, uR = np.where(wl, uL, 0.0), np.where(wr, uR, 0.0)
    cL, cR = np.sqrt(G * hL), np.sqrt(G * hR)
    us = 0.5 * (uL + uR) + (cL - cR)
    cs = 0.5 * (cL + cR) + 0.25 * (uL - uR)
    both = wl & wr
    starw = both & (cs > 0)
    frL, frR = uL + 2 * cL, uR - 2 * cR
    tL = np.where(wl, np.where(starw, us - cs, frL), frR)
    tR = np.where(wr, np.where(starw, us + cs, frR), frL)
    sL = np.where(wl, uL - cL, tL)
    sR = np.where(wr, uR + cR, tR)
    cfL, cfR = frL / 3, -frR / 3
    hst = np.where(starw, cs**2 / G, 0.0)
    h = np.where(sL >= 0, hL, np.where(tL >= 0, cfL**2 / G, np.where(tR > 0, hst, np.where(sR > 0, cfR**2 / G, hR))))
    u = np.where(sL >= 0, uL, np.where(tL >= 0, cfL, np.where(tR > 0, us, np.where(sR > 0, -cfR, uR))))
    cside = np.where(us > 0, cL, np.where(us < 0, cR, np.minimum(cL, cR)))
    rare = np.where(both, cs <= cside, wl | wr)
    return np.where(rare, np.array([h * u, h * u * u + 0.5 * G * h * h]), F), smax


def run(n, flux, front, cfl, h0=10.0, t_end=1.0, hdry=1e-6):
    x0, L = -20.0, 50.0
    dx = L / n
    xc = x0 + (np.arange(n) + 0.5) * dx
    h = np.where(xc < 0, h0, 0.0)
    q = np.zeros(n)
    F = trrs if flux == "trrs" else hll

    def rhs(h, q):
        hp = np.concatenate([[h[0]], h, [h[-1]]])
        qp = np.concatenate([[-q[0]], q, [q[-1]]])  # reflecting left wall, open right end
        wet = hp > hdry
        u = np.where(wet, qp / np.maximum(hp, 1e-300), 0.0)
        wm, wp = np.roll(wet, 1), np.roll(wet, -1)
        hm, hpp = np.roll(hp, 1), np.roll(hp, -1)
        um, upp = np.roll(u, 1), np.roll(u, -1)
        if front == "first":
            ok = wet & wm & wp
            sh, su = mc(hp - hm, hpp - hp) * ok, mc(u - um, upp - u) * ok
        else:
            c2 = 2 * np.sqrt(G * hp)
            sh = mc(hp - hm, hpp - hp) * wet
            su = mc(u - np.where(wm, um, u - c2), np.where(wp, upp, u + c2) - u) * wet
        sh[0] = sh[-1] = su[0] = su[-1] = 0.0
        Fx, smax = F(hp[:-1] + 0.5 * sh[:-1], u[:-1] + 0.5 * su[:-1], hp[1:] - 0.5 * sh[1:], u[1:] - 0.5 * su[1:], hdry)
        return -(Fx[:, 1:] - Fx[:, :-1]) / dx, smax

    t = 0.0
    while t < t_end:
        r, s = rhs(h, q)
        dt = min(cfl * dx / s, t_end - t)
        h1 = np.maximum(h + dt * r[0], 0.0)
        q1 = np.where(h1 > hdry, q + dt * r[1], 0.0)
        r2, _ = rhs(h1, q1)
        h = np.maximum(0.5 * (h + h1 + dt * r2[0]), 0.0)
        q = np.where(h > hdry, 0.5 * (q + q1 + dt * r2[1]), 0.0)
        t += dt
    eps_h = 0.002 * h0
    i = np.max(np.nonzero(h >= eps_h)[0])
    xf = xc[i] + (h[i] - eps_h) / (h[i] - h[i + 1]) * dx
    c0 = np.sqrt(G * h0)
    exact = (2 * c0 - 3 * np.sqrt(G * eps_h)) * t_end
    xi = xc / t_end
    he = np.where(xi <= -c0, h0, np.where(xi < 2 * c0, (2 * c0 - xi)**2 / (9 * G), 0.0))
    return (exact - xf) / dx, np.sum(abs(h - he)) * dx


if __name__ == "__main__":
    flux = sys.argv[1] if len(sys.argv) > 1 else "trrs"
    front = sys.argv[2] if len(sys.argv) > 2 else "ghost"
    cfl = float(sys.argv[3]) if len(sys.argv) > 3 else 0.4
    for n in (100, 200, 400, 800):
        lag, l1 = run(n, flux, front, cfl)
        print(f"{flux} {front} cfl {cfl:.2f} {n:4d} cells: front lag {lag:5.2f} cells, L1 {l1:.4f} m^2")
