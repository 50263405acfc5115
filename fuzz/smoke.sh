#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every fuzz target over its seed corpus plus a fixed number of mutated inputs (seed 1, bounded time); fails on
# any crash, leak, timeout or sanitizer report. Usage: fuzz/smoke.sh BIN_DIR [RUNS]
set -euo pipefail
bin=${1:?usage: fuzz/smoke.sh BIN_DIR [RUNS]}
runs=${2:-2000}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# target:runs — the container check forks a child per input (about 15 ms under ASan), so it gets fewer runs.
targets=("container_fuzzer:$((runs / 8))" "camera_json_fuzzer:$runs" "image_fuzzer:$runs" "stanford_name_fuzzer:$runs"
         "hci_parameters_fuzzer:$runs" "grid_json_fuzzer:$runs")
status=0
for entry in "${targets[@]}"; do
  name=${entry%%:*} n=${entry##*:}
  # A scratch copy of the seeds (libFuzzer adds what it finds to the first corpus folder). The regressions are replayed
  # once each, not mutated: some are slow on purpose (a 30000x30000 progressive JPEG takes 7 s under ASan).
  mkdir -p "$work/$name" && cp "$here/corpus/$name"/* "$work/$name/"
  regressions=()
  [ -d "$here/regressions/$name" ] && regressions=("$here/regressions/$name"/*)
  if [ ${#regressions[@]} -gt 0 ] && ! "$bin/$name" -rss_limit_mb=2048 "${regressions[@]}" >"$work/$name.replay.log" 2>&1; then
    echo "fuzz-smoke: $name FAILED on a regression input; last lines of its log:" >&2
    tail -40 "$work/$name.replay.log" >&2
    status=1
    continue
  fi
  start=$(date +%s)
  if "$bin/$name" -runs="$n" -seed=1 -max_len=70000 -max_total_time=60 -timeout=20 -rss_limit_mb=2048 \
      -artifact_prefix="$work/" -print_final_stats=1 "$work/$name" >"$work/$name.log" 2>&1; then
    stats=$(grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$work/$name.log" | tr '\n' ' ')
    cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$work/$name.log" | tail -1)
    echo "fuzz-smoke: $name ok in $(( $(date +%s) - start )) s (${#regressions[@]} regressions replayed; $cov; $stats)"
  else
    echo "fuzz-smoke: $name FAILED; last lines of its log:" >&2
    tail -40 "$work/$name.log" >&2
    mkdir -p build-fuzz/artifacts && cp "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* build-fuzz/artifacts/ 2>/dev/null || true
    status=1
  fi
done
exit $status
