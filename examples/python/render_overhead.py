#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Overhead of rendering through Python: LightField.render against the same renderer driven by the C++ API alone.

    PYTHONPATH=build/python python3 examples/python/render_overhead.py [--size 512] [--frames 40] [--rounds 5]

The paper's benchmark set-up: the 32x32x256x256 `plane` light field, the benchmark view, rt bilinear. Frames
alternate one by one between Python (wall time around lf.render, which returns a new numpy image) and the C++ API
(lumigraph._cpp_render_seconds: wall time around Renderer::render in C++, on the same cached renderer and pool), so
that both see the same machine load; medians over all frames of each, and the median of the per-pair ratios.
With --threads 1 all of a frame's work is on the calling thread, and its CPU time (time.thread_time, and
CLOCK_THREAD_CPUTIME_ID in C++) is measured too: it does not count the time other processes take the core.
"""
import argparse
import statistics
import time

import numpy as np

import lumigraph


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--frames", type=int, default=200, help="frames per side")
    parser.add_argument("--threads", type=int, default=0, help="0 = all cores")
    parser.add_argument("--method", default="rt")
    args = parser.parse_args()

    lf = lumigraph.synth("plane", st=(32, 32), uv=(256, 256), threads=args.threads)
    camera = lumigraph.benchmark_camera(args.size, args.size)
    lf.render(camera, method=args.method, threads=args.threads)  # makes the cached renderer
    clocks = [("wall", time.perf_counter, False)]
    if args.threads == 1:
        clocks.append(("calling thread's CPU", time.thread_time, True))
    threads = args.threads or "all"
    print(f"{args.method} bilinear {args.size}x{args.size}, {threads} thread(s), {args.frames} frames each side:")
    for name, clock, thread_cpu in clocks:
        python_s, out_s, cpp_s, cpp_copy_s = [], [], [], []
        out = np.empty((args.size, args.size, 4), np.uint8)
        for _ in range(args.frames):
            start = clock()
            lf.render(camera, method=args.method, threads=args.threads)
            python_s.append(clock() - start)
            start = clock()
            lf.render(camera, method=args.method, threads=args.threads, out=out)
            out_s.append(clock() - start)
            cpp_s += lumigraph._cpp_render_seconds(lf, camera, 1, method=args.method, threads=args.threads,
                                                   thread_cpu=thread_cpu)
            cpp_copy_s += lumigraph._cpp_render_seconds(lf, camera, 1, method=args.method, threads=args.threads,
                                                        thread_cpu=thread_cpu, copy_out=True)
        cpp_ms = 1000 * statistics.median(cpp_s)
        print(f"  {name} time: C++ API (Renderer::render) median {cpp_ms:.3f} ms")
        for label, times in (("C++ API, frame copied out flipped", cpp_copy_s), ("Python LightField.render", python_s),
                             ("Python LightField.render(out=)", out_s)):
            ms = 1000 * statistics.median(times)
            pair_ratio = statistics.median(p / c for p, c in zip(times, cpp_s))
            print(f"    {label}: median {ms:.3f} ms, {ms - cpp_ms:+.3f} ms ({100 * (ms / cpp_ms - 1):+.1f}%); "
                  f"median of the per-frame ratios {pair_ratio:.3f}")


if __name__ == "__main__":
    main()
