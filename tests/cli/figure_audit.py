#!/usr/bin/env python3
"""Every figure the shipped scenarios draw (shortened runs of each, and `blaberus plot`), checked
from the layout the plotting library reports (BLABERUS_FIGURE_AUDIT, one JSON line per figure):
every axis labelled with its unit in brackets (named rows, like a footfall diagram's legs, need
none), one unit per axis, no legend inside a plot area or over another panel's, tick labels at
least 8 pt at the default size, at least three labelled ticks on a numbered y axis.

  figure_audit.py BLABERUS_BINARY SOURCE_ROOT [--sheet FILE]

With --sheet, `blaberus sheet` puts every figure drawn on one contact sheet (the README's).
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

exe, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
sheet = os.path.abspath(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[3] == "--sheet" else None
WALK = ["walking.duration=1.2s", "walking.settle=0.6s", "render.at=[]"]
WS = ["workspace.samples_per_joint=5"]
TRAIN = ["ik_train.max_iterations=10", "ik_train.restarts=1", "ik_train.box.spacing=1in"]
# Shortened so the whole audit stays quick under the sanitizers; every shipped scenario is listed.
SETS = {
    "actuator_test_rig": ["actuator_test_rig.duration=0.5s"],
    "air_walking_cruse": WALK, "air_walking_tripod": WALK, "ground_walking_cruse": WALK,
    "ground_walking_tripod": WALK, "single_leg_air": WALK, "standing": WALK, "step_obstacle": WALK, "stance_ground_walking_tripod": WALK,
    # With the animal comparison (seed 9.5) on, so its figures are audited too.
    "supported_walking": WALK + ["output.animal_comparison={}"], "seed_air_walking_cruse": WALK, "seed_air_walking_tripod": WALK,
    "seed_ground_walking_cruse": WALK, "seed_ground_walking_tripod": WALK,
    "tensioning_reflex": ["walking.duration=1.2s", "tensioning_reflex.collapse_scales=[1]", "tensioning_reflex.members=1", "render.at=[]"],
    "seed_tensioning_reflex": ["walking.duration=1.2s", "tensioning_reflex.collapse_scales=[1]", "tensioning_reflex.members=1", "render.at=[]"],
    "gait_cruse": ["gait.duration=3s"], "gait_speed_change": [], "gait_tripod": ["gait.duration=2.4s"],
    "ik_reachable_grids": ["ik_grid.boxes.front.spacing=2in", "ik_grid.boxes.middle.spacing=2in",
                           "ik_grid.boxes.rear.spacing=2in"],
    "ik_train_front": TRAIN, "ik_train_middle": TRAIN, "ik_train_rear": TRAIN,
    "ik_validation": ["ik_validation.samples=48"],
    "joint_step": [], "muscle_force_map": [], "pressure_step": [],
    "forward_swing_pose": ["render.at=[]"],  # draws no plotted figure; run so a broken task shows
    "render_workspace_front": WS + ["render.at=[]"], "workspace_front": WS, "workspace_middle": WS,
    "workspace_rear": WS, "workspace_right_legs": WS,
}
# Runs only against a board (blaberus-board in cli.hardware_hil, whose runs draw the same walking
# figures as air_walking_tripod's, audited above).
NEEDS_BOARD = {"hardware_air_walking"}
shipped = sorted(os.path.splitext(os.path.basename(f))[0] for f in glob.glob(os.path.join(root, "scenarios", "*.yaml")))
shipped = [s for s in shipped if s not in NEEDS_BOARD]
problems = [f"scenario {s} is shipped but not in the audit's list" for s in shipped if s not in SETS]
problems += [f"scenario {s} is in the audit's list but not shipped" for s in SETS if s not in shipped]

work = tempfile.mkdtemp(prefix="figure-audit-")
audit = os.path.join(work, "audit.jsonl")
env = dict(os.environ, BLABERUS_FIGURE_AUDIT=audit)
try:
    for name in shipped:
        if name not in SETS:
            continue
        cmd = [exe, "run", os.path.join("scenarios", name + ".yaml"), "--out", os.path.join(work, name), "--quiet"]
        for s in SETS[name]:
            cmd += ["--set", s]
        r = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
        if r.returncode != 0:
            problems.append(f"{' '.join(cmd)} exited {r.returncode}: {r.stderr[-1500:]}")
    r = subprocess.run([exe, "plot", os.path.join(work, "gait_tripod"), "--signal", "joint.RF.*.q", "--signal", "leg.RF.foot.*",
                        "-o", os.path.join(work, "plot_mixed")], cwd=root, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        problems.append(f"plot exited {r.returncode}: {r.stderr}")
    figures = [json.loads(l) for l in open(audit)] if os.path.exists(audit) else []
    if sheet:
        pngs = [f["stem"] + ".png" for f in figures if os.path.exists(f["stem"] + ".png")]
        r = subprocess.run([exe, "sheet", *pngs, "-o", sheet, "--columns", "6", "--cell-width", "260",
                            "--cell-height", "195", "--relative-to", work],
                           capture_output=True, text=True)
        if r.returncode != 0:
            problems.append(f"sheet exited {r.returncode}: {r.stderr[-800:]}")
finally:
    shutil.rmtree(work, ignore_errors=True)

UNIT = re.compile(r"\[([^\]]+)\]")


def overlap(a, b):
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


for fig in figures:
    where = os.path.relpath(fig["stem"], work) if fig["stem"].startswith(work) else fig["stem"]
    if fig["tick_label_pt"] < 8:
        problems.append(f"{where}: tick labels {fig['tick_label_pt']:.1f} pt, below 8 pt")
    boxes = [p["plot_mm"] for p in fig["panels"]]
    for i, p in enumerate(fig["panels"]):
        tag = f"{where} panel {i + 1}" if len(fig["panels"]) > 1 else where
        for axis in ("xlabel", "ylabel"):
            label = p[axis]
            if axis == "xlabel" and not p["x_numbers"]:
                continue
            if axis == "ylabel" and p["named_yticks"]:
                continue
            units = UNIT.findall(label)
            if not units:
                problems.append(f"{tag}: {axis} '{label}' has no unit in brackets")
            elif len(units) > 1 or "," in units[0]:
                problems.append(f"{tag}: {axis} '{label}' has more than one unit")
        if not p["named_yticks"] and p["yticks"] < 3:
            problems.append(f"{tag}: only {p['yticks']} labelled y ticks")
        lg = p["legend"]
        if lg is not None:
            if lg["place"] != "outside":
                problems.append(f"{tag}: legend inside the plot area")
            elif any(overlap(lg["box_mm"], b) for b in boxes):
                problems.append(f"{tag}: legend over a plot area")
print(f"{len(figures)} figures from {len(shipped)} shipped scenarios and plot audited; {len(problems)} problem(s)")
if len(figures) < 40:
    problems.append(f"only {len(figures)} figures were drawn; expected every shipped scenario's")
for p in problems:
    print("FAIL: " + p, file=sys.stderr)
sys.exit(1 if problems else 0)
