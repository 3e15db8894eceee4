"""Theorem 4.1's LMI (51) solved with cvxopt, the way a Python user would pose it, for the
problems bench_lmi solves with rotorforge (read from export_bench_inputs' lmi_problems.json,
so the matrices are the same):
    minimise t over P = P^T, Y, F, t  with  P >= I,  He(P A - Y C) <= -margin I,
    He(P A - Y C) + 2 alpha P <= -margin I,  E^T P = F C,  [[t I, Y], [Y^T, t I]] >= 0
(design/lmi/design_lmis.hpp, objective min_gain with the least decay rate alpha: the
normalisation P >= I, the strict LMIs with the same margin; the equality goes to cvxopt as
A x = b). Feasibility alone cannot be
given to cvxopt: Y enters (51) only through He(Y C), so some directions of Y are free and
cvxopt stops with "Rank([G; A]) < n"; the gain bound pins them. Each solve is followed by the checks
rotorforge's certificate starts with (min eig P > 0, max eig of (51) < 0, ||E^T P - F C||,
eig(A - L C) stable), timed with it: the C++ figure is design_observer with its certificate.

Usage: cvxopt_lmi.py LMI_PROBLEMS.json OUT.json [--repeats N]  (problems over 1 s: once)
Times are CPU time of this process (time.process_time), as Google Benchmark's figures are
CPU time of the benchmark thread: on a shared machine wall time measures the neighbours."""

import argparse
import json
import statistics
import time

import numpy as np
from cvxopt import matrix, solvers

solvers.options["show_progress"] = False


def build(A, C, E, margin, alpha):
    """The SDP in cvxopt's form: min c^T x, sum_j x_j G_j + S = h (S >= 0), A_eq x = b, with
    x = [svec(P), vec(Y), vec(F), t]."""
    n, p, r = A.shape[0], C.shape[0], E.shape[1]
    cols_P, cols_Y, cols_F = [], [], []
    for i in range(n):
        for j in range(i, n):
            B = np.zeros((n, n))
            B[i, j] = B[j, i] = 1.0
            cols_P.append(B)
    for i in range(n):
        for j in range(p):
            B = np.zeros((n, p))
            B[i, j] = 1.0
            cols_Y.append(B)
    for i in range(r):
        for j in range(p):
            B = np.zeros((r, p))
            B[i, j] = 1.0
            cols_F.append(B)
    nv = len(cols_P) + len(cols_Y) + len(cols_F) + 1
    he = lambda M: M + M.T
    # Block 1: -P + S = -I  (P >= I).  Block 2: He(P A - Y C) + S = -margin I.
    # Block 3: -[[t I, Y], [Y^T, t I]] + S = 0.  Block 4: He(P A - Y C) + 2 alpha P + S = -margin I.
    G1 = np.zeros((n * n, nv))
    G2 = np.zeros((n * n, nv))
    G4 = np.zeros((n * n, nv))
    m3 = n + p
    G3 = np.zeros((m3 * m3, nv))
    Aeq = np.zeros((r * n, nv))
    for k, B in enumerate(cols_P):
        G1[:, k] = -B.ravel(order="F")
        G2[:, k] = he(B @ A).ravel(order="F")
        G4[:, k] = (he(B @ A) + 2 * alpha * B).ravel(order="F")
        Aeq[:, k] = (E.T @ B).ravel(order="F")
    off = len(cols_P)
    for k, B in enumerate(cols_Y):
        G2[:, off + k] = he(-B @ C).ravel(order="F")
        G4[:, off + k] = G2[:, off + k]
        M = np.zeros((m3, m3))
        M[:n, n:] = B
        M[n:, :n] = B.T
        G3[:, off + k] = -M.ravel(order="F")
    off += len(cols_Y)
    for k, B in enumerate(cols_F):
        Aeq[:, off + k] = (-B @ C).ravel(order="F")
    G3[:, nv - 1] = -np.eye(m3).ravel(order="F")
    c = np.zeros(nv)
    c[nv - 1] = 1.0
    h1 = -np.eye(n)
    h2 = -margin * np.eye(n)
    h3 = np.zeros((m3, m3))
    return (matrix(c), [matrix(G1), matrix(G2), matrix(G3), matrix(G4)],
            [matrix(h1), matrix(h2), matrix(h3), matrix(h2)],
            matrix(Aeq), matrix(np.zeros(r * n)))


def unpack(x, n, p, r):
    x = np.array(x).ravel()
    P = np.zeros((n, n))
    k = 0
    for i in range(n):
        for j in range(i, n):
            P[i, j] = P[j, i] = x[k]
            k += 1
    Y = x[k:k + n * p].reshape(n, p)
    k += n * p
    F = x[k:k + r * p].reshape(r, p)
    return P, Y, F, x[-1]


def solve_and_check(prob, margin, alpha):
    A, C, E = (np.array(prob[key], dtype=float) for key in ("A", "C", "E"))
    n, p, r = A.shape[0], C.shape[0], E.shape[1]
    c, Gs, hs, Aeq, beq = build(A, C, E, margin, alpha)
    sol = solvers.sdp(c, Gs=Gs, hs=hs, A=Aeq, b=beq)
    P, Y, F, t = unpack(sol["x"], n, p, r)
    L = np.linalg.solve(P, Y)
    norm_p = np.linalg.norm(P, 2)
    lyap = P @ A - Y @ C
    checks = {
        "status": sol["status"],
        "min_eig_P_rel": float(np.linalg.eigvalsh(P).min() / norm_p),
        "lyapunov_max_eig_rel": float(np.linalg.eigvalsh(lyap + lyap.T).max() / norm_p),
        "decay_rate_max_eig_rel": float(np.linalg.eigvalsh(lyap + lyap.T + 2 * alpha * P).max() / norm_p),
        "equality_residual_rel": float(np.linalg.norm(E.T @ P - F @ C) / norm_p),
        "spectral_abscissa": float(np.linalg.eigvals(A - L @ C).real.max()),
        "gain_bound_t": float(t),
        "norm_Y": float(np.linalg.norm(Y, 2)),
    }
    # The tolerances of rotorforge's certificate (design/lmi/certificate.hpp).
    checks["passed"] = bool(checks["min_eig_P_rel"] > 1e-9 and checks["lyapunov_max_eig_rel"] < -1e-9
                        and checks["decay_rate_max_eig_rel"] < -1e-9
                        and checks["equality_residual_rel"] < 1e-6 and checks["spectral_abscissa"] < 0
                        and checks["norm_Y"] <= t * (1 + 1e-6))
    return checks


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("problems")
    ap.add_argument("out")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    spec = json.load(open(args.problems))
    margin, alpha = spec["strict_margin"], spec["decay_rate"]
    results = {}
    for prob in spec["problems"]:
        # The large problems take seconds a solve: they are timed once.
        times, checks = [], None
        while len(times) < (args.repeats if not times or times[0] < 1.0 else 1):
            t0 = time.process_time()
            checks = solve_and_check(prob, margin, alpha)
            times.append(time.process_time() - t0)
        # The SDP solve alone, without building the matrices or checking.
        A, C, E = (np.array(prob[key], dtype=float) for key in ("A", "C", "E"))
        c, Gs, hs, Aeq, beq = build(A, C, E, margin, alpha)
        solve_times = []
        for _ in range(len(times)):
            t0 = time.process_time()
            solvers.sdp(c, Gs=Gs, hs=hs, A=Aeq, b=beq)
            solve_times.append(time.process_time() - t0)
        results[prob["name"]] = dict(checks, states=int(A.shape[0]), seconds=statistics.median(times),
                                     solve_only_seconds=statistics.median(solve_times), runs_s=times)
        print(f"cvxopt {prob['name']:>10}: {1e3 * statistics.median(times):8.2f} ms "
              f"(solve alone {1e3 * statistics.median(solve_times):8.2f} ms), status {checks['status']}, "
              f"checks {'pass' if checks['passed'] else 'FAIL'}")
    json.dump(results, open(args.out, "w"), indent=1)


if __name__ == "__main__":
    main()
