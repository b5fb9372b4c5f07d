#!/usr/bin/python3
"""Independent 1-D reference of deckflow's scheme on Ritter's dry-bed dam break (numpy).

HLLC-type wave speeds with the dry-front speed u + 2c, MUSCL on (h, u) with a choice of
limiter (first order next to dry cells), SSP-RK2, CFL 0.4 — the scheme of
deckflow/src/solver.cpp written again from its description in docs/deckflow.md, to tell a
property of the method from a bug. It prints how far the front where h = eps h0
(eps = 0.002, exact x = (2 c0 - 3 sqrt(g eps h0)) t, benchmarks.md) lags, in cells.
Usage: /usr/bin/python3 scripts/ritter_reference.py [first|minmod|mc|superbee] [cfl]
"""
import sys

import numpy as np

G = 9.81


def limiter(name):
    if name == "minmod":
        return lambda a, b: np.where(a * b > 0, np.sign(a) * np.minimum(abs(a), abs(b)), 0.0)
    if name == "superbee":
        return lambda a, b: np.where(
            a * b > 0, np.sign(a) * np.maximum(np.minimum(2 * abs(a), abs(b)), np.minimum(abs(a), 2 * abs(b))), 0.0)
    return lambda a, b: np.where(
        a * b > 0, np.sign(a) * np.minimum(np.minimum(2 * abs(a), 2 * abs(b)), 0.5 * abs(a + b)), 0.0)


def flux(hL, uL, hR, uR, hdry):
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


def run(n, scheme, cfl, h0=10.0, t_end=1.0, hdry=1e-6):
    x0, L = -20.0, 50.0
    dx = L / n
    xc = x0 + (np.arange(n) + 0.5) * dx
    h = np.where(xc < 0, h0, 0.0)
    q = np.zeros(n)
    lim = limiter(scheme)

    def rhs(h, q):
        hp = np.concatenate([[h[0]], h, [h[-1]]])
        qp = np.concatenate([[-q[0]], q, [q[-1]]])  # reflecting left wall, open right end
        wet = hp > hdry
        u = np.where(wet, qp / np.maximum(hp, 1e-300), 0.0)
        sh, su = np.zeros_like(hp), np.zeros_like(hp)
        if scheme != "first":
            ok = np.zeros_like(wet)
            ok[1:-1] = wet[:-2] & wet[1:-1] & wet[2:]
            sh[1:-1] = lim(hp[1:-1] - hp[:-2], hp[2:] - hp[1:-1]) * ok[1:-1]
            su[1:-1] = lim(u[1:-1] - u[:-2], u[2:] - u[1:-1]) * ok[1:-1]
        F, smax = flux(hp[:-1] + 0.5 * sh[:-1], u[:-1] + 0.5 * su[:-1], hp[1:] - 0.5 * sh[1:],
                       u[1:] - 0.5 * su[1:], hdry)
        return -(F[:, 1:] - F[:, :-1]) / dx, smax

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
    front = np.nan
    for i in range(n - 2, -1, -1):
        if h[i] >= eps_h and h[i + 1] < eps_h:
            front = xc[i] + (h[i] - eps_h) / (h[i] - h[i + 1]) * dx
            break
    exact = (2 * np.sqrt(G * h0) - 3 * np.sqrt(G * eps_h)) * t_end
    return front, (exact - front) / dx


if __name__ == "__main__":
    scheme = sys.argv[1] if len(sys.argv) > 1 else "mc"
    cfl = float(sys.argv[2]) if len(sys.argv) > 2 else 0.4
    for n in (100, 200, 400, 800):
        front, lag = run(n, scheme, cfl)
        print(f"{scheme:8s} cfl {cfl:.2f} {n:4d} cells: front {front:7.3f} m, lag {lag:5.2f} cells")
