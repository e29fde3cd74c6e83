#!/usr/bin/env python3
"""Runs every command of the README's Examples block as written, in a temporary copy of the
scenarios, meshes and hardware data (so `ik train` and the runs change nothing in the checkout), with the
binary under test in place of ./build/release/blaberus and `--no-install` added to `ik train`;
checks exit codes and outputs. Then checks every form in the Commands table against the
command's --help: each option the table shows is one the command takes.

  readme_examples.py BLABERUS_BINARY SOURCE_ROOT
"""
import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

exe, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
readme = open(os.path.join(root, "README.md")).read()
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg, file=sys.stderr)


def tree_digest(path):
    h = hashlib.sha256()
    for d, dirs, files in sorted(os.walk(path)):
        dirs.sort()
        for f in sorted(files):
            p = os.path.join(d, f)
            h.update(os.path.relpath(p, path).encode())
            with open(p, "rb") as fh:
                h.update(fh.read())
    return h.hexdigest()


# --- the Examples block ---------------------------------------------------------------------
m = re.search(r"\nExamples:\n\n```sh\n(.*?)\n```", readme, re.S)
if not m:
    sys.exit("FAIL: the README has no 'Examples:' block")
commands, pending = [], ""
for line in m.group(1).splitlines():
    line = pending + line
    if line.rstrip().endswith("\\"):
        pending = line.rstrip()[:-1] + " "
        continue
    pending = ""
    code = line.split(" #")[0].strip()  # a comment starts at ' #' (no '#' inside these commands)
    if code:
        commands.append(code)
if len(commands) < 10:
    fail(f"only {len(commands)} commands found in the Examples block")

before = {d: tree_digest(os.path.join(root, d)) for d in ("scenarios", "meshes", "hardware")}
work = tempfile.mkdtemp(prefix="readme-examples-")
try:
    for d in ("scenarios", "meshes", "hardware"):
        shutil.copytree(os.path.join(root, d), os.path.join(work, d))
    os.makedirs(os.path.join(work, "build", "release"))
    os.symlink(exe, os.path.join(work, "build", "release", "blaberus"))
    for cmd in commands:
        argv = shlex.split(cmd)
        # `mpirun ... ./build/release/blaberus ...` runs blaberus under MPI: the same checks.
        if argv[0] == "mpirun" and "./build/release/blaberus" in argv:
            launcher, argv = argv[: argv.index("./build/release/blaberus")], argv[argv.index("./build/release/blaberus") :]
            if os.geteuid() == 0 and "--allow-run-as-root" not in launcher:
                launcher.insert(1, "--allow-run-as-root")
            if "--oversubscribe" not in launcher:  # a machine with fewer cores than ranks
                launcher.insert(1, "--oversubscribe")
        else:
            launcher = []
        if argv[0] != "./build/release/blaberus":
            fail(f"an example that is not a blaberus command: {cmd}")
            continue
        if argv[1:3] == ["ik", "train"]:
            argv.append("--no-install")
        if "--out" in argv and os.path.isabs(argv[argv.index("--out") + 1]):
            # An absolute --out (/tmp/rear) goes into the scratch folder: a second run must not
            # find the first one's folder there.
            i = argv.index("--out") + 1
            argv[i] = os.path.join(work, "out", os.path.basename(argv[i].rstrip("/")))
        redirect = None
        if ">" in argv:
            i = argv.index(">")
            redirect, argv = argv[i + 1], argv[:i]
        runs_before = set(os.listdir(os.path.join(work, "output"))) if os.path.isdir(os.path.join(work, "output")) else set()
        glob_free = []
        for a in argv:  # the shell would expand scenarios/*.yaml
            if "*" in a and "/" in a and a.endswith(".yaml"):
                import glob
                glob_free += sorted(glob.glob(os.path.join(work, a)))
            else:
                glob_free.append(a)
        env = dict(os.environ)
        if launcher:  # OpenMPI's unloaded plugins leak where LSan cannot name them: see study_shards_mpi.sh
            env["ASAN_OPTIONS"] = env.get("ASAN_OPTIONS", "") + ":detect_leaks=0"
        r = subprocess.run(launcher + glob_free, cwd=work, capture_output=True, text=True, env=env)
        if r.returncode != 0:
            fail(f"exit {r.returncode}: {cmd}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
            continue
        if redirect:
            with open(os.path.join(work, redirect), "w") as f:
                f.write(r.stdout)
        # What each kind of command must have produced.
        if argv[1] == "run" or argv[1:3] in (["ik", "train"], ["study", "run"]):
            out = argv[argv.index("--out") + 1] if "--out" in argv else None
            if out is None:
                new = set(os.listdir(os.path.join(work, "output"))) - runs_before
                if len(new) != 1:
                    fail(f"expected one new run folder under output/, got {sorted(new)}: {cmd}")
                    continue
                out = os.path.join(work, "output", new.pop())
            manifest = json.load(open(os.path.join(out, "manifest.json")))
            if manifest.get("status") != "complete":
                fail(f"manifest status {manifest.get('status')!r}: {cmd}")
            if not os.path.exists(os.path.join(out, "report.md")):
                fail(f"no report.md: {cmd}")
        elif "--json" in argv:
            try:
                json.loads(r.stdout)
            except ValueError:
                fail(f"--json output is not JSON: {cmd}\n{r.stdout[:400]}")
        elif argv[1] == "schema":
            json.load(open(os.path.join(work, redirect)))
        elif argv[1] == "validate":
            if "error" in r.stderr:
                fail(f"validate printed errors: {r.stderr[:400]}")
        elif argv[1] == "fk" and "foot" not in r.stdout:
            fail(f"fk printed no foot position: {cmd}\n{r.stdout[:400]}")
        print(f"ok: {cmd}")
    # ik train --no-install must not have rewritten the copy's weights either.
    for f in ("robot5_front.json",):
        a, b = os.path.join(root, "scenarios", "ik", f), os.path.join(work, "scenarios", "ik", f)
        if open(a, "rb").read() != open(b, "rb").read():
            fail(f"ik train --no-install changed scenarios/ik/{f}")
finally:
    shutil.rmtree(work, ignore_errors=True)
after = {d: tree_digest(os.path.join(root, d)) for d in ("scenarios", "meshes", "hardware")}
if after != before:
    fail("the checkout's scenarios/ or meshes/ changed")

# --- the Commands table: every form's options are in the command's --help ----------------------
table = re.search(r"\n## Commands\n(.*?)\nExamples:", readme, re.S).group(1).replace("\\|", "\x00")
forms = 0
for row in re.findall(r"^\| `(blaberus [^|]*?)` (?:/ `(blaberus [^|]*?)` )?\|", table, re.M):
    for form in filter(None, row):
        form = form.replace("\x00", "|")
        words = form.split()[1:]
        sub = [w for w in words[:2] if re.fullmatch(r"[a-z]+", w)]
        if len(sub) == 2 and sub[1] not in ("solve", "train", "generate", "urdf", "gltf", "fit", "run", "merge", "keygen", "record", "plan", "check",
                                            "monitor", "valves", "calibrate"):
            sub = sub[:1]
        # `hw calibrate angles` / `hw calibrate pressures`: the options are the third level's.
        if sub == ["hw", "calibrate"] and len(words) > 2:
            sub.append(words[2])
        h = subprocess.run([exe, *sub, "--help"], capture_output=True, text=True)
        if h.returncode != 0:
            fail(f"'blaberus {' '.join(sub)} --help' exits {h.returncode}")
            continue
        for opt in sorted(set(re.findall(r"(?<![\w-])(--[a-z][a-z-]*|-o)\b", form))):
            if not re.search(r"(^|[\s,])" + re.escape(opt) + r"\b", h.stdout):
                fail(f"the Commands table shows '{opt}' for 'blaberus {' '.join(sub)}', which its --help does not list")
        forms += 1
if forms < 12:
    fail(f"only {forms} command forms found in the Commands table")
print(f"{len(commands)} examples run, {forms} command forms checked against --help")
sys.exit(1 if failures else 0)
