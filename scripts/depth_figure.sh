#!/bin/sh
# SPDX-License-Identifier: MIT
# The README's depth figure: one new Lego Knights view (the README's, eye behind and beside the camera plane) without
# depth correction (left: the castle wall, off the UV plane, doubles) and with the depth maps `lumigraph depth`
# estimates from the light field itself (right).
# Usage: scripts/depth_figure.sh [LIGHT_FIELD_FOLDER] [OUT.png]; about 40 s on 2 cores (the estimate is most of it).
set -eu
data=${1:-../shared/data/lego-knights-17x17}
out=${2:-docs/images/lego_knights_depth.png}
cli=${LUMIGRAPH_CLI:-build/bin/lumigraph}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" import "$data" -o "$tmp/lego.h5" >/dev/null
"$cli" depth "$tmp/lego.h5" >/dev/null
for d in plane stored; do
    "$cli" render "$tmp/lego.h5" --eye 1045,445,455.4 --look-at 1034.6,451.1,0 --fov 32 --size 256x256 \
        --depth "$d" -o "$tmp/$d.png" >/dev/null
done
"$cli" montage "$tmp/plane.png" "$tmp/stored.png" --columns 2 -o "$out"
