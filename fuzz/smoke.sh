#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every fuzz target over its seed corpus, its regressions and a fixed list of mutated inputs; fails on any
# crash, leak, timeout or sanitizer report. The inputs come from make_inputs (seed 1), not from libFuzzer's
# coverage-guided loop, whose choices follow timing: every run on every machine replays the same bytes, so an
# input that fails fails every time. Usage: fuzz/smoke.sh BIN_DIR [INPUTS]
set -euo pipefail
bin=${1:?usage: fuzz/smoke.sh BIN_DIR [INPUTS]}
inputs=${2:-2000}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The largest input made, and libFuzzer's limit per input. The container check refuses a file HDF5 hangs on
# after container_check_time_limit of CPU time (2 s + 0.1 s per MiB: 2.0 s at this size; a child blocked without
# computing after 8 times that of wall time) and libFuzzer may run an input twice (its leak check), so 60 s leaves
# a handled hang inside and still fails on one the product misses.
max_len=70000
timeout=60

# target:inputs — the container check forks a child per input (about 15-50 ms under ASan), so it gets fewer.
targets=("container_fuzzer:$((inputs / 8))" "camera_json_fuzzer:$inputs" "image_fuzzer:$inputs"
         "stanford_name_fuzzer:$inputs" "hci_parameters_fuzzer:$inputs" "grid_json_fuzzer:$inputs")
status=0
for entry in "${targets[@]}"; do
  name=${entry%%:*} n=${entry##*:}
  start=$(date +%s)
  # The regressions are replayed once each: some are slow on purpose (a 30000x30000 progressive JPEG takes
  # 7 s under ASan, an HDF5 hang the container check's limit).
  regressions=()
  [ -d "$here/regressions/$name" ] && regressions=("$here/regressions/$name"/*)
  if [ ${#regressions[@]} -gt 0 ] && ! "$bin/$name" -timeout=$timeout -rss_limit_mb=2048 "${regressions[@]}" \
      >"$work/$name.replay.log" 2>&1; then
    echo "fuzz-smoke: $name FAILED on a regression input; last lines of its log:" >&2
    tail -40 "$work/$name.replay.log" >&2
    status=1
    continue
  fi
  # Seeds and generated inputs in one folder, replayed as a corpus with no mutation (-runs=0).
  mkdir -p "$work/$name" && cp "$here/corpus/$name"/* "$work/$name/"
  "$bin/make_inputs" "$here/corpus/$name" "$work/$name" "$n" $max_len 1
  digest=$(cat "$work/$name"/* | sha256sum | cut -c1-12)
  if "$bin/$name" -runs=0 -max_len=$max_len -timeout=$timeout -rss_limit_mb=2048 -artifact_prefix="$work/" \
      "$work/$name" >"$work/$name.log" 2>&1; then
    cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$work/$name.log" | tail -1)
    echo "fuzz-smoke: $name ok in $(( $(date +%s) - start )) s ($n inputs, sha256 $digest; ${#regressions[@]}" \
         "regressions; $cov)"
  else
    echo "fuzz-smoke: $name FAILED (inputs sha256 $digest); last lines of its log:" >&2
    tail -40 "$work/$name.log" >&2
    mkdir -p build-fuzz/artifacts && cp "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* build-fuzz/artifacts/ 2>/dev/null || true
    status=1
  fi
done
exit $status
