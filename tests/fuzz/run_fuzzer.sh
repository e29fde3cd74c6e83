#!/usr/bin/env bash
# Runs a libFuzzer target for a fixed time on a fresh copy of its seed corpus (the copy grows;
# the corpus in the source tree does not). On a finding, prints the input that triggered it.
#   run_fuzzer.sh FUZZER SEED_CORPUS_DIR WORK_DIR [DICT] [SECONDS]
set -u
fuzzer=$1
seeds=$2
work=$3
dict=${4:-}
seconds=${5:-60}

rm -rf "$work/corpus" "$work/artifacts"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"

args=("$work/corpus" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10
      -artifact_prefix="$work/artifacts/" -print_final_stats=1)
[ -n "$dict" ] && [ -f "$dict" ] && args+=(-dict="$dict")

here=$(cd "$(dirname "$0")" && pwd)
supp="$here/../lsan.supp"
if [ -f "$supp" ]; then
  export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
fi
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

echo "fuzzing $(basename "$fuzzer") for ${seconds}s on $(ls "$work/corpus" | wc -l) seed input(s)"
"$fuzzer" "${args[@]}" 2>&1 | tail -n 400
rc=${PIPESTATUS[0]}

shopt -s nullglob
found=("$work"/artifacts/*)
if [ "$rc" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
  echo "FUZZER FINDING (exit code $rc). Inputs kept in $work/artifacts/:"
  for f in "${found[@]}"; do
    echo "--- $f ($(wc -c <"$f") bytes), first 2 KiB as text:"
    head -c 2048 "$f" | cat -v
    echo
    echo "--- hex:"
    head -c 512 "$f" | od -A d -t x1 | head -n 40
  done
  [ "$rc" -ne 0 ] || rc=1
  exit "$rc"
fi
echo "no finding in ${seconds}s; corpus now $(ls "$work/corpus" | wc -l) input(s)"
