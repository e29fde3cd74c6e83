#!/usr/bin/env bash
# Study throughput (a benchmark, not a test): the shipped air_walking_gains study with each of its
# six variants walking 20 s (the air walking scenario's own length, not the study's 4 s), run with
# 1 and with 2 variant processes, alternating, ROUNDS times; prints variants per hour of each and
# the speed-up. Run it on an idle machine with a Release build:
#   bash tests/bench/study_throughput.sh build/release/blaberus [ROUNDS]
set -euo pipefail
exe="$(realpath "$1")"
rounds="${2:-3}"
cd "$(dirname "$0")/../.."
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
study="$tmp/air_walking_gains_20s.yaml"
sed -e "s|walking.duration: 4 s|walking.duration: 20 s|" -e "s|base: ../air_walking_tripod.yaml|base: $PWD/scenarios/air_walking_tripod.yaml|" \
  scenarios/studies/air_walking_gains.yaml >"$study"
grep -q "walking.duration: 20 s" "$study" || { echo "the shipped study no longer sets walking.duration: 4 s" >&2; exit 1; }
declare -A total=([1]=0 [2]=0)
for r in $(seq 1 "$rounds"); do
  for jobs in 1 2; do
    start=$(date +%s.%N)
    "$exe" study run "$study" --out "$tmp/r$r-j$jobs" --jobs "$jobs" --quiet
    end=$(date +%s.%N)
    t=$(python3 -c "print($end - $start)")
    variants=$(($(wc -l <"$tmp/r$r-j$jobs/summary.csv") - 1))
    printf 'round %d, --jobs %d: %d variants in %.2f s = %.0f variants/hour\n' "$r" "$jobs" "$variants" "$t" "$(python3 -c "print($variants * 3600 / $t)")"
    total[$jobs]=$(python3 -c "print(${total[$jobs]} + $t)")
  done
done
python3 -c "
t1, t2 = ${total[1]}, ${total[2]}
print(f'mean over $rounds rounds: 1 worker {6 * 3600 * $rounds / t1:.0f} variants/hour, 2 workers {6 * 3600 * $rounds / t2:.0f}; speed-up {t1 / t2:.2f}x')"
