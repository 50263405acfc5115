#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Overhead of rendering through Python: LightField.render against the same renderer driven by the C++ API alone.

    PYTHONPATH=build/python python3 examples/python/render_overhead.py [--size 512] [--frames 40] [--rounds 5]

The paper's benchmark set-up: the 32x32x256x256 `plane` light field, the benchmark view, rt bilinear. Frames
alternate one by one between Python (wall time around lf.render, which returns a new numpy image) and the C++ API
(lumigraph._cpp_render_seconds: wall time around Renderer::render in C++, on the same cached renderer and pool), so
that both see the same machine load; medians over all frames of each, and the median of the per-pair ratios.
"""
import argparse
import statistics
import time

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
    python_s, cpp_s = [], []
    for _ in range(args.frames):
        start = time.perf_counter()
        lf.render(camera, method=args.method, threads=args.threads)
        python_s.append(time.perf_counter() - start)
        cpp_s += lumigraph._cpp_render_seconds(lf, camera, 1, method=args.method, threads=args.threads)
    py_ms, cpp_ms = 1000 * statistics.median(python_s), 1000 * statistics.median(cpp_s)
    pair_ratio = statistics.median(p / c for p, c in zip(python_s, cpp_s))
    threads = args.threads or "all"
    print(f"{args.method} bilinear {args.size}x{args.size}, {threads} threads, {len(python_s)} frames each side:")
    print(f"  C++ API (Renderer::render):  median {cpp_ms:.3f} ms")
    print(f"  Python (LightField.render):  median {py_ms:.3f} ms")
    print(f"  overhead: {py_ms - cpp_ms:+.3f} ms ({100 * (py_ms / cpp_ms - 1):+.1f}%); median of the per-frame "
          f"ratios Python/C++: {pair_ratio:.3f}")


if __name__ == "__main__":
    main()
