#!/usr/bin/env bash
# The same study run three ways gives the same summary.csv byte for byte (the variant runs are
# deterministic): locally, as shards 0/2 and 1/2 merged with `study merge`, and under MPI with
# two ranks (OpenMPI, as root needs --allow-run-as-root).
source "$(dirname "$0")/lib/preamble.bash" "$@"
study=tests/data/studies/two_keys.yaml
"$exe" study run "$study" --out "$tmp/local" --jobs 2 --quiet
"$exe" study run "$study" --shard 0/2 --out "$tmp/shard0" --jobs 1 --quiet
"$exe" study run "$study" --shard 1/2 --out "$tmp/shard1" --jobs 1 --quiet
[ "$(tail -n +2 "$tmp/shard0/summary.csv" | wc -l)" -eq 3 ] || fail "shard 0/2 does not hold 3 variants"
"$exe" study merge --out "$tmp/merged" "$tmp/shard0" "$tmp/shard1" >/dev/null
cmp "$tmp/local/summary.csv" "$tmp/merged/summary.csv" || fail "merged shards differ from the local study"
grep -q '"status": "complete"' "$tmp/merged/manifest.json" || fail "merged manifest not complete"
command -v mpirun >/dev/null || fail "mpirun is not installed (openmpi-bin)"
# Under the sanitizers, OpenMPI's runtime leaves allocations of plugins it has unloaded (LSan
# cannot name their library to suppress them): the leak check is off for these ranks and their
# variants only; every other check stays on, and the same variants leak-check in the local run.
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" mpirun --allow-run-as-root --oversubscribe -np 2 "$exe" study run "$study" --out "$tmp/mpi" --mpi --quiet \
  || fail "the MPI study exited $?"
cmp "$tmp/local/summary.csv" "$tmp/mpi/summary.csv" || fail "the MPI study differs from the local study"
echo "study_shards_mpi: local, merged shards and 2 MPI ranks give one summary"
