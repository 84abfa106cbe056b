#!/usr/bin/env python3
"""Per-vehicle cost of the Python module against the C++ library, measured in one process.

Both sides make the same vehicles of examples/hatchback/hatchback.mcl (randomized attributes,
generate + write the .glb in memory): the C++ loop is mcl._benchmark_cpp (one Generator, no Python
in between); the Python side calls program.generate(seed=…, randomize=True) and takes .glb, as a
user would. Repetitions alternate between the two, so a busy machine slows both alike; the ratio
is the median of the per-repetition ratios, on the thread's CPU time (wall time alongside).
Target: the module costs at most 1.2× the library per vehicle.

    PYTHONPATH=build-release/python python3 bench/bench_python.py [--vehicles 2000] [--repetitions 5] [--json out.json]
"""
import argparse
import json
import os
import statistics
import sys
import time

import mcl

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
EXAMPLE = os.path.join(ROOT, "examples", "hatchback", "hatchback.mcl")


def timed(run):
    wall, cpu = time.perf_counter(), time.thread_time()
    run()
    return time.perf_counter() - wall, time.thread_time() - cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicles", type=int, default=2000)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--json", help="write the figures here too")
    args = parser.parse_args()

    program = mcl.load(EXAMPLE)
    seeds = list(range(args.vehicles))

    def python_loop():
        for seed in seeds:
            program.generate(seed=seed, randomize=True).glb

    # Warm both (parts cached by the OS, allocator pools, branch predictors).
    mcl._benchmark_cpp(EXAMPLE, seeds[:100], True)
    for seed in seeds[:100]:
        program.generate(seed=seed, randomize=True).glb

    cpp, python = [], []  # (wall, CPU) seconds per repetition
    for _ in range(args.repetitions):
        cpp.append(mcl._benchmark_cpp(EXAMPLE, seeds, True))  # its own loop's times, loading excluded
        python.append(timed(python_loop))
    per = lambda seconds: seconds / args.vehicles * 1e6
    cpp_us = statistics.median(per(c) for _, c in cpp)
    py_us = statistics.median(per(p) for _, p in python)
    ratios = [p[1] / c[1] for p, c in zip(python, cpp)]
    ratio = statistics.median(ratios)
    wall_ratio = statistics.median(p[0] / c[0] for p, c in zip(python, cpp))
    print("bench_python: %d vehicles x %d repetitions of %s" % (args.vehicles, args.repetitions,
                                                                os.path.relpath(EXAMPLE, ROOT)))
    print("C++ library (mcl._benchmark_cpp): %.1f us/vehicle CPU" % cpp_us)
    print("Python module (program.generate().glb): %.1f us/vehicle CPU" % py_us)
    print("ratio python/C++: %.3f (CPU, median of repetitions; wall %.3f); target <= 1.2: %s"
          % (ratio, wall_ratio, "met" if ratio <= 1.2 else "NOT MET"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"vehicles": args.vehicles, "repetitions": args.repetitions, "cpp_us_per_vehicle": cpp_us,
                       "python_us_per_vehicle": py_us, "ratio": ratio, "wall_ratio": wall_ratio,
                       "ratios": ratios}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
