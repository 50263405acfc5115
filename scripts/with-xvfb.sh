#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a command with DISPLAY set to a fresh Xvfb server (Mesa's llvmpipe draws its OpenGL) on the first free display
# number from 90, then stops that server. For the viewer's tests on headless machines (CI runs as root, no X).
# Usage: scripts/with-xvfb.sh [--size WxHxD] COMMAND [ARGS...]
set -euo pipefail

screen=1280x1024x24
if [ "${1:-}" = "--size" ]; then screen=$2; shift 2; fi
[ $# -ge 1 ] || { echo "usage: with-xvfb.sh [--size WxHxD] COMMAND [ARGS...]" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "with-xvfb.sh: Xvfb is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }

xvfb_pid=
cleanup() { if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; wait "$xvfb_pid" 2>/dev/null || true; fi; }
trap cleanup EXIT

# A display number is free when neither its lock file nor its socket exists; another server may take the same
# number between the check and the start, so a server that exits at once is retried on the next number.
for ((n = 90; n < 190; n++)); do
  [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] && continue
  Xvfb ":$n" -screen 0 "$screen" -nolisten tcp -noreset >/dev/null 2>&1 &
  xvfb_pid=$!
  for ((i = 0; i < 100; i++)); do
    [ -S "/tmp/.X11-unix/X$n" ] && break
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.05
  done
  if [ -S "/tmp/.X11-unix/X$n" ] && kill -0 "$xvfb_pid" 2>/dev/null; then
    export DISPLAY=":$n"
    status=0
    "$@" || status=$?
    exit "$status"
  fi
  cleanup
  xvfb_pid=
done
echo "with-xvfb.sh: no free display number in :90..:189" >&2
exit 1
