#!/usr/bin/env python3
"""Behaviour golden files: shipped scenarios run shortened, their metrics and a hash of every
recorded column's values, compared with what an earlier commit recorded.

  python3 tests/golden/behaviour.py record --cli build/test/blaberus         # every case
  python3 tests/golden/behaviour.py record --cli build/test/blaberus gait_tripod
  python3 tests/golden/behaviour.py check  --cli build/test/blaberus tests/data/golden/behaviour/gait_tripod.json

Record under the test preset (the build CI tests), from the repository root. Each case is one
file tests/data/golden/behaviour/<case>.json holding the command it ran, the commit it was
recorded from, every metric leaf and, per CSV column, the number of values and the SHA-256 of
their IEEE-754 bits (values are parsed back from the CSV, which prints doubles in their shortest
round-trip form, so the hash is of the values and not of the file's bytes: a renamed signal
keeps its hash, see RENAMED).

check: numbers within 1e-9 relative (absolute near zero), every other metric leaf equal, every
column's hash equal. Wall-clock metrics (cpu time, real-time factor) are not compared.
"""
import argparse
import csv
import hashlib
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
GOLDEN_DIR = os.path.join(ROOT, "tests", "data", "golden", "behaviour")

NO_RENDER = "render.at=[]"

# Shortened where a full run would take minutes under the sanitizers.
CASES = {
    "gait_tripod": ("scenarios/gait_tripod.yaml", ["gait.duration=6s"]),
    "gait_cruse": ("scenarios/gait_cruse.yaml", ["gait.duration=8s"]),
    "gait_speed_change": ("scenarios/gait_speed_change.yaml", []),
    "air_walking_tripod": ("scenarios/air_walking_tripod.yaml",
                           ["walking.duration=2.4s", "walking.settle=1.2s", NO_RENDER]),
    "air_walking_kinematic": ("scenarios/air_walking_tripod.yaml",
                              ["backend=kinematic", "walking.duration=2.4s", "walking.settle=1.2s", NO_RENDER]),
    "air_walking_cruse": ("scenarios/air_walking_cruse.yaml",
                          ["walking.duration=2.4s", "walking.settle=1.2s", NO_RENDER]),
    "ground_walking_tripod": ("scenarios/ground_walking_tripod.yaml",
                              ["walking.duration=4.8s", "walking.settle=2.4s", NO_RENDER]),
    "ground_walking_cruse": ("scenarios/ground_walking_cruse.yaml",
                             ["walking.duration=2.4s", "walking.settle=1.2s", NO_RENDER]),
    "step_obstacle": ("scenarios/step_obstacle.yaml", ["walking.duration=2.4s", "walking.settle=1.2s", NO_RENDER]),
    "single_leg_air": ("scenarios/single_leg_air.yaml", ["walking.duration=0.6s", "walking.settle=0.3s", NO_RENDER]),
    "ground_walking_spring_damper": ("scenarios/ground_walking_tripod.yaml",
                                     ["walking.duration=1.2s", "walking.settle=0.6s", NO_RENDER,
                                      "dynamics.ground.model=spring_damper", "dynamics.sensors.enabled=true"]),
    "supported_walking": ("scenarios/supported_walking.yaml",
                          ["walking.duration=1.2s", "walking.settle=0.6s", NO_RENDER]),
    "standing": ("scenarios/standing.yaml", ["walking.duration=1s", "walking.settle=0.5s", NO_RENDER]),
    "joint_step": ("scenarios/joint_step.yaml", []),
    "actuator_test_rig": ("scenarios/actuator_test_rig.yaml", ["actuator_test_rig.duration=0.5s"]),
}

# Signals renamed since the golden files were recorded: (pattern on the old name, replacement).
RENAMED = [
    (r"^gait\.(RF|RM|RR|LF|LM|LR)\.", r"leg.\1."),
]

# Metric leaves renamed or restated since the recording, with why: (pattern on the old key,
# replacement, {old value: new value} or None).
METRIC_CHANGES = [
    # Issue 13: standard litres are written L, the standard conditions said in the name.
    (r"^metrics\.json\.air used\.", "metrics.json.air used at standard conditions.", None),
    (r"^metrics\.json\.air per second\.", "metrics.json.air per second at standard conditions.", None),
    (r"^metrics\.json\.air used at standard conditions\.unit$", None, {"std L": "L"}),
    (r"^metrics\.json\.air per second at standard conditions\.unit$", None, {"std L/s": "L/s"}),
]

# Metric leaves a case no longer writes, and why (checked: they must be gone).
AIR_CASES = ["air_walking_tripod", "air_walking_kinematic", "air_walking_cruse", "single_leg_air"]
_BODY_MOTION = [r"^metrics\.json\.forward velocity", r"^metrics\.json\.body bounce", r"^metrics\.json\.(roll|pitch|yaw) range per cycle\.",
                r"^metrics\.json\.min body height\.", r"^metrics\.json\.max \|(roll|pitch)\|\.", r"^metrics\.json\.fell( at)?\."]
_SEED_TEXT = [r"^metrics\.json\.forward velocity\.seed$", r"^metrics\.json\.body bounce / body height\.seed$"]
METRICS_DROPPED = {
    **{case: {"reason": "issue 13: air walking holds the body, so body motion is left out of its metrics (it was zero by construction)",
              "metrics": _BODY_MOTION} for case in AIR_CASES},
    **{case: {"reason": "issue 13: the seed's speed and bounce are simulated ground walking, not shown beside this mode",
              "metrics": _SEED_TEXT} for case in ["supported_walking", "standing"]},
}
# Issue 13: the seed's number beside ground walking names one gait and says it is ground walking.
SEED_TEXT_NOW = {
    "tripod": {"forward velocity": "7.32 (ch. 7.3, tripod on the ground)", "body bounce / body height": "12 (fig. 65, ground; cockroach 10)"},
    "cruse": {"forward velocity": "6.47 (ch. 7.3, Cruse on the ground)", "body bounce / body height": "12 (fig. 65, ground; cockroach 10)"},
}
GROUND_CASES = {"ground_walking_tripod": "tripod", "ground_walking_cruse": "cruse", "step_obstacle": "tripod",
                "ground_walking_spring_damper": "tripod"}

# Columns a case no longer records, and why (checked: they must be gone, not silently kept).
DROPPED = {
    "air_walking_kinematic": {
        "reason": "the kinematic plant has no world: it publishes no body pose, foot contact or air "
                  "(they were constant zeros, and air_used was never set: NaN)",
        "columns": [r"^body\.", r"^leg\.(RF|RM|RR|LF|LM|LR)\.contact$", r"^air_used$"],
    },
}

# Metric leaves that measure the machine, not the robot.
UNCOMPARED = [r"\.real_time\.cpu_s$", r"real-time factor", r"\.real_time\.factor$", r"\.real_time\.real_time_factor$"]

REL_TOL = 1e-9


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_case(cli, scenario, sets, out):
    cmd = [cli, "run", scenario, "--out", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ)
    # As the test preset sets them, so a recording by hand runs like the test.
    env.setdefault("ASAN_OPTIONS", "detect_leaks=1:abort_on_error=0")
    env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1")
    env.setdefault("LSAN_OPTIONS", f"suppressions={ROOT}/tests/lsan.supp:print_suppressions=0")
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout}{r.stderr}")
    return cmd[1:]


def flatten(prefix, value, out):
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(f"{prefix}.{k}" if prefix else k, v, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(f"{prefix}[{i}]", v, out)
    else:
        out[prefix] = value


def collect_metrics(run_dir):
    leaves = {}
    for name in sorted(os.listdir(run_dir)):
        if not name.endswith(".json") or name == "manifest.json":
            continue
        with open(os.path.join(run_dir, name)) as f:
            data = json.load(f)
        if name == "metrics.json" and isinstance(data, list):
            # A list of {name, value, unit, ...} rows: key them by name so order does not matter.
            data = {row.get("name", str(i)): row for i, row in enumerate(data)}
        elif name == "metrics.json" and isinstance(data, dict) and isinstance(data.get("metrics"), list):
            data = {row.get("name", str(i)): row for i, row in enumerate(data["metrics"])}
        flatten(name, data, leaves)
    return {k: v for k, v in leaves.items() if not any(re.search(p, k) for p in UNCOMPARED)}


def column_name(header_cell):
    return re.sub(r" \[[^\]]*\]$", "", header_cell)


def value_bits(cell):
    try:
        return struct.pack("<d", float(cell))
    except ValueError:
        return cell.encode() + b"\0"


def collect_columns(run_dir):
    columns = {}
    for name in sorted(os.listdir(run_dir)):
        if not name.endswith(".csv"):
            continue
        with open(os.path.join(run_dir, name), newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            continue
        header = rows[0]
        for c, cell in enumerate(header):
            col = column_name(cell)
            key = col if name == "signals.csv" else f"{name}:{col}"
            h = hashlib.sha256()
            n = 0
            for row in rows[1:]:
                if c < len(row) and row[c] != "":
                    h.update(value_bits(row[c]))
                    n += 1
            columns[key] = {"values": n, "sha256": h.hexdigest()}
    return columns


def record(cli, names):
    os.makedirs(GOLDEN_DIR, exist_ok=True)
    commit = git_commit()
    for name in names or sorted(CASES):
        scenario, sets = CASES[name]
        out = tempfile.mkdtemp(prefix=f"golden-{name}-")
        shutil.rmtree(out)
        try:
            command = run_case(cli, scenario, sets, out)
            golden = {
                "case": name,
                "recorded_from_commit": commit,
                "preset": "test",
                "command": command[:command.index("--out")] + command[command.index("--out") + 2:],
                "scenario": scenario,
                "sets": sets,
                "metrics": collect_metrics(out),
                "columns": collect_columns(out),
            }
        finally:
            shutil.rmtree(out, ignore_errors=True)
        path = os.path.join(GOLDEN_DIR, f"{name}.json")
        with open(path, "w") as f:
            json.dump(golden, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"recorded {path}: {len(golden['metrics'])} metric leaves, {len(golden['columns'])} columns")


def close(a, b):
    if isinstance(a, bool) or isinstance(b, bool) or not isinstance(a, (int, float)) or not isinstance(b, (int, float)):
        return a == b
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= REL_TOL * max(abs(a), abs(b), 1e-12)


def renamed(old):
    for pattern, repl in RENAMED:
        old = re.sub(pattern, repl, old)
    return old


def changed_metric(key, value):
    for pattern, repl, values in METRIC_CHANGES:
        if re.search(pattern, key):
            if repl is not None:
                key = re.sub(pattern, repl, key)
            if values is not None and isinstance(value, str):
                value = values.get(value, value)
    return key, value


def check(cli, golden_path):
    with open(golden_path) as f:
        golden = json.load(f)
    out = tempfile.mkdtemp(prefix=f"golden-{golden['case']}-")
    shutil.rmtree(out)
    try:
        run_case(cli, golden["scenario"], golden["sets"], out)
        metrics = collect_metrics(out)
        columns = collect_columns(out)
    finally:
        shutil.rmtree(out, ignore_errors=True)
    problems = []
    dropped_metrics = METRICS_DROPPED.get(golden["case"], {}).get("metrics", [])
    for old_key, want in golden["metrics"].items():
        key, want = changed_metric(old_key, want)
        if any(re.search(p, old_key) for p in dropped_metrics):
            if key in metrics:
                problems.append(f"metric {key}: written, though the case drops it ({METRICS_DROPPED[golden['case']]['reason']})")
            continue
        gait = GROUND_CASES.get(golden["case"])
        if gait and any(re.search(p, old_key) for p in _SEED_TEXT):
            want = SEED_TEXT_NOW[gait][old_key[len("metrics.json."):-len(".seed")]]
        if key not in metrics:
            problems.append(f"metric {key}: missing (was {want!r})")
        elif not close(want, metrics[key]):
            problems.append(f"metric {key}: {metrics[key]!r}, recorded {want!r}")
    dropped = DROPPED.get(golden["case"], {}).get("columns", [])
    for old, want in golden["columns"].items():
        new = renamed(old)
        got = columns.get(new)
        if any(re.search(p, old) for p in dropped):
            if got is not None:
                problems.append(f"column {new}: recorded, though the case drops it ({DROPPED[golden['case']]['reason']})")
            continue
        if got is None:
            problems.append(f"column {new}" + (f" (was {old})" if new != old else "") + ": missing")
        elif got != want:
            problems.append(f"column {new}: {got['values']} values, sha256 {got['sha256'][:12]}; recorded "
                            f"{want['values']} values, sha256 {want['sha256'][:12]}")
    added = sorted(set(columns) - {renamed(k) for k in golden["columns"]})
    print(f"{golden['case']}: {len(golden['metrics'])} metric leaves and {len(golden['columns'])} columns "
          f"against commit {golden['recorded_from_commit'][:12]}; {len(added)} new columns")
    if problems:
        print(f"{len(problems)} difference(s):")
        for p in problems[:60]:
            print("  " + p)
        return 1
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["record", "check"])
    p.add_argument("--cli", required=True, help="the blaberus binary (build/test/blaberus)")
    p.add_argument("items", nargs="*", help="record: case names (default all); check: golden files")
    a = p.parse_intermixed_args()
    cli = os.path.abspath(a.cli)
    if a.mode == "record":
        unknown = [n for n in a.items if n not in CASES]
        if unknown:
            sys.exit(f"unknown case(s): {', '.join(unknown)}; known: {', '.join(sorted(CASES))}")
        record(cli, a.items)
        return 0
    if not a.items:
        sys.exit("check: name the golden files to check")
    return max(check(cli, g) for g in a.items)


if __name__ == "__main__":
    sys.exit(main())
