#!/usr/bin/env python3
"""Merge the C++ (Google Benchmark JSON) and Python (bench_python.py JSON) results into one table:
case | time/item | peer | cw speed-up | accuracy, followed by the issue's targets, met or missed.

usage: format_results.py CPP_JSON PY_JSON [KEY=VALUE ...] [--cpp-extra=JSON ...]   (markdown on stdout)
--cpp-extra: a later Google Benchmark JSON (a re-run subset) whose cases replace those of CPP_JSON
of the same name (its rows are marked "re-run").

Time per item: C++ single-threaded cases use CPU time (less sensitive to a shared machine), the
threaded Strategy II scan wall time; Python cases as recorded by bench_python.py.
"cw speed-up" is always (time of the non-cw side) / (time of the cw side), so > 1 means cw is
faster: for a cw row, peer time / its time; for a peer row (CVODE, odeint, numpy, scipy), its
time / the cw case's time.
"""
import json
import math
import sys

# C++ case -> (peer case, description, accuracy note when the case has no `err` counter)
CF = "closed form"
CPP = {
    "BM_Stm<float>": (None, "STM 6x6 build, float", CF),
    "BM_Stm<double>": (None, "STM 6x6 build, double", CF),
    "BM_Propagate<float>": (None, "homogeneous propagate, float, 1 state", CF),
    "BM_Propagate<double>": (None, "homogeneous propagate, double, 1 state", CF),
    "BM_PropagateBatch<float>": (None, "homogeneous propagate, float, batch 1e6", CF),
    "BM_PropagateBatch<double>": ("py.numpy.propagate.batch_1e6",
                                  "homogeneous propagate, double, batch 1e6", CF),
    "BM_Sici<float>": (None, "Si/Ci, float", "few ulp (tests)"),
    "BM_Sici<double>": ("py.scipy.sici.batch_1e6", "Si/Ci, double", "py.sici.batch_1e6"),
    "BM_SiciAux": (None, "auxiliary f, g", "few ulp (tests)"),
    "BM_SiciBatch": ("BM_Sici<double>", "Si/Ci batch (cw::simd::sici_batch), 1024 sorted arguments",
                     "test_sici bounds (tests/simd)"),
    "BM_SiciBatchShuffled": ("BM_Sici<double>", "Si/Ci batch, the same arguments shuffled",
                             "test_sici bounds (tests/simd)"),
    "BM_LinearMassPropagate<float>": (None, "linear-mass burn propagate, float", "<=1.4e-6 (tests)"),
    "BM_LinearMassPropagate<double>": ("py.numpy.linear_mass.batch_1e6",
                                       "linear-mass burn propagate, double", "py.linear_mass.batch_1e6"),
    "BM_LinearMassPropagateBatch": ("BM_LinearMassPropagate<double>",
                                    "linear-mass burn propagate, double, batch (cw::simd)",
                                    "bits of cw::linear_mass_propagate"),
    "BM_LinearMassFinal": ("BM_CvodeLinear/12", "linear-mass burn, final state t=2667 s",
                           "py.linear_mass.scalar"),
    "BM_ExponentialMassPropagate": (None, "exponential-mass burn propagate", "<=4.2e-15 (tests)"),
    "BM_ExponentialMassFinal": ("BM_CvodeExponential/12", "exponential-mass burn, final state",
                                "<=4.2e-15 (tests)"),
    "BM_PlanPropagate": (None, "BurnPlan propagate (burn + coast)", CF),
    "BM_CollisionVelocity": (None, "collision velocity (32)-(34)", CF),
    "BM_CollisionCase": (None, "one Strategy II case, exact r_max", "exact r_max"),
    "BM_StrategyIIScan/1/iterations:3/real_time": ("py.numpy.scan_1s.grid",
                                                   "Strategy II grid 975061 cases, 1 thread",
                                                   "exact r_max"),
    "BM_StrategyIIScan/0/iterations:3/real_time": ("py.numpy.scan_1s.grid",
                                                   "Strategy II grid 975061 cases, all threads",
                                                   "exact r_max"),
    "BM_StrategyIIScanSimd/1/iterations:3/real_time": (
        "BM_StrategyIIScan/1/iterations:3/real_time",
        "Strategy II grid 975061 cases, 1 thread, compiled SIMD lanes (cw::simd::collision_map)",
        "bits of cw::collision_map"),
    "BM_StrategyIIScanSimd/0/iterations:3/real_time": (
        "BM_StrategyIIScan/0/iterations:3/real_time",
        "Strategy II grid 975061 cases, all threads, compiled SIMD lanes (cw::simd::collision_map)",
        "bits of cw::collision_map"),
}
# Strategy II per-case engines (the grid engine's former path), per case.
CPP["BM_StrategyIIPerCase/iterations:2"] = (None, "Strategy II per case via collision_velocity + "
                                            "max_range + max_radial, 1 thread", "exact r_max")
for tol in ("10", "12"):
    CPP[f"BM_CvodeLinear/{tol}"] = ("BM_LinearMassFinal", f"CVODE Adams, linear burn, rtol 1e-{tol}", None)
    CPP[f"BM_CvodeExponential/{tol}"] = ("BM_ExponentialMassFinal",
                                         f"CVODE Adams, exponential burn, rtol 1e-{tol}", None)
    for st in ("Dopri5", "Fehlberg78"):
        CPP[f"BM_Odeint{st}Linear/{tol}"] = ("BM_LinearMassFinal",
                                            f"odeint {st.lower()}, linear burn, rtol 1e-{tol}", None)
        CPP[f"BM_Odeint{st}Exponential/{tol}"] = ("BM_ExponentialMassFinal",
                                                 f"odeint {st.lower()}, exponential burn, rtol 1e-{tol}",
                                                 None)
# The vectorized batch (issue 14) at each instruction-set level, against the scalar batch.
for lvl, isa in enumerate(("scalar", "sse2", "avx2", "avx512")):
    for cnt, what in (("1000000", "batch 1e6"), ("4096", "batch 4096, cache-resident")):
        CPP[f"BM_PropagateBatchSimd<double>/{lvl}/{cnt}"] = (
            "BM_PropagateBatchSimd<double>/0/" + cnt if lvl else None,
            f"homogeneous propagate, double, {what}, {isa}", "bits of cw::propagate")
    CPP[f"BM_PropagateBatchSimd<float>/{lvl}/1000000"] = (
        "BM_PropagateBatch<float>", f"homogeneous propagate, float, batch 1e6, {isa}",
        "bits of cw::propagate")
CPP["BM_StreamBatchFloor"] = (None, "memory floor of a 1e6 batch: out = t x0 (read 56 B, write 48 B)",
                              "")
CPP["BM_StreamBatchFloorNT"] = (None, "the same floor with non-temporal stores, as propagate_batch writes "
                                "outputs of >= 8 MiB", "")
PEER_SIDE = ("BM_Cvode", "BM_Odeint", "py.numpy", "py.scipy", "py.solve_ivp", "py.numba")
GRID_CASES = 975061
THREADS_FREE = 2  # the cores of the issue's machine (the projections from CPU time)
SCAN_PER_GRID = ("BM_StrategyIIScan",)  # reported per grid, not per case


def fmt_time(s):
    if s is None or not math.isfinite(s):
        return "-"
    for unit, k in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if s >= k:
            return f"{s / k:.3g} {unit}"
    return f"{s / 1e-9:.3g} ns"


def load(cpp_path, py_path, extra_paths=()):
    rows = {}
    with open(cpp_path) as f:
        cpp = json.load(f)
    for path in extra_paths:
        with open(path) as f:
            extra = json.load(f)["benchmarks"]
        names = {b["name"] for b in extra}
        for b in extra:
            b["rerun"] = True
        cpp["benchmarks"] = [b for b in cpp["benchmarks"] if b["name"] not in names] + extra
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    for b in cpp["benchmarks"]:
        name = b["name"]
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        per_iter = (b["real_time"] if "real_time" in name else b["cpu_time"]) * scale[b["time_unit"]]
        ips = b.get("items_per_second")
        items_per_iter = 1.0
        if ips:
            # items_per_second is computed from the same clock as the time above
            items_per_iter = max(1.0, round(ips * per_iter))
        per_item = per_iter / items_per_iter
        if name.startswith(SCAN_PER_GRID):
            per_item = per_iter  # one item = the whole grid
        peer, desc, acc = CPP.get(name, (None, b.get("label") or name, None))
        if b.get("rerun"):
            desc += " (re-run)"
        rows[name] = {"name": name, "desc": desc, "t": per_item, "peer": peer,
                      "err": b.get("err"), "acc_note": acc, "extra": b}
    with open(py_path) as f:
        py = json.load(f)
    for r in py["records"]:
        rows[r["name"]] = {"name": r["name"], "desc": r["note"], "t": r["seconds_per_item"],
                           "peer": r["peer"], "err": r["accuracy"], "acc_note": None, "extra": r}
    for name, peer_name in (("py.numpy.propagate.batch_1e6", "py.propagate.batch_1e6"),
                            ("py.numpy.linear_mass.batch_1e6", "py.linear_mass.batch_1e6"),
                            ("py.scipy.sici.batch_1e6", "py.sici.batch_1e6"),
                            ("py.numpy.scan_1s.grid", "py.collision_map.grid_975061.threads1"),
                            ("py.numpy.quadform_1s.grid", "py.collision_map.grid_975061.threads1")):
        if name in rows and rows[name]["peer"] is None:
            rows[name]["peer"] = peer_name
    return cpp.get("context", {}), rows


def accuracy(rows, r):
    if r["err"] is not None:
        if r["name"].startswith(("py.collision_map", "BM_StrategyII")):
            return "exact r_max"
        if r["name"] in ("py.numpy.scan_1s.grid", "py.numpy.quadform_1s.grid"):
            return f"{r['err']:.1e} rel. (sampled)"
        return f"{r['err']:.1e}"
    note = r["acc_note"]
    if note in rows and rows[note]["err"] is not None:
        return f"{rows[note]['err']:.1e} (mpmath)"
    if note:
        return note
    return ""


def speedup(rows, r):
    p = rows.get(r["peer"]) if r["peer"] else None
    if p is None or r["t"] is None or p["t"] is None:
        return None
    if r["name"].startswith(PEER_SIDE):
        return r["t"] / p["t"]
    return p["t"] / r["t"]


def table(rows):
    out = ["| case | what | time/item | peer | cw speed-up | accuracy |",
           "|---|---|---:|---|---:|---|"]
    for name, r in rows.items():
        if r["t"] is None:
            continue
        sp = speedup(rows, r)
        out.append(f"| `{name}` | {r['desc']} | {fmt_time(r['t'])} | "
                   f"{'`' + r['peer'] + '`' if r['peer'] else ''} | "
                   f"{'' if sp is None else f'{sp:,.3g}x'} | {accuracy(rows, r)} |")
    notes = [r for r in rows.values() if r["t"] is None]
    for r in notes:
        out.append(f"| `{r['name']}` | {r['desc']} | - | | | {r['err']:.1e} |")
    return "\n".join(out)


def _checker(lines):
    """check(label, value, goal, unit, higher_is_better, why): appends '- label: value (target) ->
    MET / MISSED by f x' + why to lines."""
    def check(label, value, goal, unit, higher_is_better, why=""):
        if value is None:
            lines.append(f"- {label}: not measured")
            return
        ok = value >= goal if higher_is_better else value <= goal
        factor = (goal / value) if higher_is_better else (value / goal)
        verdict = "MET" if ok else f"MISSED by {factor:.2f}x"
        lines.append(f"- {label}: {value:,.4g} {unit} (target {'>=' if higher_is_better else '<='} "
                     f"{goal:,.4g}) -> {verdict}{why}")
    return check


def _err(rows, name):
    e = rows.get(name, {}).get("err")
    return "n/a" if e is None else f"{e:.1e}"


def issue14_targets(rows):
    """The table of issue 14, in its order: value, ratio to the target, MET/MISSED, and for a miss
    the floor measured in the same run."""
    def t(name):
        return rows[name]["t"] if name in rows else None

    lines = []
    check = _checker(lines)
    ns = 1e9
    best = next((lvl for lvl in (3, 2, 1, 0) if t(f"BM_PropagateBatchSimd<double>/{lvl}/1000000")), None)
    if best is None:
        check("homogeneous propagate, batch, double, 1 thread", None, 8, "ns/state", False)
    else:
        isa = ("scalar", "sse2", "avx2", "avx512")[best]
        v, floor = t(f"BM_PropagateBatchSimd<double>/{best}/1000000"), t("BM_StreamBatchFloor")
        floor_nt = t("BM_StreamBatchFloorNT")
        check(f"homogeneous propagate, batch 1e6, double, 1 thread ({isa}, non-temporal stores)", v * ns, 8,
              "ns/state", False,
              (f"; floors in the same run: streaming the batch's bytes (no math) with non-temporal stores "
               f"(BM_StreamBatchFloorNT, the kernel's store kind) {floor_nt * ns:.3g} ns/state, with "
               f"ordinary stores (BM_StreamBatchFloor) {floor * ns:.3g} ns/state")
              if floor and floor_nt else
              f"; floor in the same run: streaming the batch's bytes (BM_StreamBatchFloor, no math) "
              f"{floor * ns:.3g} ns/state" if floor else "")
        v = t(f"BM_PropagateBatchSimd<double>/{best}/4096")
        check(f"  same, cache-resident batch of 4096 ({isa})", v and v * ns, 8, "ns/state", False)
    v = t("BM_LinearMassPropagateBatch")
    check("linear-mass propagate, batch, double, 1 thread (C++, bench burn, 4096 states)", v and v * ns, 80,
          "ns/state", False)
    a, b = t("py.scipy.sici.batch_1e6"), t("py.sici.batch_1e6")
    check("cwpy.sici batch vs scipy.special.sici (same run, CPU time)", a and b and a / b, 1.5, "x", True,
          f" (max rel. err: cwpy {_err(rows, 'py.sici.batch_1e6')}, scipy {_err(rows, 'py.scipy.sici.batch_1e6')})")
    kept, out = t("py.sici.batch_1e6.kept"), t("py.scipy.sici.batch_1e6.out")
    if a and kept:
        check("  same, every cwpy result kept (new pages each call, as scipy's)", a / kept, 1.5, "x", True)
    if out and b:
        check("  same, scipy into preallocated out= (no new pages, as cwpy's reused output)", out / b, 1.5,
              "x", True)
    lines.extend(strategy_ii_targets(t, rows))
    v, vo, vr = t("py.propagate.batch_1e6"), t("py.propagate.batch_1e6.out"), t("py.propagate.batch_1e6.reuse")
    copy, fresh = t("py.floor.copy_1e6"), t("py.floor.fresh_output_1e6")
    fresh2 = t("py.floor.fresh_copy_1e6.2t")
    floors = []
    if fresh2:
        floors.append(f"np.copyto of the same states into a fresh array, 2 threads {1 / fresh2 / 1e6:.3g} M states/s")
    if copy:
        floors.append(f"np.copyto of the same states {1 / copy / 1e6:.3g} M states/s (1 thread)")
    if fresh:
        floors.append(f"allocating + first-touching a fresh output alone {1 / fresh / 1e6:.3g} M states/s (1 thread)")
    why = f"; floors in the same run: {', '.join(floors)}" if floors else ""
    check("Python batch homogeneous propagate, 2 threads, fresh output, every output kept (new pages)",
          v and 1 / v / 1e6, 100, "M states/s", True, why)
    cold = t("py.propagate.batch_1e6.cold")
    if cold:
        lines[-1] += (f"; on new pages as the machine had them (guest memory the host may have reclaimed, "
                      f"docs/performance.md) {1 / cold / 1e6:.3g} M states/s")
    def on_free_cores(cpu_name):
        c = t(cpu_name)
        return (f"; its CPU time summed over the threads is {c * ns:.3g} ns/state, i.e. "
                f"{THREADS_FREE / c / 1e6:.3g} M states/s on {THREADS_FREE} free cores" if c else "")
    lines[-1] += on_free_cores("py.propagate.batch_1e6.cpu")
    check("  same, each output dropped before the next call (its memory reused)", vr and 1 / vr / 1e6, 100,
          "M states/s", True, on_free_cores("py.propagate.batch_1e6.reuse.cpu"))
    check("  same into a caller's array (out=)", vo and 1 / vo / 1e6, 100, "M states/s", True,
          (f"; {vo / copy:.2f}x the time of the np.copyto floor (1 thread)" if vo and copy else "")
          + on_free_cores("py.propagate.batch_1e6.out.cpu"))
    a = t("py.propagate.scalar")
    check("scalar Python call, cwpy.propagate(x0, t, n)", a and a * 1e6, 0.4, "us", False)
    # the numba peers, side by side with their accuracy (CPU time against CPU time)
    for name in ("py.numba.propagate.batch_1e6", "py.numba.propagate.batch_1e6.parallel",
                 "py.numba.linear_mass.batch_1e6"):
        peer = rows.get(name, {}).get("peer")
        a, b = t(name), t(peer) if peer else None
        if not (a and b):
            lines.append(f"- cwpy vs the numba peer {name}: not measured")
            continue
        lines.append(f"- cwpy vs the numba peer: `{peer}` {b * ns:.3g} ns/state ({rows[peer]['extra'].get('clock')}"
                     f", err {_err(rows, peer)}) against `{name}` {a * ns:.3g} ns/state "
                     f"({rows[name]['extra'].get('clock')}, err {_err(rows, name)}): cwpy "
                     f"{'faster' if a >= b else 'slower'} by {max(a / b, b / a):.2f}x")
    return "\n".join(lines)


def targets(rows):
    """The targets of the issues before 14 (kept so their ratios stay visible)."""
    def t(name):
        return rows[name]["t"] if name in rows else None

    lines = []
    check = _checker(lines)
    ns = 1e9
    v = t("BM_Propagate<double>")
    check("homogeneous propagate, double, 1 state (C++)", v and v * ns, 20, "ns/state", False)
    v = t("BM_PropagateBatch<double>")
    check("homogeneous propagate, double, batch 1e6 (C++)", v and v * ns, 20, "ns/state", False)
    v = t("BM_LinearMassPropagate<double>")
    check("linear-mass burn propagate, double (C++)", v and v * ns, 250, "ns/state", False)
    a, b = t("BM_CvodeLinear/12"), t("BM_LinearMassFinal")
    check("closed form vs CVODE at its tightest (rtol 1e-12), same burn", a and b and a / b, 1000, "x",
          True, f" (CVODE err {rows['BM_CvodeLinear/12']['err']:.1e}; closed form "
                f"{rows.get('py.linear_mass.scalar', {}).get('err', float('nan')):.1e})"
          if "BM_CvodeLinear/12" in rows else "")
    a, b = t("py.propagate.scalar"), t("BM_Propagate<double>")
    check("Python scalar call overhead (cwpy.propagate minus the C++ kernel)", a and b and (a - b) * 1e6,
          2, "us", False)
    a, b = t("py.linear_mass.scalar"), t("py.propagate.scalar_t2667")
    check("Python scalar call with one burn / scalar homogeneous call (side by side)",
          a and b and a / b, 3, "x", False)
    v = t("py.propagate.batch_1e6")
    check("Python batch homogeneous propagate", v and 1 / v / 1e6, 20, "M states/s", True)
    v = t("py.linear_mass.batch_1e6")
    check("Python batch linear-mass propagate", v and 1 / v / 1e6, 3, "M states/s", True)
    a, b = t("py.solve_ivp.DOP853.rtol1e-10"), t("py.linear_mass.scalar")
    check("cwpy scalar call vs solve_ivp DOP853 rtol 1e-10, per forced trajectory", a and b and a / b,
          1e4, "x", True)
    b2 = t("py.linear_mass.batch_1e6")
    check("  same, per state inside a cwpy batch (overhead amortized)", a and b2 and a / b2, 1e4, "x",
          True)
    for name, label in (("py.collision_map.grid_975061.threads2", "wall, 2 threads, via cwpy"),
                        ("BM_StrategyIIScan/0/iterations:3/real_time", "wall, all threads, C++"),
                        ("BM_StrategyIIScan/1/iterations:3/real_time", "wall, 1 thread, C++"),
                        ("BM_StrategyIIScanSimd/1/iterations:3/real_time",
                         "wall, 1 thread, C++ SIMD lanes")):
        check(f"Strategy II scan, exact r_max ({label})", t(name), 1.0, "s", False)
    a, b = t("py.numpy.scan_1s.grid"), t("py.collision_map.grid_975061.threads1")
    check("Strategy II: cwpy (1 thread, CPU) vs numpy 1-s sampling (CPU)", a and b and a / b, 20, "x", True)
    return "\n".join(lines)


def _scan_cpu(rows):
    """CPU time (s) of the 1-thread C++ scan: the work that 2 free cores split in half."""
    b = rows.get("BM_StrategyIIScan/1/iterations:3/real_time", {}).get("extra")
    if not b:
        return None
    return b["cpu_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]


def strategy_ii_targets(t, rows):
    """Issue 14, Strategy II: the grid engine against the quadratic-form numpy scan."""
    lines = []
    cpu = _scan_cpu(rows)
    wall_why = (f"; the wall time carries the machine's load: the 1-thread C++ scan's CPU time in this run "
                f"is {cpu:.3g} s, i.e. {cpu / 2:.3g} s on two free cores" if cpu else "")
    wall2 = t("py.collision_map.grid_975061.threads2")  # (issue 14's table)
    quad, cpu1 = t("py.numpy.quadform_1s.grid"), t("py.collision_map.grid_975061.threads1")
    for label, value, goal, unit, higher in (
            ("Strategy II scan, 975061 cases, exact r_max, wall, 2 threads (cwpy)", wall2, 0.15, "s", False),
            ("  same, cwpy (1 thread, CPU) vs the quadratic-form numpy scan (1 thread, CPU)",
             quad and cpu1 and quad / cpu1, 40, "x", True)):
        if value is None:
            lines.append(f"- {label}: not measured")
            continue
        ok = value >= goal if higher else value <= goal
        factor = goal / value if higher else value / goal
        lines.append(f"- {label}: {value:,.4g} {unit} (target {'>=' if higher else '<='} {goal:,.4g})"
                     f" -> {'MET' if ok else f'MISSED by {factor:.2f}x'}"
                     f"{wall_why if unit == 's' and not ok else ''}"
                     f"{_lanes_floor(t, quad) if unit == 'x' and not ok else ''}")
    kept = t("py.collision_map.grid_975061.threads1.kept")
    if quad and kept:
        lines.append(f"-   same, every cwpy map kept (new pages each call): {quad / kept:,.4g} x")
    return lines


def _lanes_floor(t, quad):
    """The floors of a Strategy II miss: the lanes kernel called directly on its benchmark cases,
    without step 3 (the refinement and its certificates), with one refinement per case and no
    certificate (the least a refined maximum costs with this method), and whole; each as a time
    per case and a ratio to the peer."""
    level = next((lv for lv in (3, 2) if t(f"BM_StrategyIICasesFloor/{lv}/0")), None)
    if level is None or not quad:
        return ""
    cases = 975061
    isa = {3: "avx512", 2: "avx2"}[level]
    parts = []
    for mode, what in ((0, "without step 3 (prologue, samples, stores; no refinement)"),
                       (2, "one refinement per case, no certificate, no second interval"),
                       (1, "the whole kernel")):
        per_case = t(f"BM_StrategyIICasesFloor/{level}/{mode}")
        if per_case:
            parts.append(f"{what} {per_case * 1e9:.3g} ns/case = {quad / (per_case * cases):.3g}x the peer")
    return f"; floors in the same run ({isa}, the kernel called directly, one thread): " + ", ".join(parts)


def main(argv):
    cpp_path, py_path = argv[1], argv[2]
    extra = [a.split("=", 1)[1] for a in argv[3:] if a.startswith("--cpp-extra=")]
    meta = dict(a.split("=", 1) for a in argv[3:] if "=" in a and not a.startswith("--"))
    ctx, rows = load(cpp_path, py_path, extra)
    print("# cw benchmark results\n")
    for k, v in meta.items():
        print(f"- {k}: {v}")
    if ctx:
        print(f"- Google Benchmark context: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
              f"load average during the C++ run {ctx.get('load_avg')}, "
              f"library_build_type {ctx.get('library_build_type')}")
    print("\n" + table(rows) + "\n")
    print("Issue 14 targets (its table; a miss names the floor measured in the same run):\n")
    print(issue14_targets(rows))
    print("\nEarlier targets:\n")
    print(targets(rows))
    scan = rows.get("BM_StrategyIIScan/0/iterations:3/real_time")
    if scan:
        print(f"\nStrategy II check: count(r_max <= 610 km) = {scan['extra'].get('count_610'):.0f} "
              "(README/dissertation: 971849)")


if __name__ == "__main__":
    main(sys.argv)
