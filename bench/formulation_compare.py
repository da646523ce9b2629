#!/usr/bin/env python3
"""The two derivations of hybridyn-gen side by side on one model: the recursive
one (Newton-Euler over the frame tree for tau, h, g; composite rigid bodies for
M; K from velocities along the tree; the default) and the d'Alembert projection
of every body's Jacobian (--dynamics projection).

For the model file given it generates both, prints each function's operations
after CSE, checks at a few states that both give the same numbers (exit status
1 if any entry differs by more than 1e-10 of the output's largest), and times
both in one process (g++ -O2, interleaved runs, medians of 11, ns per call).

  /usr/bin/python3 bench/formulation_compare.py [models/3prs_rrp.yaml]
      [--gen build/bin/hybridyn-gen] [--cxx g++] [--out /tmp/hybridyn-formulations]

Nothing in the build or the tests runs it (the test
Generator.RecursiveDynamicsEqualTheProjectionOnEveryModel checks the agreement
on every shipped model)."""
import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FUNCTIONS = ["inverse_dynamics", "mass_matrix", "velocity_product", "gravity", "kinetic_energy"]

HARNESS = r"""
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>
#include "recursive/@M@/model.hpp"
#include "projection/@M@/model.hpp"
namespace r = hybridyn_@M@;
namespace d = hybridyn_@M@_projection;
using Fn = void (*)(const double*, const double*, const double*, const double*, double*) noexcept;
static std::vector<double> q(r::nq), qd(r::nq), qdd(r::nq), out(r::nq * r::nq + 1), ref(r::nq * r::nq + 1);
// Each derivation reads the parameters followed by its own parameter terms (main fills them).
static std::vector<double> pr(r::nevaluation_parameters + 1), pd(d::nevaluation_parameters + 1);
static unsigned long long state = 12345;
static double uniform() {
  state = state * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(state >> 11) / 9007199254740992.0 * 2 - 1;
}
static double ns(Fn f, const double* p) {
  const int calls = 20000;
  auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) {
    q[0] += 1e-13;  // a new input every call
    f(q.data(), qd.data(), qdd.data(), p, out.data());
    asm volatile("" : : "r"(out.data()) : "memory");
  }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / calls;
}
int main() {
  r::evaluation_parameters(r::parameter_defaults, pr.data());
  d::evaluation_parameters(d::parameter_defaults, pd.data());
  struct F { const char* name; Fn a, b; int size; } fs[] = {
      {"inverse_dynamics", r::inverse_dynamics, d::inverse_dynamics, r::nq},
      {"mass_matrix", r::mass_matrix, d::mass_matrix, r::nq * r::nq},
      {"velocity_product", r::velocity_product, d::velocity_product, r::nq},
      {"gravity", r::gravity, d::gravity, r::nq},
      {"kinetic_energy", r::kinetic_energy, d::kinetic_energy, 1}};
  double worst = 0;
  for (int s = 0; s < 5; ++s) {
    for (int i = 0; i < r::nq; ++i) {
      q[i] = r::reference_pose[i] + 0.3 * uniform();
      qd[i] = 2 * uniform();
      qdd[i] = 5 * uniform();
    }
    for (const F& f : fs) {
      f.a(q.data(), qd.data(), qdd.data(), pr.data(), out.data());
      f.b(q.data(), qd.data(), qdd.data(), pd.data(), ref.data());
      double scale = 0, diff = 0;
      for (int i = 0; i < f.size; ++i) {
        scale = std::max(scale, std::fabs(ref[i]));
        diff = std::max(diff, std::fabs(out[i] - ref[i]));
        if (!std::isfinite(out[i])) diff = INFINITY;
      }
      worst = std::max(worst, scale > 0 ? diff / scale : diff);
    }
  }
  std::printf("agree %.3g\n", worst);
  for (int i = 0; i < r::nq; ++i) q[i] = r::reference_pose[i];
  for (const F& f : fs) {
    std::vector<double> a, b;
    ns(f.a, pr.data()), ns(f.b, pd.data());  // warm-up: caches, branch predictors, clock
    for (int k = 0; k < 11; ++k) {
      a.push_back(ns(f.a, pr.data()));
      b.push_back(ns(f.b, pd.data()));
    }
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::printf("time %s %.1f %.1f\n", f.name, a[5], b[5]);
  }
}
"""


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"formulation_compare: {' '.join(cmd)} failed:\n{r.stdout}{r.stderr}")
    return r.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("model", nargs="?", default=os.path.join(ROOT, "models", "3prs_rrp.yaml"))
    ap.add_argument("--gen", default=os.path.join(ROOT, "build", "bin", "hybridyn-gen"))
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--out", default="/tmp/hybridyn-formulations")
    a = ap.parse_args()
    if not os.access(a.gen, os.X_OK):
        sys.exit(f"formulation_compare: no generator at {a.gen} (build first, or give --gen)")
    ops = {}
    name = None
    for how in ("recursive", "projection"):
        out = os.path.join(a.out, how)
        rep = run([a.gen, a.model, "--out", out, "--dynamics", how])
        name = re.search(r"model '([^']+)'", rep).group(1)
        ops[how] = {m.group(1): int(m.group(2)) for m in
                    re.finditer(r"^\s+(\w+)\s+\d+\s+\S+\s+(\d+)\s+[\d.]+\s*$", rep, re.M)}
    # Both in one program: the projection's namespace gets a suffix.
    pdir = os.path.join(a.out, "projection", name)
    for f in os.listdir(pdir):
        path = os.path.join(pdir, f)
        with open(path) as fh:
            text = fh.read()
        with open(path, "w") as fh:
            fh.write(re.sub(rf"\bhybridyn_{name}\b", f"hybridyn_{name}_projection", text))
    objs = []
    for how in ("recursive", "projection"):
        for f in FUNCTIONS + ["parameter_terms"]:  # the terms: the harness fills each one's p with them
            obj = os.path.join(a.out, f"{how}_{f}.o")
            run([a.cxx, "-O2", "-std=c++17", "-c", os.path.join(a.out, how, name, f + ".cpp"), "-o", obj])
            objs.append(obj)
    h = os.path.join(a.out, "harness.cc")
    with open(h, "w") as fh:
        fh.write(HARNESS.replace("@M@", name))
    exe = os.path.join(a.out, "harness")
    run([a.cxx, "-O2", "-std=c++17", h, "-I", a.out, "-o", exe] + objs)
    res = run([exe])
    agree = float(re.search(r"^agree (\S+)", res, re.M).group(1))
    if not agree <= 1e-10:
        sys.exit(f"formulation_compare: the two derivations disagree: {agree:.3g} of the largest entry")
    times = {m.group(1): (float(m.group(2)), float(m.group(3))) for m in
             re.finditer(r"^time (\w+) (\S+) (\S+)", res, re.M)}
    load = os.getloadavg()
    print(f"{name}: recursive against projection, g++ -O2, load average {load[0]:.2f}; "
          f"largest difference {agree:.2g} of each output's largest entry over 5 states")
    print("| function | ops, recursive | ops, projection | ns, recursive | ns, projection | projection / recursive (time) |")
    print("|---|---|---|---|---|---|")
    for f in FUNCTIONS:
        tr, tp = times[f]
        print(f"| {f} | {ops['recursive'][f]} | {ops['projection'][f]} | {tr:.1f} | {tp:.1f} | {tp / tr:.2f}x |")


if __name__ == "__main__":
    main()
