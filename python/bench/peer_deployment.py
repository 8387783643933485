"""SciPy peer of DTES's massless baseline deployment (issue #24 item 5): the same equations (MODEL.md §2–5), the
same tolerance and the same loss-factor damping, written directly in NumPy/SciPy, timed beside DTES's own
benchmark of the same run (BM_DeploymentBaselineMassless) by scripts/bench-peer.

Equations (rotating frame of the reference orbit, x along-track, z toward the Earth; MODEL.md §2–3), 2-D:
  ẍ = 2ω ż − ω²(τ−1) x + f_x,   z̈ = −2ω ẋ − ω²(τ−1)(z − R) + f_z,   τ − 1 = (1+u)^(−3/2) − 1, u = (x² + z(z−2R))/R²
  tension T = EA ξ + cA ξ̇, ξ = (l − l₀)/l₀, ξ̇ = (l̇ l₀ − l l̇₀)/l₀², cA = η √(EA m_r l₀) (loss factor η),
  +T ê/M₁ on the main body, −T ê/M₂ on the subsatellite, ê from the main body to the subsatellite.
The baseline law (AAS 97-406): l₀ = 1 m + 0.5 m/s · t to 19 500 m (t₁ = 38 998 s), uniform braking to 20 000 m
(t₂ = 40 998 s), then 20 000 s on station. The integration restarts at t₁ and t₂ as DTES's does (its law knots).
The baseline never goes slack (DTES: 0 slack events), so T is clamped at 0 without event location.

    /usr/bin/python3 python/bench/peer_deployment.py [--method RK45|DOP853] [--tol 1e-8]
prints one JSON line: method, wall time, RHS evaluations and the results compared with DTES.
"""
import argparse
import json
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

# The baseline (mission_configs/dtes_baseline.json; DTES's fixture drops its tolerance for the module's 1e-8).
OMEGA, R = 0.00106, 7078140.0
M1, M2 = 35.0, 15.0
E, DIAMETER, STRANDS, ETA = 5.0e10, 1.0e-4, 2, 0.02  # η: the Kevlar loss factor DTES's material table gives
L_INIT, V0, L_BRAKE, L_FINAL, ON_STATION = 1.0, 0.5, 19500.0, 20000.0, 20000.0

EA = E * STRANDS * math.pi * DIAMETER ** 2 / 4
M_R = M1 * M2 / (M1 + M2)
ETA_SQRT_EA_MR = ETA * math.sqrt(EA * M_R)
T1 = (L_BRAKE - L_INIT) / V0
K_BRAKE = V0 * V0 / (2 * (L_FINAL - L_BRAKE))
T2 = T1 + V0 / K_BRAKE
T_END = T2 + ON_STATION


def law(t):
    """Free length l₀ and exit velocity l̇₀ of the baseline law."""
    if t <= T1:
        return L_INIT + V0 * t, V0
    if t <= T2:
        d = t - T1
        return L_BRAKE + V0 * d - 0.5 * K_BRAKE * d * d, V0 - K_BRAKE * d
    return L_FINAL, 0.0


def tau_minus_one(u):
    q = math.sqrt(1.0 + u)
    s = 1.0 / q
    return -u / (q * (1.0 + q)) * (s * s + s + 1.0)


def rhs(t, y):
    x1, z1, x2, z2, vx1, vz1, vx2, vz2 = y
    dx, dz = x2 - x1, z2 - z1
    l = math.sqrt(dx * dx + dz * dz)
    ex, ez = dx / l, dz / l
    ldot = ex * (vx2 - vx1) + ez * (vz2 - vz1)
    l0, l0dot = law(t)
    xi = (l - l0) / l0
    xidot = (ldot * l0 - l * l0dot) / (l0 * l0)
    T = EA * xi + ETA_SQRT_EA_MR * math.sqrt(l0) * xidot
    if not (xi > 0 and T > 0):
        T = 0.0
    w2 = OMEGA * OMEGA
    tm1 = tau_minus_one((x1 * x1 + z1 * (z1 - 2 * R)) / (R * R))
    tm2 = tau_minus_one((x2 * x2 + z2 * (z2 - 2 * R)) / (R * R))
    return (vx1, vz1, vx2, vz2,
            2 * OMEGA * vz1 - w2 * tm1 * x1 + T * ex / M1,
            -2 * OMEGA * vx1 - w2 * tm1 * (z1 - R) + T * ez / M1,
            2 * OMEGA * vz2 - w2 * tm2 * x2 - T * ex / M2,
            -2 * OMEGA * vx2 - w2 * tm2 * (z2 - R) - T * ez / M2)


def initial_state():
    """MODEL.md §5: centre of mass at rest at O, along the local vertical, separating at the exit velocity."""
    M = M1 + M2
    z1, z2 = -M2 / M * L_INIT, M1 / M * L_INIT
    return np.array([0.0, z1, 0.0, z2, 0.0, -M2 / M * V0, 0.0, M1 / M * V0])


def tension(t, y):
    x1, z1, x2, z2, vx1, vz1, vx2, vz2 = y
    dx, dz = x2 - x1, z2 - z1
    l = math.hypot(dx, dz)
    ldot = (dx * (vx2 - vx1) + dz * (vz2 - vz1)) / l
    l0, l0dot = law(t)
    xi = (l - l0) / l0
    T = EA * xi + ETA_SQRT_EA_MR * math.sqrt(l0) * (ldot * l0 - l * l0dot) / (l0 * l0)
    return T if xi > 0 and T > 0 else 0.0


def run(method, tol):
    """The three law pieces with restarts at the knots, 10 s samples (as DTES's output); returns the result."""
    y = initial_state()
    nfev = 0
    samples_t, samples_y = [], []
    t0 = 0.0
    for t_end in (T1, T2, T_END):
        t_eval = np.arange(math.ceil(t0 / 10) * 10, t_end, 10.0)
        t_eval = np.append(t_eval, t_end)  # the knot: the next piece starts from the state there
        sol = solve_ivp(rhs, (t0, t_end), y, method=method, rtol=tol, atol=tol, t_eval=t_eval)
        if not sol.success:
            raise RuntimeError(sol.message)
        nfev += sol.nfev
        samples_t.append(sol.t)
        samples_y.append(sol.y)
        y = sol.y[:, -1]
        t0 = t_end
    t = np.concatenate(samples_t)
    Y = np.concatenate(samples_y, axis=1)
    T = np.array([tension(ti, Y[:, i]) for i, ti in enumerate(t)])
    l_final = math.hypot(Y[2, -1] - Y[0, -1], Y[3, -1] - Y[1, -1])
    return {"nfev": nfev, "max_tension_N_on_10s_samples": float(T.max()), "final_length_m": l_final}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--method", default="RK45")
    ap.add_argument("--tol", type=float, default=1e-8)
    a = ap.parse_args()
    s, c = time.perf_counter(), time.process_time()
    out = run(a.method, a.tol)
    wall, cpu = time.perf_counter() - s, time.process_time() - c
    out.update({"method": a.method, "tolerance": a.tol, "wall_s": wall, "cpu_s": cpu})
    print(json.dumps(out))


if __name__ == "__main__":
    main()
