#!/usr/bin/env python3
"""Convergence of a walking scenario's metrics with the physics step, over ensembles.

A walking run is sensitive to its initial conditions: a change of the joint damping by 0.025 %
moved the 12 s ground walking speed by 13 % at the 0.25 ms step (contacts, valve deadbands and
muscle buckling switch on thresholds), so one run per step size measures that sensitivity, not
the step's error. Each step size here is an ensemble of runs that differ only by such a change
(dynamics.joint_damping times 1 + k 1e-4, k = 0 .. members - 1; physically nothing), and the
step's error is the difference of the ensemble means, given with its standard error.

A step passes when every metric's difference of means is within the band (band times the
reference mean) where the ensemble resolves it (2 SE <= band), and within the band plus 2 SE
where it does not: not distinguishable from the band at the ensemble's resolution. The table says
which metrics are which; more members or a longer duration resolve more.

  engine/tools/step_convergence.py --cli build/release/blaberus [--scenario S] [--duration 12s]
      [--members 8] [--step 1ms@1kHz ...] [--reference 0.25ms@1kHz] [--band 2] [--jobs 2]
      [--set key=value ...] [--table out.md] [--json out.json] [--keep DIR] [--check]

A step is "STEP@RATE" (the physics step and the gait's control rate) or "default" (the
scenario's own). Exit 0, or 1 with --check when a step fails the band, 2 on bad arguments or
when a run fails.
"""
import argparse
import concurrent.futures
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

# (name in the table, unit, how to read it from metrics.json)
METRICS = [
    ("speed", "in/s", lambda m: value(m, "forward velocity")),
    ("bounce p-p", "in", lambda m: value(m, "body bounce peak-to-peak")),
    ("roll range", "deg", lambda m: value(m, "roll range per cycle")),
    ("pitch range", "deg", lambda m: value(m, "pitch range per cycle")),
    ("mean joint error", "deg", lambda m: mean_of(m, lambda k: k.endswith(" mean |error|"))),
    ("mean foot error", "in", lambda m: mean_of(m, lambda k: k.endswith(" mean foot position error"))),
    ("air", "std L/s", lambda m: value(m, "air per second at standard conditions")),
]


def value(m, key):
    v = m.get(key, {}).get("value")
    return v if isinstance(v, (int, float)) and math.isfinite(v) else None


def mean_of(m, pick):
    vs = [value(m, k) for k in m if pick(k)]
    vs = [v for v in vs if v is not None]
    return statistics.fmean(vs) if vs else None


def parse_step(text):
    if text == "default":
        return None
    step, sep, rate = text.partition("@")
    if not sep or not step or not rate:
        raise argparse.ArgumentTypeError(f"'{text}': expected STEP@RATE (for example 1ms@1kHz) or 'default'")
    return step, rate


def run(cli, root, scenario, out, sets):
    args = [cli, "run", scenario, "--quiet", "--out", out, "--set", "render=null", "--set", "output.html_report=false"]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, cwd=root, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} exited {r.returncode}:\n{r.stderr.strip()[-2000:]}")
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def damping_of(run_dir):
    with open(os.path.join(run_dir, "manifest.json")) as f:
        text = json.load(f)["scenario"]["dynamics"]["joint_damping"]
    return float(text.split()[0])  # "0.4 kg*m^2/s/rad"


def ensemble(cli, root, scenario, work, label, step, members, sets, jobs):
    base = list(sets)
    if step is not None:
        base += [f"dynamics.physics_step={step[0]}", f"gait.control_rate={step[1]}"]
    first = os.path.join(work, f"{label}_0")
    rows = [run(cli, root, scenario, first, base)]
    c = damping_of(first)
    def perturbed(k):
        damping = c * (1 + k * 1e-4) if c > 0 else k * 1e-5
        return f"dynamics.joint_damping={damping!r} N*m*s/rad"
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run, cli, root, scenario, os.path.join(work, f"{label}_{k}"), base + [perturbed(k)]) for k in range(1, members)]
        rows += [f.result() for f in futures]
    out = {}
    for name, _, read in METRICS:
        vs = [read(m) for m in rows]
        if any(v is None for v in vs):
            continue
        se = statistics.stdev(vs) / math.sqrt(len(vs)) if len(vs) > 1 else 0.0
        out[name] = {"mean": statistics.fmean(vs), "se": se, "values": vs}
    rates = [value(m, "real-time factor") for m in rows]
    out["_real_time_factor"] = statistics.median([r for r in rates if r is not None]) if any(r is not None for r in rates) else None
    return out


def compare(ref, e, band):
    rows, ok = [], True
    for name, unit, _ in METRICS:
        if name not in ref or name not in e:
            continue
        r, x = ref[name], e[name]
        scale = abs(r["mean"]) or 1.0
        diff = (x["mean"] - r["mean"]) / scale
        se = math.hypot(x["se"], r["se"]) / scale
        resolved = 2 * se <= band
        passed = abs(diff) <= band if resolved else abs(diff) <= band + 2 * se
        ok &= passed
        rows.append({"metric": name, "unit": unit, "reference": r["mean"], "mean": x["mean"], "diff": diff, "se": se,
                     "passes": passed, "resolved": resolved})
    return rows, ok


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cli", required=True)
    p.add_argument("--scenario", default="scenarios/ground_walking_tripod.yaml")
    p.add_argument("--duration", default="12s")
    p.add_argument("--members", type=int, default=8)
    p.add_argument("--step", type=parse_step, action="append", help="a step to test (repeatable); default: the scenario's own")
    p.add_argument("--reference", type=parse_step, default=("0.25ms", "1kHz"))
    p.add_argument("--band", type=float, default=2.0, help="percent")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", dest="sets", action="append", default=[])
    p.add_argument("--table")
    p.add_argument("--json")
    p.add_argument("--keep")
    p.add_argument("--check", action="store_true", help="exit 1 when a step fails the band")
    a = p.parse_args()
    if a.members < 2:
        p.error("--members must be at least 2")
    steps = a.step or [None]
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    scratch = None if a.keep else tempfile.TemporaryDirectory(prefix="step_convergence_")
    work = a.keep or scratch.name
    os.makedirs(work, exist_ok=True)
    sets = a.sets + [f"walking.duration={a.duration}"]
    try:
        ref = ensemble(a.cli, root, a.scenario, work, "reference", a.reference, a.members, sets, a.jobs)
        results, all_ok = [], True
        for i, step in enumerate(steps):
            e = ensemble(a.cli, root, a.scenario, work, f"step{i}", step, a.members, sets, a.jobs)
            rows, ok = compare(ref, e, a.band / 100)
            all_ok &= ok
            results.append({"step": "default" if step is None else f"{step[0]} @ {step[1]}", "rows": rows, "passes": ok,
                            "real_time_factor": e["_real_time_factor"]})
    except RuntimeError as err:
        print(f"step_convergence: a run failed: {err}", file=sys.stderr)
        return 2
    ref_label = f"{a.reference[0]} @ {a.reference[1]}"
    lines = [f"{a.scenario}, {a.duration}, {a.members} runs per step; reference {ref_label} "
             f"(real-time factor {ref['_real_time_factor']:.2f}); band {a.band:g} %", ""]
    lines.append("| step | metric | reference | this step | difference | resolved to the band | passes |")
    lines.append("| --- | --- | --- | --- | --- | --- | --- |")
    for res in results:
        for r in res["rows"]:
            lines.append(f"| {res['step']} | {r['metric']} [{r['unit']}] | {r['reference']:.4g} | {r['mean']:.4g} | "
                         f"{100 * r['diff']:+.1f} ± {100 * r['se']:.1f} % | {'yes' if r['resolved'] else 'no'} | "
                         f"{'yes' if r['passes'] else 'NO'} |")
    lines.append("")
    for res in results:
        rtf = res["real_time_factor"]
        lines.append(f"- {res['step']}: {'passes' if res['passes'] else 'FAILS'} the band; real-time factor {rtf:.2f}" if rtf else
                     f"- {res['step']}: {'passes' if res['passes'] else 'FAILS'} the band")
    text = "\n".join(lines) + "\n"
    if a.table:
        with open(a.table, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"scenario": a.scenario, "duration": a.duration, "members": a.members, "reference": ref_label,
                       "band_percent": a.band, "steps": results}, f, indent=1)
    return 1 if a.check and not all_ok else 0


if __name__ == "__main__":
    sys.exit(main())
