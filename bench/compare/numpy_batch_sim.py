"""The paper-I closed loop vectorized with numpy over a batch of Monte Carlo draws, the way
a user would fly many perturbed vehicles at once: the same model and controller as
plain_python_sim.py (the port of runtime/controller.hpp), every quantity an array over the
batch. Draw i scales the plant's inertia per axis uniformly in [0.75, 1.45] (the span of
scenarios II and III, the tuner's inertia range); the controller believes the nominal
vehicle. Draw 0 is the nominal vehicle, whose final state must agree with the plain Python
loop's. The batch has no per-draw fail-safe branch for non-finite inputs (the count of draws
that stayed finite is reported) and covers the critically damped command filter only.

Usage: numpy_batch_sim.py PAPER_CASE.json PLAIN.json OUT.json [--batch N] [--duration S]
       [--repeats R] [--seed S]
Times are CPU time of this process (time.process_time), as Google Benchmark's figures are
CPU time of the benchmark thread: on a shared machine wall time measures the neighbours."""

import argparse
import json
import math
import statistics
import time

import numpy as np

TWO_PI = 6.283185307179586


def coefficients(v, scale):
    """a[1]..a[11] of eq. (9) for each draw: arrays of shape (N,) (a[0] unused)."""
    jx, jy, jz = (v["inertia"][i] * scale[:, i] for i in range(3))
    jr, dr, dt, m = v["rotor_inertia"], v["rotational_drag"], v["translational_drag"], v["mass"]
    one = np.ones_like(jx)
    return [0 * one, (jy - jz) / jx, jr / jx, dr[0] / jx, (jz - jx) / jy, jr / jy, dr[1] / jy,
            (jx - jy) / jz, dr[2] / jz, dt[0] / m * one, dt[1] / m * one, dt[2] / m * one], (jx, jy, jz)


class BatchController:
    """runtime/controller.hpp's update() for N vehicles at once (sliding-mode law)."""

    def __init__(self, case, n):
        c, v = case["controller"], case["vehicle"]
        if c["law"] != "sliding_mode" or c["control_filter"] or c["max_rotor_speed"] is not None:
            raise ValueError("the batch port covers the sliding-mode law, no control filter, no rotor limit")
        self.a, _ = coefficients(v, np.ones((1, 3)))
        self.a = [float(x[0]) for x in self.a]
        self.g = v["gravity"]
        self.rho, self.c, self.k = c["rho"], c["c"], c["k"]
        self.switching, self.phi_bl = c["switching"], c["boundary_layer"]
        self.max_tilt, self.min_vert = c["max_tilt"], c["min_vertical_acceleration"]
        lk = v["arm_length"] * v["thrust_coefficient"]
        # The inverse gains as the runtime mixer computes them: 1 / (forward gain).
        self.i = (1 / (lk / v["inertia"][0]), 1 / (lk / v["inertia"][1]),
                  1 / (v["drag_torque_coefficient"] / v["inertia"][2]), 1 / (v["thrust_coefficient"] / v["mass"]))
        wn, zeta, h = c["filter_frequency"], c["filter_damping"], c["sample_period"]
        if zeta != 1.0:
            raise ValueError("the batch port covers the critically damped command filter only")
        e = math.exp(-zeta * wn * h)
        ec, es = e, e * h
        self.ad = (ec + es * zeta * wn, es, -es * wn * wn, ec - es * zeta * wn)
        self.wn2, self.tzw = wn * wn, 2 * zeta * wn
        self.filt = None  # [y_roll, dy_roll, y_pitch, dy_pitch], started at the first update
        self.last_w = np.zeros((4, n))

    def sw(self, s):
        if self.switching == "saturation" and self.phi_bl > 0:
            return np.clip(s / self.phi_bl, -1.0, 1.0)
        if self.switching == "tanh" and self.phi_bl > 0:
            return np.tanh(s / self.phi_bl)
        return np.sign(s)

    def filter_step(self, idx, u):
        y, dy = self.filt[idx], self.filt[idx + 1]
        out = (y, dy, self.wn2 * (u - y) - self.tzw * dy)
        a00, a01, a10, a11 = self.ad
        self.filt[idx] = a00 * y + a01 * dy + (1 - a00) * u
        self.filt[idx + 1] = a10 * y + a11 * dy - a10 * u
        return out

    def update(self, x, r):
        pos, vel, acc, yaw, yaw_rate, yaw_acc = r
        a = self.a
        sq = np.sqrt(np.maximum(self.last_w, 0.0))
        varpi = sq[0] - sq[1] + sq[2] - sq[3]
        bias, drag = (0.0, 0.0, self.g), (a[9], a[10], a[11])
        v = []
        for j in range(3):
            p_, vl = x[6 + 2 * j], x[7 + 2 * j]
            ra, rb = self.rho[2 * j], self.rho[2 * j + 1]
            z = pos[j] - p_
            v.append(acc[j] + ra * (vel[j] - vl) + z + bias[j] + drag[j] * vl + rb * (vel[j] + ra * z - vl))
        v2, v4, v6 = v
        v6 = np.where(v6 >= self.min_vert, v6, self.min_vert)
        m = np.maximum(np.abs(v2), np.maximum(np.abs(v4), np.abs(v6)))  # v6 > 0, so m > 0
        thrust = m * np.sqrt((v2 / m) ** 2 + (v4 / m) ** 2 + (v6 / m) ** 2)
        cp, sp = math.cos(yaw), math.sin(yaw)
        sin_roll = np.clip((v2 * sp - v4 * cp) / thrust, -1.0, 1.0)
        roll_d = np.clip(np.arcsin(sin_roll), -self.max_tilt, self.max_tilt)
        pitch_d = np.clip(np.arctan2(v2 * cp + v4 * sp, v6), -self.max_tilt, self.max_tilt)
        if self.filt is None:
            self.filt = [roll_d.copy(), np.zeros_like(roll_d), pitch_d.copy(), np.zeros_like(pitch_d)]
        rf = self.filter_step(0, roll_d)
        pf = self.filter_step(2, pitch_d)
        angle, rate, accel = (rf[0], pf[0], yaw), (rf[1], pf[1], yaw_rate), (rf[2], pf[2], yaw_acc)
        p, q, rr = x[1], x[3], x[5]
        f = (a[1] * q * rr - a[2] * varpi * q - a[3] * p,
             a[4] * p * rr + a[5] * varpi * p - a[6] * q,
             a[7] * p * q - a[8] * rr)
        u = []
        for i in range(3):
            eps = angle[i] - x[2 * i]
            if i == 2:
                eps = eps - TWO_PI * np.round(eps / TWO_PI)  # remainder(eps, 2 pi), ties to even
            er = rate[i] - x[2 * i + 1]
            u.append(accel[i] + self.c[i] * er - f[i] + self.k[i] * self.sw(er + self.c[i] * eps))
        u.append(thrust)
        aa, bb, cc, dd = (u[j] * self.i[j] for j in range(4))
        odd, even = 0.5 * (dd - cc), 0.5 * (dd + cc)
        req = np.array([0.5 * (odd - bb), 0.5 * (even - aa), 0.5 * (odd + bb), 0.5 * (even + aa)])
        self.last_w = np.maximum(req, 0.0)
        return req


class BatchPlant:
    """Eq. (9) with ERRATA items 1-5 for N perturbed vehicles; RK4 with the input held."""

    def __init__(self, case, scale):
        v = case["vehicle"]
        self.a, (jx, jy, jz) = coefficients(v, scale)
        self.g = v["gravity"]
        lk = v["arm_length"] * v["thrust_coefficient"]
        self.gains = (lk / jx, lk / jy, v["drag_torque_coefficient"] / jz, v["thrust_coefficient"] / v["mass"])

    def derivative(self, x, u, varpi):
        a = self.a
        cphi, sphi, cth, sth, cpsi, spsi = np.cos(x[0]), np.sin(x[0]), np.cos(x[2]), np.sin(x[2]), np.cos(x[4]), np.sin(x[4])
        return np.array([
            x[1], a[1] * x[3] * x[5] - a[2] * varpi * x[3] - a[3] * x[1] + u[0],
            x[3], a[4] * x[1] * x[5] + a[5] * varpi * x[1] - a[6] * x[3] + u[1],
            x[5], a[7] * x[1] * x[3] - a[8] * x[5] + u[2],
            x[7], (cphi * sth * cpsi + sphi * spsi) * u[3] - a[9] * x[7],
            x[9], (cphi * sth * spsi - sphi * cpsi) * u[3] - a[10] * x[9],
            x[11], -self.g + cphi * cth * u[3] - a[11] * x[11]])

    def rk4_step(self, x, w, h):
        g1, g2, g3, g4 = self.gains
        u = (g1 * (w[3] - w[1]), g2 * (w[2] - w[0]), g3 * (w[1] + w[3] - w[0] - w[2]), g4 * (w[0] + w[1] + w[2] + w[3]))
        sq = np.sqrt(np.maximum(w, 0.0))
        varpi = sq[0] - sq[1] + sq[2] - sq[3]
        k1 = self.derivative(x, u, varpi)
        k2 = self.derivative(x + 0.5 * h * k1, u, varpi)
        k3 = self.derivative(x + 0.5 * h * k2, u, varpi)
        k4 = self.derivative(x + h * k3, u, varpi)
        return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)


def paper_reference(t):
    return ([math.cos(t), math.sin(t), 0.5 * t], [-math.sin(t), math.cos(t), 0.5],
            [-math.cos(t), -math.sin(t), 0.0], math.sin(0.5 * t), 0.5 * math.cos(0.5 * t),
            -0.25 * math.sin(0.5 * t))


def simulate(case, scale, duration):
    h = case["simulation"]["step"]
    n = scale.shape[0]
    ctrl, plant = BatchController(case, n), BatchPlant(case, scale)
    steps = round(duration / h)
    x = np.zeros((12, n))
    for k in range(steps):
        w = ctrl.update(x, paper_reference(k * h))
        x = plant.rk4_step(x, w, h)
    return x, steps


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("paper_case")
    ap.add_argument("plain")
    ap.add_argument("out")
    ap.add_argument("--batch", type=int, default=1000)
    ap.add_argument("--duration", type=float, default=2.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    case = json.load(open(args.paper_case))
    plain = json.load(open(args.plain))
    rng = np.random.default_rng(args.seed)
    scale = rng.uniform(0.75, 1.45, size=(args.batch, 3))
    scale[0] = 1.0
    times, x, steps = [], None, 0
    with np.errstate(all="ignore"):
        for _ in range(args.repeats):
            t0 = time.process_time()
            x, steps = simulate(case, scale, args.duration)
            times.append(time.process_time() - t0)
    per_vehicle_step = statistics.median(times) / (steps * args.batch)
    agree = None
    if abs(plain["timing_duration_s"] - args.duration) < 1e-12:
        agree = float(np.max(np.abs(x[:, 0] - np.array(plain["final_state_timing_run"]))))
    out = {"batch": args.batch, "duration_s": args.duration, "steps": steps, "runs_s": times,
           "seconds_per_vehicle_step": per_vehicle_step, "vehicle_steps_per_second": 1.0 / per_vehicle_step,
           "finite_draws": int(np.isfinite(x).all(axis=0).sum()),
           "nominal_draw_vs_plain_python_max_abs_state_difference": agree}
    json.dump(out, open(args.out, "w"), indent=1)
    print(f"numpy batch of {args.batch}: {per_vehicle_step * 1e9:.0f} ns per vehicle-step "
          f"(median of {args.repeats} runs of {args.duration:g} s); nominal draw vs plain Python: "
          f"max |dx| = {agree:.3g}")


if __name__ == "__main__":
    main()
