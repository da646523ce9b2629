"""The cost of one Python call of inverse dynamics against the C++ call, and
the per-sample time of the batch call. Medians of repeated timings, on the
alpha case study's state at t = 30 s (the state of hybridyn_bench's
InverseDynamics benchmark), unchecked (allow_inconsistent=True, as the C++
call) and checked (the default):

  PYTHONPATH=build/python python3 bench/python_overhead.py --bench build/bin/hybridyn_bench

--quick: a few repetitions only (a smoke test; no timing is asserted)."""
import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import hybridyn


def median_per_call(fn, calls, repeats):
    """Median over repeats of (time of `calls` calls) / calls, in seconds."""
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        samples.append((time.perf_counter() - t0) / calls)
    return statistics.median(samples)


def cpp_inverse_dynamics(bench, repetitions):
    """Median CPU time (s) of Google Benchmark's InverseDynamics in hybridyn_bench."""
    r = subprocess.run([bench, "--benchmark_filter=^InverseDynamics$", f"--benchmark_repetitions={repetitions}",
                        "--benchmark_format=json", "--benchmark_report_aggregates_only=true"],
                       capture_output=True, text=True, check=True)
    for b in json.loads(r.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[b["time_unit"]]
            return b["cpu_time"] * unit
    raise RuntimeError("no median in hybridyn_bench's output")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", help="hybridyn_bench of the same build (the C++ time); omitted: Python only")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    calls, repeats, rows = (200, 3, 1000) if args.quick else (20000, 15, 100000)

    m = hybridyn.Model("3prs_rrp")
    q, qd, qdd = hybridyn.case_sample(m, "alpha", 30.0)
    # allow_inconsistent=True: the C++ call checks nothing, so that the
    # difference is the binding's; the check that the state is a possible
    # motion (the default) is timed apart.
    scalar = median_per_call(lambda: m.inverse_dynamics(q, qd, qdd, allow_inconsistent=True), calls, repeats)
    checked = median_per_call(lambda: m.inverse_dynamics(q, qd, qdd), calls, repeats)
    Q, QD, QDD = (np.tile(v, (rows, 1)) for v in (q, qd, qdd))
    batch = median_per_call(lambda: m.inverse_dynamics_batch(Q, QD, QDD, allow_inconsistent=True), 1, repeats) / rows
    batch_checked = median_per_call(lambda: m.inverse_dynamics_batch(Q, QD, QDD), 1, repeats) / rows
    # Both on every core (threads=0): the check runs on the batch's threads too.
    batch_all = median_per_call(lambda: m.inverse_dynamics_batch(Q, QD, QDD, allow_inconsistent=True, threads=0), 1,
                                repeats) / rows
    batch_all_checked = median_per_call(lambda: m.inverse_dynamics_batch(Q, QD, QDD, threads=0), 1, repeats) / rows
    print(f"Python, one call of Model.inverse_dynamics:          {scalar * 1e6:8.3f} us (median of {repeats} x {calls} calls)")
    print(f"Python, inverse_dynamics_batch, per sample:          {batch * 1e6:8.3f} us (median of {repeats} calls of {rows} rows)")
    print(f"the same with the state checked (the default):       {checked * 1e6:8.3f} us, {batch_checked * 1e6:.3f} us per row")
    print(f"the batch on every core (threads=0, {os.cpu_count()} cores): {batch_all * 1e6:.3f} us per row, "
          f"checked {batch_all_checked * 1e6:.3f} us per row")
    if args.bench:
        cpp = cpp_inverse_dynamics(args.bench, 3 if args.quick else 9)
        print(f"C++, inverse_dynamics with a workspace (hybridyn_bench InverseDynamics, median): {cpp * 1e6:8.3f} us")
        print(f"overhead of one Python call: {(scalar - cpp) * 1e6:.3f} us ({scalar / cpp:.2f}x the C++ call); "
              f"batch per sample {batch / cpp:.2f}x the C++ call")


if __name__ == "__main__":
    main()
