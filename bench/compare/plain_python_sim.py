"""The paper-I closed loop written in plain Python, as a user without rotorforge would:
a Python RK4 loop of the design model (9) corrected per ERRATA items 1-7, flown by a
line-by-line port of runtime/controller.hpp (position loop (20)-(40), the exact desired
attitude of ERRATA item 11, the ZOH command filters, the sliding-mode attitude law (43) with
ERRATA items 2-3, 8 and 15, the mixer (10) corrected), with the simulator's rules
(design/sim/simulator.hpp): controller every 1 ms step, ideal actuators, divergence check
every step, RMS position error over the metrics window at the control instants.

Usage: plain_python_sim.py PAPER_CASE.json OUT.json [--timing-duration S] [--repeats N]
Prints the RMS error of the 20 s run next to rotorforge's and the time per step of short
runs (the timed ones; the long run is the faithfulness check).
Times are CPU time of this process (time.process_time), as Google Benchmark's figures are
CPU time of the benchmark thread: on a shared machine wall time measures the neighbours."""

import argparse
import json
import math
import statistics
import time

TWO_PI = 6.283185307179586
INF = float("inf")


class Vehicle:
    def __init__(self, v, inertia_scale=(1.0, 1.0, 1.0)):
        self.mass = v["mass"]
        self.arm = v["arm_length"]
        self.kappa = v["thrust_coefficient"]
        self.tau = v["drag_torque_coefficient"]
        self.J = [v["inertia"][i] * inertia_scale[i] for i in range(3)]
        self.Jr = v["rotor_inertia"]
        self.drag_rot = list(v["rotational_drag"])
        self.drag_tr = list(v["translational_drag"])
        self.g = v["gravity"]

    def coefficients(self):
        """a[1]..a[11] of eq. (9) (a[0] unused)."""
        jx, jy, jz = self.J
        return [0.0, (jy - jz) / jx, self.Jr / jx, self.drag_rot[0] / jx,
                (jz - jx) / jy, self.Jr / jy, self.drag_rot[1] / jy,
                (jx - jy) / jz, self.drag_rot[2] / jz,
                self.drag_tr[0] / self.mass, self.drag_tr[1] / self.mass, self.drag_tr[2] / self.mass]


class Mixer:
    """Eq. (10) with ERRATA items 6-7, and its inverse."""

    def __init__(self, veh, max_rotor_speed=INF):
        lk = veh.arm * veh.kappa
        self.g1, self.g2 = lk / veh.J[0], lk / veh.J[1]
        self.g3, self.g4 = veh.tau / veh.J[2], veh.kappa / veh.mass
        self.i1, self.i2, self.i3, self.i4 = 1 / self.g1, 1 / self.g2, 1 / self.g3, 1 / self.g4
        self.max_sq = INF if math.isinf(max_rotor_speed) else max_rotor_speed ** 2

    def to_rotor_speeds_squared(self, u):
        a, b, c, d = u[0] * self.i1, u[1] * self.i2, u[2] * self.i3, u[3] * self.i4
        odd, even = 0.5 * (d - c), 0.5 * (d + c)
        req = [0.5 * (odd - b), 0.5 * (even - a), 0.5 * (odd + b), 0.5 * (even + a)]
        clipped, saturated = [], False
        for w in req:
            if not (w >= 0.0):
                w, saturated = 0.0, True
            if w > self.max_sq:
                w, saturated = self.max_sq, True
            clipped.append(w)
        return req, clipped, saturated

    def to_inputs(self, w):
        return [self.g1 * (w[3] - w[1]), self.g2 * (w[2] - w[0]),
                self.g3 * (w[1] + w[3] - w[0] - w[2]), self.g4 * (w[0] + w[1] + w[2] + w[3])]


def gyro_speed(w):
    """varpi = Omega1 - Omega2 + Omega3 - Omega4 (ERRATA item 1)."""
    s = [math.sqrt(v) if v > 0.0 else 0.0 for v in w]
    return s[0] - s[1] + s[2] - s[3]


class CommandFilter:
    """y'' = wn^2 (u - y) - 2 zeta wn y', exact ZOH (runtime/command_filter.hpp)."""

    def __init__(self, wn, zeta, h):
        a = -zeta * wn
        if zeta < 1:
            wd = wn * math.sqrt(1 - zeta * zeta)
            e = math.exp(a * h)
            ec, es = e * math.cos(wd * h), e * math.sin(wd * h) / wd
        elif zeta > 1:
            d = wn * math.sqrt(zeta * zeta - 1)
            e_slow, e_fast = math.exp((a + d) * h), math.exp((a - d) * h)
            ec, es = 0.5 * (e_slow + e_fast), 0.5 * (e_slow - e_fast) / d
        else:
            e = math.exp(a * h)
            ec, es = e, e * h
        self.a00, self.a01 = ec + es * zeta * wn, es
        self.a10, self.a11 = -es * wn * wn, ec - es * zeta * wn
        self.wn2, self.tzw = wn * wn, 2 * zeta * wn
        self.reset()

    def reset(self):
        self.y, self.dy, self.started = 0.0, 0.0, False

    def update(self, u):
        if not self.started:
            self.y, self.dy, self.started = u, 0.0, True
        y, dy = self.y, self.dy
        out = (y, dy, self.wn2 * (u - y) - self.tzw * dy)
        self.y = self.a00 * y + self.a01 * dy + (1 - self.a00) * u
        self.dy = self.a10 * y + self.a11 * dy - self.a10 * u
        return out


def switching_function(form, s, phi):
    if form == "saturation" and phi > 0:
        r = s / phi
        return 1.0 if r > 1 else (-1.0 if r < -1 else r)
    if form == "tanh" and phi > 0:
        return math.tanh(s / phi)
    return 1.0 if s > 0 else (-1.0 if s < 0 else 0.0)


def clip(v, lim):
    if v > lim:
        return lim, True
    if v < -lim:
        return -lim, True
    return v, False


class Controller:
    """runtime/controller.hpp's update(), sliding-mode law, no control filter."""

    def __init__(self, case):
        c = case["controller"]
        if c["law"] != "sliding_mode" or c["control_filter"]:
            raise ValueError("the port covers the sliding-mode law without the control filter")
        veh = Vehicle(case["vehicle"])
        self.a, self.g = veh.coefficients(), veh.g
        self.rho, self.c, self.k = c["rho"], c["c"], c["k"]
        self.switching, self.phi_bl = c["switching"], c["boundary_layer"]
        self.max_tilt, self.min_vert = c["max_tilt"], c["min_vertical_acceleration"]
        mrs = c["max_rotor_speed"]
        self.mixer = Mixer(veh, INF if mrs is None else mrs)
        h = c["sample_period"]
        self.roll_f = CommandFilter(c["filter_frequency"], c["filter_damping"], h)
        self.pitch_f = CommandFilter(c["filter_frequency"], c["filter_damping"], h)
        self.last_w = [0.0] * 4
        self.safe_u = [0.0, 0.0, 0.0, self.g]

    def fail_safe(self):
        self.roll_f.reset()
        self.pitch_f.reset()
        req, clipped, _ = self.mixer.to_rotor_speeds_squared(self.safe_u)
        self.last_w = clipped
        return list(self.safe_u), req

    def update(self, x, r):
        pos, vel, acc, yaw, yaw_rate, yaw_acc = r
        if not all(math.isfinite(v) for v in x) or not all(
                math.isfinite(v) for v in pos + vel + acc + [yaw, yaw_rate, yaw_acc]):
            return self.fail_safe()
        a = self.a
        varpi = gyro_speed(self.last_w)
        # Position loop (20)-(40), ERRATA items 9 and 14.
        bias = (0.0, 0.0, self.g)
        drag = (a[9], a[10], a[11])
        v = [0.0, 0.0, 0.0]
        for j in range(3):
            p_, vl = x[6 + 2 * j], x[7 + 2 * j]
            ra, rb = self.rho[2 * j], self.rho[2 * j + 1]
            z = pos[j] - p_
            sp = vel[j] + ra * z - vl
            dv = acc[j] + ra * (vel[j] - vl)
            v[j] = dv + z + bias[j] + drag[j] * vl + rb * sp
        # Exact inverse of (41), ERRATA item 11, with the guards.
        v2, v4, v6 = v
        if not (v6 >= self.min_vert):
            v6 = self.min_vert
        m = max(abs(v2), abs(v4), abs(v6))
        thrust = 0.0
        if m > 0:
            aa, bb, cc = v2 / m, v4 / m, v6 / m
            thrust = m * math.sqrt(aa * aa + bb * bb + cc * cc)
        cp, sp_ = math.cos(yaw), math.sin(yaw)
        sin_roll = (v2 * sp_ - v4 * cp) / thrust if thrust > 0 else 0.0
        sin_roll = 1.0 if sin_roll > 1 else (-1.0 if sin_roll < -1 else sin_roll)
        roll_d, _ = clip(math.asin(sin_roll), self.max_tilt)
        pitch_d, _ = clip(math.atan2(v2 * cp + v4 * sp_, v6), self.max_tilt)
        # Command filters, then the attitude law (43).
        rf = self.roll_f.update(roll_d)
        pf = self.pitch_f.update(pitch_d)
        angle, rate, accel = (rf[0], pf[0], yaw), (rf[1], pf[1], yaw_rate), (rf[2], pf[2], yaw_acc)
        p, q, rr = x[1], x[3], x[5]
        f = (a[1] * q * rr - a[2] * varpi * q - a[3] * p,
             a[4] * p * rr + a[5] * varpi * p - a[6] * q,
             a[7] * p * q - a[8] * rr)
        u = [0.0, 0.0, 0.0, thrust]
        for i in range(3):
            eps = angle[i] - x[2 * i]
            if i == 2:
                eps = math.remainder(eps, TWO_PI)
            er = rate[i] - x[2 * i + 1]
            s = er + self.c[i] * eps
            u[i] = accel[i] + self.c[i] * er - f[i] + self.k[i] * switching_function(self.switching, s, self.phi_bl)
        req, clipped, _ = self.mixer.to_rotor_speeds_squared(u)
        if not all(math.isfinite(w) for w in u + req + clipped):
            return self.fail_safe()
        self.last_w = clipped
        return u, req


class DesignPlant:
    """Eq. (9) with ERRATA items 1-5, driven by squared rotor speeds."""

    def __init__(self, veh):
        self.a, self.g = veh.coefficients(), veh.g
        self.mixer = Mixer(veh)

    def derivative(self, x, u, varpi):
        a = self.a
        cphi, sphi = math.cos(x[0]), math.sin(x[0])
        cth, sth = math.cos(x[2]), math.sin(x[2])
        cpsi, spsi = math.cos(x[4]), math.sin(x[4])
        return [x[1], a[1] * x[3] * x[5] - a[2] * varpi * x[3] - a[3] * x[1] + u[0],
                x[3], a[4] * x[1] * x[5] + a[5] * varpi * x[1] - a[6] * x[3] + u[1],
                x[5], a[7] * x[1] * x[3] - a[8] * x[5] + u[2],
                x[7], (cphi * sth * cpsi + sphi * spsi) * u[3] - a[9] * x[7],
                x[9], (cphi * sth * spsi - sphi * cpsi) * u[3] - a[10] * x[9],
                x[11], -self.g + cphi * cth * u[3] - a[11] * x[11]]


def rk4_step(plant, x, w, h):
    u = plant.mixer.to_inputs(w)
    varpi = gyro_speed(w)
    k1 = plant.derivative(x, u, varpi)
    k2 = plant.derivative([xi + 0.5 * h * ki for xi, ki in zip(x, k1)], u, varpi)
    k3 = plant.derivative([xi + 0.5 * h * ki for xi, ki in zip(x, k2)], u, varpi)
    k4 = plant.derivative([xi + h * ki for xi, ki in zip(x, k3)], u, varpi)
    h6 = h / 6.0
    return [xi + h6 * (a + 2.0 * (b + c) + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]


def paper_reference(t):
    """Section V.A: {cos t, sin t, 0.5 t, sin 0.5 t} with exact derivatives."""
    return ([math.cos(t), math.sin(t), 0.5 * t], [-math.sin(t), math.cos(t), 0.5],
            [-math.cos(t), -math.sin(t), 0.0], math.sin(0.5 * t), 0.5 * math.cos(0.5 * t),
            -0.25 * math.sin(0.5 * t))


def position_error(x, pos):
    ex, ey, ez = pos[0] - x[6], pos[1] - x[8], pos[2] - x[10]
    return math.sqrt(ex * ex + ey * ey + ez * ez)


def simulate(case, duration, bound=50.0):
    """Returns (rms position error over the window, final state, steps flown)."""
    h = case["simulation"]["step"]
    w0, w1 = case["simulation"]["window"]
    ctrl = Controller(case)
    plant = DesignPlant(Vehicle(case["vehicle"]))
    steps = round(duration / h)
    x = [0.0] * 12
    sum_sq, samples = 0.0, 0
    for k in range(steps + 1):
        t = k * h
        r = paper_reference(t)
        _, w = ctrl.update(x, r)
        if w0 - 1e-9 <= t <= w1 + 1e-9:
            e = position_error(x, r[0])
            sum_sq += e * e
            samples += 1
        if k >= steps:
            break
        x = rk4_step(plant, x, w, h)
        if not all(math.isfinite(v) for v in x) or position_error(x, r[0]) > bound:
            break
    return math.sqrt(sum_sq / max(samples, 1)), x, steps


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("paper_case")
    ap.add_argument("out")
    ap.add_argument("--timing-duration", type=float, default=2.0)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    case = json.load(open(args.paper_case))

    t0 = time.process_time()
    rms, _, steps_full = simulate(case, case["simulation"]["duration"])
    full_s = time.process_time() - t0
    ref = case["rotorforge_paper_I"]["rms_position_error"]

    times = []
    final = None
    for _ in range(args.repeats):
        t0 = time.process_time()
        _, final, steps = simulate(case, args.timing_duration)
        times.append(time.process_time() - t0)
    per_step = statistics.median(times) / steps
    out = {"rms_position_error": rms, "rotorforge_rms_position_error": ref,
           "relative_difference": abs(rms - ref) / ref,
           "full_run_seconds": full_s, "full_run_steps": steps_full,
           "timing_duration_s": args.timing_duration, "timing_runs_s": times,
           "seconds_per_step": per_step, "steps_per_second": 1.0 / per_step,
           "final_state_timing_run": final}
    json.dump(out, open(args.out, "w"), indent=1)
    print(f"plain Python, paper-I 20 s: RMS position error {rms:.6g} m; rotorforge {ref:.6g} m "
          f"(difference {100 * out['relative_difference']:.3g} %)")
    print(f"plain Python: {per_step * 1e6:.1f} us per controller+RK4 step "
          f"(median of {args.repeats} runs of {args.timing_duration:g} s)")


if __name__ == "__main__":
    main()
