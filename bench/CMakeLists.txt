# SPDX-License-Identifier: MIT
# Google Benchmark micro-benchmarks; the paper's tables come from `lumigraph bench`.
