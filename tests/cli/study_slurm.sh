#!/usr/bin/env bash
# A study as a real Slurm job array: a private one-node Slurm on this machine (munge, slurmctld,
# slurmd; tests/cli/lib/slurm_local.sh), the shipped batch script submitted with --array=0-1,
# the shards merged; the summary equals the same study run locally. Skipped (77) where slurmd
# cannot start, except under CI (CI=true), where that is a failure.
source "$(dirname "$0")/lib/preamble.bash" "$@"
source "$root/tests/cli/lib/slurm_local.sh"
trap 'slurm_local_stop; rm -rf "$tmp"' EXIT
study=tests/data/studies/two_keys.yaml
if ! slurm_local_start; then
  [ "${CI:-}" = true ] && fail "Slurm did not start under CI: $SLURM_LOCAL_ERROR"
  echo "SKIP: $SLURM_LOCAL_ERROR"
  exit 77
fi
jid=$(sbatch --parsable --array=0-1 --chdir="$root" --output="$tmp/slurm-%a.out" \
  engine/tools/study_array.sbatch "$study" "$tmp/slurm" "$exe")
slurm_local_wait_job "$jid" 600 || fail "the array job $jid did not finish in 600 s"
for i in 0 1; do
  [ -s "$tmp/slurm-shard-$i/summary.csv" ] || fail "array task $i wrote no summary: $(cat "$tmp/slurm-$i.out")"
done
"$exe" study merge --out "$tmp/merged" "$tmp/slurm-shard-0" "$tmp/slurm-shard-1" >/dev/null || fail "merge exited $?"
"$exe" study run "$study" --out "$tmp/local" --jobs 2 --quiet
cmp "$tmp/local/summary.csv" "$tmp/merged/summary.csv" || fail "the Slurm study differs from the local one"
echo "study_slurm: array job $jid (2 tasks) merged equals the local study"
