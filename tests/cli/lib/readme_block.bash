# Running a README block as a new user would: the first ```sh block under a "### <heading>" line,
# in a scratch copy of the shipped data with the binary under test as ./build/release/blaberus.
# Needs $root and $exe (preamble.bash).

# Prints the block under `### $1` (nothing when the README has none).
readme_block() {
  python3 - "$root/README.md" "$1" <<'PY'
import re, sys
text, heading = open(sys.argv[1]).read(), sys.argv[2]
m = re.search(r"\n### " + re.escape(heading) + r"\n.*?```sh\n(.*?)\n```", text, re.S)
print(m.group(1) if m else "")
PY
}

# A scratch working copy in $1: scenarios, meshes and hardware copied, output/ made, the binary linked.
readme_workspace() {
  mkdir -p "$1/build/release" "$1/output"
  cp -r "$root/scenarios" "$root/meshes" "$root/hardware" "$1/"
  ln -s "$exe" "$1/build/release/blaberus"
}

# Runs block $1 as written in a fresh workspace $2 that also sees engine/web (the node tools the
# README's blocks call); its output in $2/block.out. Returns the block's exit status.
readme_run_block_with_web() {
  readme_workspace "$2"
  mkdir -p "$2/engine"
  ln -s "$root/engine/web" "$2/engine/web"
  (cd "$2" && printf '%s\n' "$1" >block.sh && bash -e block.sh >block.out 2>&1)
}
