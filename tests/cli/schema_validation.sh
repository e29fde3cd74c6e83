#!/usr/bin/env bash
# `blaberus schema` and `blaberus schema --robot` against the shipped files, with Debian's
# python3-jsonschema (Draft 2020-12) and python3-yaml:
#   - both schemas are valid Draft 2020-12 schemas;
#   - every scenarios/*.yaml (as written, yaml.safe_load) is valid against the scenario schema
#     exactly as `blaberus schema` publishes it (a file that `extends` another is an overlay: the
#     schema itself lets it leave out the keys its base supplies);
#   - every scenarios/robots/*.yaml is valid against the robot schema, likewise;
#   - the `blaberus resolve --json` output of every scenario is valid against the scenario schema
#     (PyYAML reads 1e-6 without a dot as a string, so the raw check alone would miss numbers);
#   - deliberately wrong documents (unknown keys, a wrong unit, a bad enum value) are REJECTED,
#     so this test can fail.
# Usage: schema_validation.sh BLABERUS_EXE REPO_ROOT
set -eu
exe=$1
root=$2
py=/usr/bin/python3

if ! "$py" -c 'import jsonschema, yaml' 2>/dev/null; then
  echo "FAIL: $py cannot import jsonschema and yaml (apt-get install python3-jsonschema python3-yaml)" >&2
  exit 1
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$exe" schema >"$tmp/s.json" || { echo "FAIL: blaberus schema exited $?" >&2; exit 1; }
"$exe" schema --robot >"$tmp/r.json" || { echo "FAIL: blaberus schema --robot exited $?" >&2; exit 1; }

shopt -s nullglob
scenarios=("$root"/scenarios/*.yaml)
robots=("$root"/scenarios/robots/*.yaml)
[ ${#scenarios[@]} -gt 0 ] || { echo "FAIL: no scenarios in $root/scenarios" >&2; exit 1; }
[ ${#robots[@]} -gt 0 ] || { echo "FAIL: no robot files in $root/scenarios/robots" >&2; exit 1; }

mkdir -p "$tmp/resolved"
for f in "${scenarios[@]}"; do
  out="$tmp/resolved/$(basename "$f" .yaml).json"
  if ! (cd "$root" && "$exe" resolve "$f" --json) >"$out" 2>"$tmp/err"; then
    echo "FAIL: blaberus resolve $f --json failed:" >&2
    cat "$tmp/err" >&2
    exit 1
  fi
done
# Each robot file, resolved through a minimal scenario that names it.
for f in "${robots[@]}"; do
  name=$(basename "$f" .yaml)
  printf 'schema_version: 1\ntask: workspace\nrobot: %s\n' "$f" >"$tmp/uses-$name.yaml"
  if ! "$exe" resolve "$tmp/uses-$name.yaml" --json >"$tmp/resolved/robot-$name.json" 2>"$tmp/err"; then
    echo "FAIL: blaberus resolve of a scenario using $f failed:" >&2
    cat "$tmp/err" >&2
    exit 1
  fi
done

"$py" - "$tmp/s.json" "$tmp/r.json" "$tmp/resolved" "${#scenarios[@]}" "${scenarios[@]}" "${robots[@]}" <<'EOF'
import copy, json, os, sys
import yaml
from jsonschema import Draft202012Validator

s_path, r_path, resolved_dir, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
scenarios, robots = sys.argv[5:5 + n], sys.argv[5 + n:]
failures = []

def load_schema(path):
    with open(path) as f:
        schema = json.load(f)
    try:
        Draft202012Validator.check_schema(schema)
    except Exception as e:
        failures.append(f"{path}: not a valid Draft 2020-12 schema: {e}")
    return schema

scenario_schema = load_schema(s_path)
robot_schema = load_schema(r_path)
if failures:
    print("\n".join("FAIL: " + f for f in failures), file=sys.stderr)
    sys.exit(1)

def errors(schema, doc):
    v = Draft202012Validator(schema)
    return sorted(v.iter_errors(doc), key=lambda e: list(e.absolute_path))

def describe(e):
    path = "/".join(str(p) for p in e.absolute_path) or "(top level)"
    return f"  at {path}: {e.message[:300]}"

checked = 0
def check(label, schema, doc):
    global checked
    checked += 1
    errs = errors(schema, doc)
    if errs:
        failures.append(f"{label} is not valid against the schema:\n" + "\n".join(describe(e) for e in errs[:10]))

def check_raw(f, schema):
    with open(f) as fh:
        doc = yaml.safe_load(fh)
    check(f + " (raw)", schema, doc)

def resolved(name):
    with open(os.path.join(resolved_dir, name + ".json")) as fh:
        return json.load(fh)

for f in scenarios:
    check_raw(f, scenario_schema)
    check(f"blaberus resolve {os.path.basename(f)} --json", scenario_schema, resolved(os.path.basename(f)[:-len(".yaml")]))

for f in robots:
    check_raw(f, robot_schema)
    # The robot file resolved (extends merged, params evaluated) inside a minimal scenario.
    doc = resolved("robot-" + os.path.basename(f)[:-len(".yaml")])
    check(f"blaberus resolve of a scenario using {os.path.basename(f)}", scenario_schema, doc)
    check(f"{os.path.basename(f)} as resolved", robot_schema, doc.get("robot"))

# Negative controls: each must be rejected, or the schema checks nothing.
good = resolved(os.path.basename(scenarios[0])[:-len(".yaml")])
good_robot = resolved("robot-" + os.path.basename(robots[0])[:-len(".yaml")])["robot"]
for label, schema, doc in [("the resolved scenario", scenario_schema, good), ("the resolved robot", robot_schema, good_robot)]:
    if errors(schema, doc):
        failures.append(f"{label} used for the negative controls is itself invalid")

def mutated(doc, fn):
    d = copy.deepcopy(doc)
    fn(d)
    return d

bad_docs = [
    ("unknown top-level key 'backnd'", scenario_schema, mutated(good, lambda d: d.__setitem__("backnd", "kinematic"))),
    ("unknown key workspace.samples_per_jiont", scenario_schema,
     mutated(good, lambda d: d["workspace"].__setitem__("samples_per_jiont", 5))),
    ("unknown key robot.legs.front.femurr", scenario_schema,
     mutated(good, lambda d: d["robot"]["legs"]["front"].__setitem__("femurr", "5 in"))),
    ("a length where an angle is required", scenario_schema,
     mutated(good, lambda d: d["robot"]["legs"]["front"].__setitem__("coxa_inclination", "30 in"))),
    ("unknown backend 'kinematik'", scenario_schema, mutated(good, lambda d: d.__setitem__("backend", "kinematik"))),
    ("text where a whole number is required", scenario_schema,
     mutated(good, lambda d: d["workspace"].__setitem__("samples_per_joint", "many"))),
    ("missing required key 'task'", scenario_schema, mutated(good, lambda d: d.pop("task"))),
    ("an overlay (extends) with an unknown key", scenario_schema,
     {"extends": "base.yaml", "workspace": {"samples_per_jiont": 5}}),
    ("unknown key in a robot file", robot_schema, mutated(good_robot, lambda d: d.__setitem__("nmae", "x"))),
    ("a robot file missing 'legs'", robot_schema, mutated(good_robot, lambda d: d.pop("legs"))),
]
for label, schema, doc in bad_docs:
    checked += 1
    if not errors(schema, doc):
        failures.append(f"the schema ACCEPTS a wrong document ({label}); it must reject it")

if failures:
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    print(f"{len(failures)} of {checked} schema check(s) failed", file=sys.stderr)
    sys.exit(1)
print(f"ok: {checked} schema checks ({len(scenarios)} scenario(s) raw and resolved, {len(robots)} robot file(s), "
      f"{len(bad_docs)} wrong documents rejected)")
EOF
