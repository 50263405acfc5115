#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The measurements of docs/compression.md: per data set and codec setting, `lumigraph compress` (encode time, ratio,
# decode rate, sample PSNR), then 4 wobble views (rt, bilinear, 384x384) of the compressed and the raw data compared.
# Usage: scripts/compression_measurements.sh BUILD/bin/lumigraph WORK_DIR > log; scripts/plot_compression.py log ...
set -u
B=$(realpath "$1")
data=$(realpath "$(dirname "$0")/../../shared/data")
mkdir -p "$2" && cd "$2"
[ -f fruit.h5 ] || $B synth --scene fruit --st 32x32 --uv 256x256 -o fruit.h5
[ -f lego.h5 ] || $B import "$data/lego-knights-17x17" -o lego.h5
[ -f hci.h5 ] || $B import "$data/hci-backgammon-9x9" -o hci.h5
for d in fruit lego hci; do
  [ -f $d.path.json ] || $B path wobble --frames 4 --light-field $d.h5 --size 384x384 -o $d.path.json
  [ -d $d.raw ] || $B render $d.h5 --path $d.path.json -o $d.raw/ > /dev/null
done
run() { # NAME DATA compress-options...
  local name=$1 d=$2; shift 2
  echo "=== $d $name: $*"
  $B compress $d.h5 -o $d.$name.h5 "$@" 2>&1
  $B info $d.$name.h5 | grep -E "ratio|codec"
  $B render $d.$name.h5 --path $d.path.json -o $d.$name.frames/ > /dev/null
  for f in $d.raw/*.png; do $B compare $f $d.$name.frames/$(basename $f) | tr '\n' ' '; echo; done
}
for d in fruit lego hci; do
  run bc1 $d --codec bc1
  run vq16k $d --codec vq --codebook 16384
  run vq16kz $d --codec vq --codebook 16384 --zstd
  run vq4k $d --codec vq --codebook 4096
  run vq4kz $d --codec vq --codebook 4096 --zstd
  run vq4k1144 $d --codec vq --codebook 4096 --vq-block 1x1x4x4
done
run vq4k1144z lego --codec vq --codebook 4096 --vq-block 1x1x4x4 --zstd
run vq4k1144z hci --codec vq --codebook 4096 --vq-block 1x1x4x4 --zstd
for d in lego hci; do
  run vq4k2244z $d --codec vq --codebook 4096 --vq-block 2x2x4x4 --zstd
  run vq4k1188z $d --codec vq --codebook 4096 --vq-block 1x1x8x8 --zstd
  run vq1kz $d --codec vq --codebook 1024 --zstd
done
run vq1k1188z hci --codec vq --codebook 1024 --vq-block 1x1x8x8 --zstd
