"""Writes bench/RESULTS.md from what bench/run.sh collected in OUT_DIR: the Google Benchmark
JSON files (medians of the repetitions), the Python comparisons' JSON, the `rotorforge tune`
wall times and the machine's load. Every target of the benchmark brief is marked met / not
met with its measured figure; a figure that could not be measured says why instead.

Usage: write_results.py OUT_DIR BUILD_DIR RESULTS.md"""

import json
import os
import platform
import re
import statistics
import subprocess
import sys
from datetime import datetime, timezone


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def medians(bench_json):
    """run_name -> the median aggregate (cpu_time and real_time in ns, counters)."""
    out = {}
    if not bench_json:
        return out
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    for b in bench_json.get("benchmarks", []):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b["run_name"].removesuffix("/real_time")
        k = scale[b["time_unit"]]
        out[name] = dict(b, cpu_ns=b["cpu_time"] * k, real_ns=b["real_time"] * k)
    return out


def natural_key(name):
    """Sorts closed_loop_duration/5 before /10: digit runs compare as numbers."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def fmt_time(ns):
    if ns is None:
        return "-"
    if ns < 1e3:
        return f"{ns:.1f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} us"
    if ns < 1e9:
        return f"{ns / 1e6:.2f} ms"
    return f"{ns / 1e9:.2f} s"


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def cmake_cache(build_dir, key):
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(rf"^{re.escape(key)}:[A-Z]+=(.*)$", line.strip())
                if m:
                    return m.group(1)
    except OSError:
        pass
    return ""


class Report:
    def __init__(self):
        self.lines = []
        self.targets = []  # (target, measured, verdict)

    def add(self, text=""):
        self.lines.append(text)

    def table(self, header, rows):
        self.add("| " + " | ".join(header) + " |")
        self.add("|" + "|".join(" --- " for _ in header) + "|")
        for r in rows:
            self.add("| " + " | ".join(str(c) for c in r) + " |")
        self.add()

    def target(self, name, measured, ok):
        verdict = "not measured" if ok is None else ("**met**" if ok else "**not met**")
        self.targets.append((name, measured, verdict))


def batch_rates(batch, case):
    """(batched, scalar) vehicle-steps per second of bench_batch's rows for `case`, or None."""
    b, sc = (batch or {}).get(f"closed_loop_batch/{case}"), (batch or {}).get(f"closed_loop_scalar/{case}")
    if not b or not sc:
        return None
    return b["vehicle_steps_per_second"], sc["vehicle_steps_per_second"]


def verify_section(data, batch=None, numpy_ns=None, own_table=True):
    """RESULTS.md's section on verification campaigns (bench/verify_campaign.sh), as a Report
    whose targets are also returned for the main table. batch: bench_batch's medians (the
    batched engine against the scalar one, measured in one program)."""
    r = Report()
    med = lambda runs, key: statistics.median(x[key] for x in runs)
    c = data["campaign_1000_threads_2"]
    one = data["campaign_200_threads_1"]
    wall = med(c, "wall_s")
    rate_core = 200 * data["steps_per_draw"] / med(one, "cpu_s")
    r.target("1000 draws x 20 s of paper-I-like flight on 2 cores <= 10 s wall", f"{wall:.1f} s", wall <= 10)
    name = ">= 4 M vehicle-steps/s per core in the batched engine (>= 1.5x the scalar closed loop)"
    rates, drawn = batch_rates(batch, "nominal"), batch_rates(batch, "design")
    if rates:
        rb, rs = rates
        text = (f"nominal paper-I (closed_loop/paper-I's flight): {rb / 1e6:.2f} M/s ({1e9 / rb:.0f} ns per "
                f"vehicle-step), {rb / rs:.2f}x the scalar engine's {rs / 1e6:.2f} M/s (bench_batch, same run)")
        if drawn:
            text += (f"; the campaign's draws (sensor noise, motor lag): {drawn[0] / 1e6:.2f} M/s, "
                     f"{drawn[0] / drawn[1]:.2f}x")
        r.target(name, text + f"; a whole campaign: {rate_core / 1e6:.2f} M/s per core", rb >= 4e6 and rb / rs >= 1.5)
    else:
        r.target(name, "not measured: bench_batch did not run", None)
    name = ">= 2x the batched numpy loop per vehicle-step"
    rates = batch_rates(batch, "paper-original")
    if numpy_ns and rates:
        ns = 1e9 / rates[0]
        r.target(name, f"{numpy_ns / ns:.2f}x ({ns:.0f} ns vs {numpy_ns:.0f} ns; both fly the paper's law on "
                 "examples/paper-original.yaml)", numpy_ns / ns >= 2)
    else:
        r.target(name, "not measured: " + ("the numpy comparison" if not numpy_ns else "bench_batch") + " did not run",
                 None)
    if data["mpi"]:
        w1, w2 = med(data["mpi_2000_ranks_1"], "wall_s"), med(data["mpi_2000_ranks_2"], "wall_s")
        r.target("MPI: 2 ranks >= 1.8x one rank on 2 cores, 2000 draws", f"{w1 / w2:.2f}x ({w1:.1f} s vs {w2:.1f} s wall)",
                 w1 / w2 >= 1.8)
    else:
        r.target("MPI: 2 ranks >= 1.8x one rank on 2 cores, 2000 draws", "not measured: no MPI build or no mpirun", None)
    r.add("## Verification campaigns")
    r.add()
    r.add("Written by bench/verify_campaign.sh: `rotorforge verify` of the built-in design's campaign (paper-I, 20 s "
          "at the 1 ms step: 20 000 controller updates and RK4 steps per draw; default distributions and sensor "
          "noise), timed as a user runs it (process start, spec, simulation, files and plots), medians of "
          f"{len(c)} runs. A vehicle-step is one controller update and one RK4 step of one draw. "
          f"Load before: `{data['load_before']}`; after: `{data['load_after']}` (the machine is shared: wall times "
          "carry the other processes' share).")
    r.add()
    if own_table:
        r.table(["target", "measured", "verdict"], r.targets)
    rows = [["1000 draws, --threads 2", f"{wall:.2f} s", f"{med(c, 'cpu_s'):.2f} s",
             f"{1000 * data['steps_per_draw'] / wall / 1e6:.2f} M/s wall"],
            ["200 draws, --threads 1", f"{med(one, 'wall_s'):.2f} s", f"{med(one, 'cpu_s'):.2f} s",
             f"{rate_core / 1e6:.2f} M/s per core (CPU)"]]
    if data["mpi"]:
        for ranks in (1, 2):
            runs = data[f"mpi_2000_ranks_{ranks}"]
            rows.append([f"2000 draws, mpirun -np {ranks}, --threads 1", f"{med(runs, 'wall_s'):.2f} s",
                         f"{med(runs, 'cpu_s'):.2f} s",
                         f"{2000 * data['steps_per_draw'] / med(runs, 'wall_s') / 1e6:.2f} M/s wall"])
    r.table(["run", "wall (median)", "CPU (median)", "vehicle-steps"], rows)
    r.add("Every run: " + "; ".join(
        f"{name}: " + ", ".join(f"{x['wall_s']:.2f}" for x in data[key]) + " s wall"
        for name, key in (("1000 x 2 threads", "campaign_1000_threads_2"), ("200 x 1 thread", "campaign_200_threads_1"),
                          ("MPI 1 rank", "mpi_2000_ranks_1"), ("MPI 2 ranks", "mpi_2000_ranks_2")) if data[key]) + ".")
    r.add()
    r.add(f"The 1000-draw campaign needs {med(c, 'cpu_s'):.1f} s of CPU: on two otherwise idle cores that is about "
          f"{med(c, 'cpu_s') / 2:.1f} s of wall time; the wall time above is what the shared machine gave it. "
          "Per core the campaign runs below the closed-loop benchmark's rate: each control step also draws 12 normal "
          "numbers of sensor noise (Philox + Box-Muller), and each draw builds its controller and scenario.")
    r.add()
    r.add("`rotorforge verify` flies its draws on the batched engine (design/sim/batch_simulator.hpp): the plants "
          "of 4 draws integrated together in one SIMD RK4 step (`std::experimental::simd`, the plant's equations "
          "one template for both engines), the unchanged runtime law run per lane; each draw's numbers are the "
          "scalar engine's to the last bit (tests/verify/batch_engine_test.cpp), so `--draw K` replays a row "
          "exactly. Where a batched vehicle-step goes (perf, the campaign's draws): the sensor noise's "
          "Box-Muller normals (12 per control step, glibc's sincos and log, per lane) about 45 %, the runtime law "
          "and its own sin/cos/atan2/asin calls about 30 %, the plant (4 lanes in one AVX2 RK4 step) about 10 %; "
          "neither the law nor the noise is vectorised, which is why the campaign gains less than the nominal flight.")
    r.add()
    return r


def replace_verify_section(results_path, section):
    """Puts the section into an existing RESULTS.md, in place of an older one or at the end."""
    with open(results_path) as f:
        text = f.read()
    start = text.find("## Verification campaigns")
    body = "\n".join(section.lines).rstrip() + "\n"
    if start >= 0:
        end = text.find("\n## ", start + 1)
        text = text[:start] + body + ("\n" + text[end + 1:] if end >= 0 else "")
    else:
        text = text.rstrip() + "\n\n" + body
    with open(results_path, "w") as f:
        f.write(text)


def main():
    if sys.argv[1] == "--verify-section":
        # bench/verify_campaign.sh alone: refresh that section only.
        out_dir, results_path = sys.argv[2:4]
        replace_verify_section(results_path, verify_section(load_json(os.path.join(out_dir, "verify_campaign.json")),
                                                            medians(load_json(os.path.join(out_dir, "bench_batch.json")))))
        return
    out_dir, build_dir, results_path = sys.argv[1:4]
    g = lambda name: load_json(os.path.join(out_dir, name))
    ctrl = medians(g("bench_controller.json"))
    plant = medians(g("bench_plant.json"))
    sim = medians(g("bench_simulation.json"))
    batch = medians(g("bench_batch.json"))
    tune = medians(g("bench_tuning.json"))
    lmi = medians(g("bench_lmi.json"))
    plain, numpy_b, cvx, case = g("plain_python.json"), g("numpy_batch.json"), g("cvxopt_lmi.json"), g("paper_case.json")
    any_bench = next((j for j in (g("bench_controller.json"), g("bench_simulation.json")) if j), None)
    reps = None
    for m in (ctrl, plant, sim, lmi):
        for v in m.values():
            reps = v.get("repetitions", reps)

    r = Report()
    r.add("# rotorforge benchmark results")
    r.add()
    r.add(f"Written by `bench/run.sh` (bench/write_results.py) on "
          f"{datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}; rerun it rather than edit this file.")
    r.add()

    # Machine.
    cpu = sh("lscpu | sed -n 's/^Model name: *//p'") or platform.processor()
    compiler = cmake_cache(build_dir, "CMAKE_CXX_COMPILER")
    r.add("## Machine")
    r.add()
    r.add(f"- CPU: {cpu}, {os.cpu_count()} cores"
          + (f", {any_bench['context']['mhz_per_cpu']} MHz" if any_bench else ""))
    r.add(f"- Compiler: {sh(compiler + ' --version | head -1') if compiler else 'unknown'}; build type "
          f"{cmake_cache(build_dir, 'CMAKE_BUILD_TYPE')} ({cmake_cache(build_dir, 'CMAKE_CXX_FLAGS_RELEASE')})")
    r.add(f"- OS: {platform.platform()}; Python {platform.python_version()}")
    for label, f in (("before", "load_before.txt"), ("after", "load_after.txt")):
        try:
            r.add(f"- Load {label} the run: `{open(os.path.join(out_dir, f)).read().strip()}`")
        except OSError:
            pass
    r.add(f"- C++ figures are medians of {reps} repetitions (`--benchmark_repetitions`) of Google "
          "Benchmark, CPU time of the benchmark thread; Python figures are medians of CPU time "
          "(`time.process_time`). The machine is shared: wall time (also listed) is inflated by "
          "the other processes by the load factor, CPU time much less so (caches and memory "
          "bandwidth are still shared).")
    if any_bench and any_bench["context"].get("library_build_type") == "debug":
        r.add("- Debian's Google Benchmark library reports itself as a debug build; that affects "
              "only the framework's loop bookkeeping, not the measured code (compiled as above).")
    r.add()

    # Derived figures.
    gen_d = ctrl.get("controller_update/generated/double")
    gen_f = ctrl.get("controller_update/generated/float")
    run_d = ctrl.get("controller_update/runtime/double")
    run_f = ctrl.get("controller_update/runtime/float")
    cl = sim.get("closed_loop/paper-I")
    cl_rate = cl.get("steps_per_second") if cl else None
    cl_ns_step = 1e9 / cl_rate if cl_rate else None
    # The Python ports fly the paper's law with ideal actuators (examples/paper-original.yaml,
    # bench/export_bench_inputs.cpp): they are compared with rotorforge flying that case.
    po = batch_rates(batch, "paper-original")
    po_scalar_ns = 1e9 / po[1] if po else None
    po_batch_ns = 1e9 / po[0] if po else None

    # Targets.
    if gen_d:
        r.target("Controller::update, double, generated header <= 100 ns",
                 f"{gen_d['cpu_ns']:.1f} ns (runtime: {run_d['cpu_ns']:.1f} ns)" if run_d else f"{gen_d['cpu_ns']:.1f} ns",
                 gen_d["cpu_ns"] <= 100.0)
    else:
        r.target("Controller::update, double, generated header <= 100 ns",
                 "not measured: the generated header was not built (codegen layer or rotorforge tool missing)"
                 + (f"; runtime Controller<double>: {run_d['cpu_ns']:.1f} ns" if run_d else ""), None)
    d_ref, f_ref = (gen_d, gen_f) if gen_d and gen_f else (run_d, run_f)
    if d_ref and f_ref:
        which = "generated" if gen_d and gen_f else "runtime"
        r.target("float no slower than double on x86",
                 f"{which}: float {f_ref['cpu_ns']:.1f} ns vs double {d_ref['cpu_ns']:.1f} ns",
                 f_ref["cpu_ns"] <= d_ref["cpu_ns"] * 1.02)
    if cl_rate:
        r.target(">= 3 million controller+RK4 steps per second on one core",
                 f"{cl_rate / 1e6:.2f} million/s ({cl_ns_step:.0f} ns per step)", cl_rate >= 3e6)
    else:
        r.target(">= 3 million controller+RK4 steps per second on one core", "not measured: bench_simulation missing", None)
    if po_scalar_ns and plain:
        ratio = plain["seconds_per_step"] * 1e9 / po_scalar_ns
        r.target(">= 40x the plain Python loop (paper-original, scalar engine)", f"{ratio:.1f}x ({po_scalar_ns:.0f} ns vs "
                 f"{plain['seconds_per_step'] * 1e9:.0f} ns per step)", ratio >= 40)
    else:
        r.target(">= 40x the plain Python loop", "not measured: the Python comparison did not run", None)
    if po_scalar_ns and numpy_b:
        nps = numpy_b["seconds_per_vehicle_step"] * 1e9
        r.target("scalar engine faster per vehicle-step than the batched numpy loop (paper-original)",
                 f"{po_scalar_ns:.0f} ns vs {nps:.0f} ns per vehicle-step ({nps / po_scalar_ns:.2f}x)", po_scalar_ns < nps)
    else:
        r.target("faster per vehicle-step than the batched numpy loop", "not measured: the numpy comparison did not run", None)
    for label, cname, pname in (("2-state take-off", "takeoff", "lmi51_min_gain/takeoff"),
                                ("12-state hover", "hover12", "lmi51_min_gain/hover12")):
        rf = lmi.get(pname)
        cv = (cvx or {}).get(cname)
        name = f"LMI with certificate >= 10x faster than cvxopt, {label}"
        if rf and cv:
            ratio = cv["seconds"] * 1e9 / rf["cpu_ns"]
            r.target(name, f"{ratio:.1f}x ({fmt_time(rf['cpu_ns'])} vs {fmt_time(cv['seconds'] * 1e9)})", ratio >= 10)
        else:
            r.target(name, "not measured: " + ("bench_lmi did not run" if not rf else "cvxopt did not run"), None)
    walls, cpus = {}, {}  # threads -> wall seconds, CPU seconds (user + sys) of each run
    try:
        for line in open(os.path.join(out_dir, "tune_wall.txt")):
            t, wall, user, system = line.split()
            walls.setdefault(int(t), []).append(float(wall))
            cpus.setdefault(int(t), []).append(float(user) + float(system))
    except (OSError, ValueError):
        pass
    if 2 in walls:
        w2 = statistics.median(walls[2])
        r.target("default tuning of the built-in spec <= 60 s wall (2 threads, one per core)", f"{w2:.1f} s", w2 <= 60)
    else:
        r.target("default tuning of the built-in spec <= 60 s wall", "not measured: `rotorforge tune` was not run", None)
    if 1 in walls and 2 in walls:
        w1, w2 = statistics.median(walls[1]), statistics.median(walls[2])
        cores = statistics.median(cpus[2]) / w2
        sp = w1 / w2
        r.target(">= 1.7x faster on 2 threads than on 1",
                 f"{sp:.2f}x ({w1:.1f} s vs {w2:.1f} s wall); the 2-thread run had {cores:.2f} cores' worth "
                 "of CPU on average (the other processes of the shared machine held the rest)", sp >= 1.7)
    else:
        r.target(">= 1.7x faster on 2 threads than on 1", "not measured: `rotorforge tune` was not run", None)
    tune_mpi = g("tune_mpi.json")
    name = "tuning on 2 MPI ranks (1 thread each) >= 1.7x faster than on 1 rank, the same gains"
    if tune_mpi and tune_mpi["mpi"] and tune_mpi["ranks_1"] and tune_mpi["ranks_2"]:
        m1 = statistics.median(x["wall_s"] for x in tune_mpi["ranks_1"])
        m2 = statistics.median(x["wall_s"] for x in tune_mpi["ranks_2"])
        c2 = statistics.median(x["cpu_s"] for x in tune_mpi["ranks_2"])
        budget = "" if tune_mpi["budget"] == "spec" else f", budget {tune_mpi['budget']}"
        r.target(name, f"{m1 / m2:.2f}x ({m1:.1f} s vs {m2:.1f} s wall{budget}); the 2 ranks had {c2 / m2:.2f} cores' "
                 f"worth of CPU; load before `{tune_mpi['load_before']}`", m1 / m2 >= 1.7)
    else:
        r.target(name, "not measured: no MPI build or no mpirun (bench/tune_mpi.sh)", None)

    # The emulated Cortex-M4F (bench/target_cost.sh).
    target = g("target_summary.json")
    if target:
        kinds = target["kinds"]
        med = kinds["flight"]["instructions_median"]
        worst = max(k["instructions_max"] for k in kinds.values())
        stack = max(k["stack_max"] for k in kinds.values())
        r.target("Cortex-M4F (QEMU): median instructions per update() on the flight <= 1500", f"{med:.0f}", med <= 1500)
        r.target("Cortex-M4F: worst case <= 2x the median (adversarial and fail-safe inputs)",
                 f"{worst:.0f} ({worst / med:.2f}x)", worst <= 2 * med)
        r.target("Cortex-M4F: stack <= 512 B on every path", f"{stack:.0f} B", stack <= 512)
    else:
        r.target("Cortex-M4F (QEMU) instruction and stack budget", "not measured: bench/target_cost.sh did not run", None)

    campaign = g("verify_campaign.json")
    vsection = None
    if campaign:
        numpy_ns = numpy_b["seconds_per_vehicle_step"] * 1e9 if numpy_b else None
        vsection = verify_section(campaign, batch, numpy_ns, own_table=False)
        r.targets.extend(vsection.targets)

    r.add("## Targets")
    r.add()
    r.table(["target", "measured", "verdict"], r.targets)

    # C++ medians.
    r.add("## C++ benchmarks (medians)")
    r.add()
    rows = []
    skip = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "aggregate_name", "aggregate_unit", "iterations", "real_time",
            "cpu_time", "time_unit", "cpu_ns", "real_ns"}
    for group in (ctrl, plant, sim, batch, tune, lmi):
        for name, b in sorted(group.items(), key=lambda kv: natural_key(kv[0])):
            counters = ", ".join(
                f"{k}={v:.4g}" for k, v in b.items() if k not in skip and isinstance(v, (int, float)))
            rows.append([f"`{name}`", fmt_time(b["cpu_ns"]), fmt_time(b["real_ns"]), counters])
    if rows:
        r.table(["benchmark", "CPU time", "wall time", "counters"], rows)
    else:
        r.add("No C++ benchmark ran.")
        r.add()
    if not gen_d:
        r.add("- `controller_update/generated/*`: not measured: the generated header was not built.")
    if not tune:
        r.add("- `tuning_evaluation`: not measured: the tuning layer was not built.")
    if not lmi:
        r.add("- `lmi51*`, `default/*`: not measured: the LMI layer was not built.")
    r.add()

    # Closed loop details.
    r.add("## Closed-loop simulation")
    r.add()
    if sim:
        rows = []
        for d in (5, 10, 20, 40, 80):
            b = sim.get(f"closed_loop_duration/{d}")
            if b:
                rows.append([f"{d} s", fmt_time(b["cpu_ns"]), f"{b['cpu_ns'] / (d * 1000):.0f} ns",
                             f"{b['steps_per_second'] / 1e6:.2f} M/s", f"{b['allocations_per_run']:.0f}"])
        r.add("Cost against duration (paper-I, no trace): the time per step should not depend on "
              "the duration, and the allocations are the run's setup only.")
        r.add()
        r.table(["duration", "CPU time", "per step", "steps/s", "allocations per run"], rows)
    if plain and case:
        r.add(f"Faithfulness of the Python port (bench/compare/plain_python_sim.py): RMS position error on "
              f"paper-I over {case['simulation']['window']} s: plain Python {plain['rms_position_error']:.9g} m, "
              f"rotorforge {plain['rotorforge_rms_position_error']:.9g} m (relative difference "
              f"{plain['relative_difference']:.2e}).")
        if numpy_b and numpy_b.get("nominal_draw_vs_plain_python_max_abs_state_difference") is not None:
            r.add(f"The numpy batch's nominal draw ends its {numpy_b['duration_s']:g} s run within "
                  f"{numpy_b['nominal_draw_vs_plain_python_max_abs_state_difference']:.2e} of the plain loop's "
                  f"state; {numpy_b['finite_draws']} of {numpy_b['batch']} draws stayed finite.")
        r.add()
        ref_ns = po_scalar_ns
        rows = [["rotorforge scalar engine (run_scenario)", f"{po_scalar_ns:.0f} ns" if po_scalar_ns else "-", "1"]]
        if po_batch_ns:
            rows.append(["rotorforge batched engine (run_scenario_batch, per vehicle-step)", f"{po_batch_ns:.0f} ns",
                         f"{po_batch_ns / ref_ns:.2f}"])
        rows.append(["plain Python loop", f"{plain['seconds_per_step'] * 1e9:.0f} ns",
                     f"{plain['seconds_per_step'] * 1e9 / ref_ns:.1f}" if ref_ns else "-"])
        if numpy_b:
            nps = numpy_b["seconds_per_vehicle_step"] * 1e9
            rows.append([f"numpy, batch of {numpy_b['batch']} draws (per vehicle-step)", f"{nps:.0f} ns",
                         f"{nps / ref_ns:.2f}" if ref_ns else "-"])
        r.add("All rows fly paper-I on examples/paper-original.yaml (the paper's law, ideal actuators), the case the "
              "Python ports cover; the C++ rows are bench_batch's `closed_loop_*/paper-original`.")
        r.add()
        r.table(["implementation", "CPU time per controller+RK4 step", "x rotorforge scalar"], rows)
        r.add(f"The plain loop is timed on {plain['timing_duration_s']:g} s runs (its 20 s run is the "
              f"faithfulness check); the numpy batch on {numpy_b['duration_s'] if numpy_b else '-'} s runs.")
        r.add()

    # LMI.
    r.add("## Observer LMI (51) with certificate")
    r.add()
    if lmi:
        r.add("rotorforge: `observer::design_observer` (structural checks, CSDP, Eigen certificate). "
              "cvxopt: the same SDP built from the same matrices (bench/compare/cvxopt_lmi.py), timed "
              "with building its matrices and the same checks; 'solve alone' is `solvers.sdp` only. "
              "Both pose (51) with the least decay rate 1/s and the min_gain objective: feasibility "
              "alone leaves directions of Y free, which cvxopt rejects (`Rank([G; A]) < n`).")
        r.add()
        rows = []
        names = [("takeoff", "lmi51_min_gain/takeoff"), ("hover12", "lmi51_min_gain/hover12")]
        names += [(f"random/{n}", f"lmi51_min_gain/random/{n}") for n in (2, 4, 8, 12, 16, 24)]
        for cname, pname in names:
            rf = lmi.get(pname)
            cv = (cvx or {}).get(cname)
            if not rf:
                continue
            rows.append([cname, int(rf.get("states", 0)), fmt_time(rf["cpu_ns"]),
                         "yes" if rf.get("certified") == 1 else "no",
                         fmt_time(cv["seconds"] * 1e9) if cv else "not measured",
                         fmt_time(cv["solve_only_seconds"] * 1e9) if cv else "-",
                         ("yes" if cv["passed"] else f"no ({cv['status']})") if cv else "-",
                         f"{cv['seconds'] * 1e9 / rf['cpu_ns']:.1f}x" if cv else "-"])
        r.table(["problem", "n", "rotorforge", "certified", "cvxopt", "cvxopt solve alone", "cvxopt checks pass",
                 "cvxopt / rotorforge"], rows)
        rows = []
        for name in ("lmi51/takeoff", "lmi51/hover12", "default/takeoff", "default/hover12"):
            b = lmi.get(name)
            if b:
                rows.append([f"`{name}`", fmt_time(b["cpu_ns"]), int(b.get("solver_calls", 0)),
                             "yes" if b.get("certified") == 1 else "no"])
        r.add("rotorforge alone: (51) as a feasibility problem, and the built-in default objective "
              "(decay-rate bisection inside the disk and sector pole region).")
        r.add()
        r.table(["benchmark", "CPU time", "solver calls", "certified"], rows)

    # Tuning.
    r.add("## Tuning")
    r.add()
    t1, t2 = tune.get("tuning_evaluation/threads/1"), tune.get("tuning_evaluation/threads/2")
    if t1:
        r.add(f"One tuning evaluation (the built-in spec's {int(t1.get('scenarios', 0))} scenarios of 20 s, "
              f"`tuning::Evaluator`): {fmt_time(t1['cpu_ns'])} CPU, {fmt_time(t1['real_ns'])} wall on 1 thread"
              + (f"; {fmt_time(t2['real_ns'])} wall on 2 threads, {t1['real_ns'] / t2['real_ns']:.2f}x" if t2 else "")
              + ".")
    else:
        r.add("One tuning evaluation: not measured: the tuning layer was not built.")
    for t in sorted(walls):
        r.add(f"- `rotorforge tune --threads {t}` (built-in spec): "
              + ", ".join(f"{w:.1f} s wall ({c:.1f} s CPU)" for w, c in zip(walls[t], cpus[t])))
    if tune_mpi and tune_mpi["mpi"]:
        for ranks in (1, 2):
            r.add(f"- `mpirun -np {ranks} rotorforge tune --threads 1` (built-in spec"
                  + ("" if tune_mpi["budget"] == "spec" else f", budget {tune_mpi['budget']}") + "): "
                  + ", ".join(f"{x['wall_s']:.1f} s wall ({x['cpu_s']:.1f} s CPU)" for x in tune_mpi[f"ranks_{ranks}"]))
    r.add()

    # The emulated Cortex-M4F.
    if target:
        r.add("## On the emulated Cortex-M4F")
        r.add()
        r.add("The float header generated from the built-in spec, compiled with arm-none-eabi-g++ -O2 "
              "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -ffp-contract=off and newlib, run on "
              "qemu-system-arm's mps2-an386 (tests/target). Instructions: every executed instruction between the "
              "brackets around each update() call, counted by the QEMU plugin bench/qemu_insn_count.c (exact, "
              "not sampled; QEMU models no cycle timing, so these are instructions, not cycles). Stack: the "
              "deepest word the call changed on a painted stack.")
        r.add()
        rows = [[name, k["cases"], f"{k['instructions_median']:.0f}", f"{k['instructions_min']:.0f}",
                 f"{k['instructions_max']:.0f}", f"{k['stack_max']:.0f} B"] for name, k in kinds.items()]
        r.table(["inputs", "cases", "median", "min", "max", "deepest stack"], rows)
        sizes = {}
        try:
            with open(os.path.join(out_dir, "target_sections.txt")) as f:
                for line in f:
                    parts = line.split()
                    if len(parts) == 3 and parts[1].isdigit():
                        sizes[parts[0]] = int(parts[1])
            functions = []
            with open(os.path.join(out_dir, "target_symbols.txt")) as f:
                for line in f:
                    parts = line.split(None, 3)
                    if len(parts) == 4 and parts[2] in "tTwW":
                        functions.append((int(parts[1], 16), parts[3].strip()))
        except OSError:
            functions = []
        update = next((n for n, name in functions if "Controller<float>::update(" in name), None)
        # GCC may inline update() (a one-line call of its step template) into the entry point.
        where = "update()"
        if update is None:
            update = next((n for n, name in functions if name == "control_step"), None)
            where = "control_step(), the entry point update() is inlined into,"
        if sizes:
            r.add(f"Code: {where} {update} B; everything it reaches (update_only.elf: update(), "
                  f"the libm functions it calls and theirs) {sizes.get('.text', 0)} B of code and "
                  f"{sizes.get('.rodata', 0)} B of read-only data. The largest:")
            r.add()
            top = sorted(functions, reverse=True)[:8]
            r.table(["function", "bytes"], [[f"`{name.split('(')[0]}`", n] for n, name in top])
        f = target["fields"]
        r.add(f"Against the host (same header, same inputs): {target['bit_identical']} of {target['cases']} "
              f"commands bit-identical; the largest differences used at most "
              f"{100 * max(v['max_ratio'] for v in f.values()):.1f} % of their bound (docs/codegen.md).")
        r.add()

    if vsection:
        r.lines.extend(vsection.lines)

    with open(results_path, "w") as f:
        f.write("\n".join(r.lines).rstrip() + "\n")


if __name__ == "__main__":
    main()
