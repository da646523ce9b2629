#!/usr/bin/env python3
"""How the generated dynamics grow with the robot: a serial chain of n revolute
joints with general modified-DH geometry (every alpha, a and d non-zero, a
full centre of mass and inertia per link), for n = 2 ... 32.

For each n it writes the model file, runs hybridyn-gen on it and reports
  - generation time (the generator's own "derivation" line, and wall time),
  - operations after CSE of inverse_dynamics (tau) and mass_matrix (M),
  - compile time of all generated code (g++ -O2, one file at a time, one core),
  - evaluation time of tau per call (median of 7 runs of a timing loop).

  /usr/bin/python3 bench/chain_scaling.py [--n 2 4 8 16] [--gen build/bin/hybridyn-gen]
      [--no-compile] [--dynamics recursive|projection] [--out /tmp/hybridyn-chain]

Prints one table (Markdown). Nothing in the build or the tests runs it: the
n = 32 chain takes minutes to compile on one core."""
import argparse
import os
import re
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def chain_model(n):
    """The model file of an n-link chain, modified DH per link i:
    alpha_i = 0.3 + 0.1 i, a_i = 0.2 + 0.01 i, d_i = 0.05 + 0.01 i (radians, m),
    mass 2 - 0.03 (i mod 40) kg, centre of mass and a full inertia tensor per link."""
    lines = [f"format: hybridyn-model 1", f"name: chain{n}",
             f"title: serial chain of {n} revolute joints, general modified DH (bench/chain_scaling.py)",
             "parameters:", "  g: {value: 9.81, unit: m/s^2}"]
    for i in range(1, n + 1):
        lines += [f"  alpha{i}: {{value: {0.3 + 0.1 * (i % 7):.3f}, unit: rad}}",
                  f"  a{i}: {{value: {0.2 + 0.01 * i:.3f}, unit: m}}",
                  f"  d{i}: {{value: {0.05 + 0.01 * i:.3f}, unit: m}}",
                  f"  m{i}: {{value: {2.0 - 0.03 * (i % 40):.3f}, unit: kg}}",
                  f"  cx{i}: {{value: {0.1 + 0.002 * i:.4f}, unit: m}}",
                  f"  cy{i}: {{value: {0.01 * (i % 3):.4f}, unit: m}}",
                  f"  cz{i}: {{value: {-0.02 + 0.001 * i:.4f}, unit: m}}",
                  f"  Ixx{i}: {{value: {0.02 + 0.001 * i:.4f}, unit: kg*m^2}}",
                  f"  Iyy{i}: {{value: {0.03 + 0.001 * i:.4f}, unit: kg*m^2}}",
                  f"  Izz{i}: {{value: {0.04 + 0.001 * i:.4f}, unit: kg*m^2}}",
                  f"  Ixy{i}: {{value: 0.001, unit: kg*m^2}}",
                  f"  Ixz{i}: {{value: -0.002, unit: kg*m^2}}",
                  f"  Iyz{i}: {{value: 0.0015, unit: kg*m^2}}"]
    lines.append("gravity: [0, 0, -g]")
    lines.append("coordinates:")
    for i in range(1, n + 1):
        lines.append(f"  - {{name: q{i}, unit: rad, reference: {0.1 * ((i % 5) - 2):.2f}, "
                     f"actuated: {{effort: T{i}, unit: N*m}}}}")
    lines.append("frames:")
    for i in range(1, n + 1):
        parent = "world" if i == 1 else f"link{i - 1}"
        lines.append(f"  - {{name: link{i}, parent: {parent}, dh: {{alpha: alpha{i}, a: a{i}, theta: q{i}, d: d{i}}}}}")
    lines.append("bodies:")
    for i in range(1, n + 1):
        lines.append(f"  - {{name: body{i}, frame: link{i}, mass: m{i}, com: [cx{i}, cy{i}, cz{i}], "
                     f"inertia: {{matrix: [[Ixx{i}, Ixy{i}, Ixz{i}], [Ixy{i}, Iyy{i}, Iyz{i}], [Ixz{i}, Iyz{i}, Izz{i}]]}}}}")
    lines += ["constraints: []", "mobility:", "  space: 6", f"  links: {n + 1}", f"  joints: {{R: {n}}}", ""]
    return "\n".join(lines)


HARNESS = r"""
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>
#include "model.hpp"
namespace g = hybridyn_chain@N@;
int main() {
  std::vector<double> q(g::reference_pose, g::reference_pose + g::nq), qd(g::nq), qdd(g::nq), out(g::nq);
  for (int i = 0; i < g::nq; ++i) { qd[i] = 0.1 * (i % 4) - 0.15; qdd[i] = 0.2 - 0.05 * (i % 5); }
  std::vector<double> pe(g::nevaluation_parameters + 1);  // the parameters and their parameter terms
  g::evaluation_parameters(g::parameter_defaults, pe.data());
  const double* p = pe.data();
  std::vector<double> runs;
  for (int r = 0; r < 7; ++r) {
    const int calls = 20000;
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < calls; ++k) {
      q[0] += 1e-12;
      g::inverse_dynamics(q.data(), qd.data(), qdd.data(), p, out.data());
      asm volatile("" : : "r"(out.data()) : "memory");
    }
    runs.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / calls);
  }
  std::sort(runs.begin(), runs.end());
  std::printf("%.1f\n", runs[runs.size() / 2]);
}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, nargs="+", default=[2, 4, 8, 16, 24, 32])
    ap.add_argument("--gen", default=os.path.join(ROOT, "build", "bin", "hybridyn-gen"))
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--out", default="/tmp/hybridyn-chain")
    ap.add_argument("--no-compile", action="store_true", help="skip the compile and evaluation columns")
    ap.add_argument("--dynamics", choices=["recursive", "projection"], default="recursive",
                    help="hybridyn-gen's derivation of tau, h, g, M (projection: the d'Alembert sum, for comparison)")
    a = ap.parse_args()
    if not os.access(a.gen, os.X_OK):
        sys.exit(f"chain_scaling: no generator at {a.gen} (build first, or give --gen)")
    os.makedirs(a.out, exist_ok=True)
    print("| n | generation (derive, ms) | generation wall (s) | tau ops | tau ops / n | M ops | M ops / n^2 | "
          "compile, all files (s) | tau per call (ns) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in a.n:
        path = os.path.join(a.out, f"chain{n}.yaml")
        with open(path, "w") as f:
            f.write(chain_model(n))
        t0 = time.monotonic()
        r = subprocess.run([a.gen, path, "--out", a.out, "--dynamics", a.dynamics], capture_output=True, text=True)
        wall = time.monotonic() - t0
        if r.returncode != 0:
            sys.exit(f"chain_scaling: hybridyn-gen failed on n = {n}:\n{r.stderr}")
        rep = r.stdout + r.stderr
        ops = {m.group(1): int(m.group(2)) for m in
               re.finditer(r"^\s+(\w+)\s+\d+\s+\S+\s+(\d+)\s+[\d.]+\s*$", rep, re.M)}
        derive_ms = float(re.search(r"derivation ([\d.]+) ms", rep).group(1))
        tau, mm = ops["inverse_dynamics"], ops["mass_matrix"]
        compile_s, eval_ns = "", ""
        if not a.no_compile:
            d = os.path.join(a.out, f"chain{n}")
            objs = []
            t0 = time.monotonic()
            for src in sorted(os.listdir(d)):
                if src.endswith(".cpp"):
                    obj = os.path.join(d, src[:-4] + ".o")
                    subprocess.run([a.cxx, "-O2", "-std=c++17", "-c", os.path.join(d, src), "-o", obj,
                                    "-I", a.out], check=True)
                    objs.append(obj)
            compile_s = f"{time.monotonic() - t0:.1f}"
            h = os.path.join(d, "harness.cc")
            with open(h, "w") as f:
                f.write(HARNESS.replace("@N@", str(n)))
            exe = os.path.join(d, "harness")
            subprocess.run([a.cxx, "-O2", "-std=c++17", h, "-I", d, "-I", a.out, "-o", exe] +
                           [o for o in objs if o.endswith(("inverse_dynamics.o", "parameter_terms.o"))], check=True)
            eval_ns = subprocess.run([exe], capture_output=True, text=True, check=True).stdout.strip()
        print(f"| {n} | {derive_ms:.0f} | {wall:.2f} | {tau} | {tau / n:.0f} | {mm} | {mm / n ** 2:.0f} | "
              f"{compile_s} | {eval_ns} |", flush=True)


if __name__ == "__main__":
    main()
