#!/usr/bin/env bash
# tests/cli/lib/slurm_local.sh itself: a private one-node Slurm starts, runs a 4-task array job
# (each task writes its SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT), and stops again.
# Exit 77 (skip) if Slurm cannot start here, but 1 under CI=true, where it must work.
# Arguments, if any (the test runner's binary and root), are not needed.
set -euo pipefail
source "$(dirname "$0")/lib/slurm_local.sh"
tmp="$(mktemp -d)"
trap 'slurm_local_stop; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

if ! slurm_local_start; then
  [ "${CI:-}" = true ] && fail "Slurm did not start under CI: $SLURM_LOCAL_ERROR"
  echo "SKIP: $SLURM_LOCAL_ERROR"
  exit 77
fi

# Each task writes "ID COUNT" and its start and end times; the sleep makes tasks overlap if the
# node runs several at once (cons_tres with CR_Core).
mkdir "$tmp/out"
cat >"$tmp/task.sh" <<'EOF'
#!/bin/sh
start=$(date +%s.%N)
sleep 1
echo "$SLURM_ARRAY_TASK_ID $SLURM_ARRAY_TASK_COUNT" >"$OUT/task_$SLURM_ARRAY_TASK_ID"
echo "$start $(date +%s.%N)" >"$OUT/time_$SLURM_ARRAY_TASK_ID"
EOF
t0=$(date +%s.%N)
id="$(OUT="$tmp/out" sbatch --parsable --array=0-3 --chdir="$tmp" --output="$tmp/slurm-%A_%a.out" "$tmp/task.sh")" ||
  fail "sbatch refused the array job"
slurm_local_wait_job "$id" 120 || fail "array job $id did not finish in 120 s"
t1=$(date +%s.%N)

for i in 0 1 2 3; do
  f="$tmp/out/task_$i"
  [ -f "$f" ] || fail "task $i wrote no file; its output: $(cat "$tmp"/slurm-*_"$i".out 2>/dev/null)"
  [ "$(cat "$f")" = "$i 4" ] || fail "task $i wrote '$(cat "$f")', expected '$i 4'"
done
n="$(find "$tmp/out" -name 'task_*' | wc -l)"
[ "$n" -eq 4 ] || fail "expected 4 task files, found $n"

# Most tasks running at the same moment, from their start and end times (informational: a
# 1-CPU machine runs them one by one).
most="$(cat "$tmp"/out/time_* | awk '{ print $1, 1; print $2, -1 }' | sort -n -k1,1 -k2,2n |
  awk '{ c += $2; if (c > m) m = c } END { print m }')"
awk -v id="$id" -v a="$t0" -v b="$t1" -v n="$most" -v c="$(nproc)" 'BEGIN {
  printf "slurm_local_selftest: 4-task array job %s took %.1f s (submit to out of the queue), up to %d tasks at once on %d CPUs\n", id, b - a, n, c }'
