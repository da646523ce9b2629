#!/usr/bin/env python3
"""The 3PRS-RRP dynamics derived with SymPy, against hybridyn's generated code.

What it measures, on the shipped model (models/3prs_rrp.yaml, read as
../shared/spec/MODEL.md fixes it):

  1. A SymPy derivation of the robot's dynamics that shares nothing with
     hybridyn-gen but the model: frames from modified-DH products (MODEL.md
     tables 1 and 2), the energies of the eleven bodies, then the classic
     Lagrange route
         M = d2K/dqd2,  g = dU/dq,  h = d/dt(dK/dqd)|qdd=0 - dK/dq,
         tau = M qdd + h + g,
     and the six holonomic constraints with their Jacobian J and bias Jdot qd.
     Each stage is timed; sympy.cse then reduces (a) tau alone and (b) the set
     M, g, J, h, Jdot qd (per function, and with temporaries shared across the
     set), and sympy's C printer emits them. Operations are counted over the
     CSE'd assignments twice: by sympy.count_ops, and by hybridyn-gen's own
     rule (generator/tape.cpp), which the ratios use; the two differ on
     negations, divisions and integer powers.
  2. One C++ program linking the SymPy C code and the checked-in
     generated/3prs_rrp/*.cpp. It checks that both give the same tau (and the
     same M, g, J, h, Jdot qd) at the reference pose, at states of the paper's
     two case studies, at random assembled states (on the constraints, rates
     and accelerations consistent with them) and at random unassembled ones
     (both sides are the unconstrained residual over all 12 coordinates, so
     they must agree anywhere). Any entry that differs by more than 1e-9 of
     itself (of 1e-6 of the output's largest entry, for smaller ones) fails
     the script with exit status 1, before any timing is printed.
  3. The same program then times both tau implementations in one process,
     over the same states, in interleaved runs (SymPy first in even runs, ours
     first in odd ones), and reports the median over the runs of ns per call.

Run (about a minute on two cores, most of it SymPy and g++):

  /usr/bin/python3 bench/sympy_compare.py [--gen build/bin/hybridyn-gen]
      [--cxx g++] [--out /tmp/hybridyn-sympy] [--runs 15]

Prints one Markdown table. Without --gen the columns of hybridyn-gen's own
report (derivation time, operations of the set with shared temporaries) are
left empty, and our tau and per-function operation counts come from the
headers of the checked-in generated files. Nothing in the build or the tests
runs this script."""
import argparse
import os
import random
import re
import subprocess
import sys
import time

import numpy as np
import sympy as sp
import yaml
from sympy.codegen.rewriting import create_expand_pow_optimization, optimize
from sympy.printing.c import C99CodePrinter

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL = os.path.join(ROOT, "models", "3prs_rrp.yaml")
GENERATED = os.path.join(ROOT, "generated", "3prs_rrp")
# Our functions that make up the set, in the order the SymPy set is emitted.
SET = ["mass_matrix", "gravity", "constraint_jacobian", "velocity_product", "constraint_bias"]
TOL = 1e-9


def fail(msg):
    print(f"sympy_compare: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


# ---------------------------------------------------------------------------
# The model's data: coordinate and parameter order as the generated code has
# them, parameter values from the model file.

def header_list(text, name):
    m = re.search(r"\b" + name + r"\[\] = \{([^}]*)\}", text)
    if not m:
        fail(f"no {name} in generated/3prs_rrp/model.hpp")
    return [s.strip().strip('"') for s in m.group(1).split(",")]


def read_model():
    with open(MODEL) as f:
        y = yaml.safe_load(f)
    with open(os.path.join(GENERATED, "model.hpp")) as f:
        hpp = f.read()
    coords = [c["name"] for c in y["coordinates"]]
    units = [c["unit"] for c in y["coordinates"]]
    params = list(y["parameters"])
    # The SymPy code is called with our q and p arrays: the orders must be the
    # generated code's, not merely the same names.
    if coords != header_list(hpp, "coordinate_names"):
        fail("coordinate order of models/3prs_rrp.yaml differs from generated/3prs_rrp/model.hpp")
    if params != header_list(hpp, "parameter_names"):
        fail("parameter order of models/3prs_rrp.yaml differs from generated/3prs_rrp/model.hpp")
    values = [float(y["parameters"][n]["value"]) for n in params]
    reference = [float(v) for v in header_list(hpp, "reference_pose")]
    return coords, units, params, values, reference


# ---------------------------------------------------------------------------
# The SymPy derivation.

def dh(alpha, a, theta, d):
    """Modified DH (Craig, paper eq. 4): RotX(alpha) TransX(a) RotZ(theta) TransZ(d)."""
    ca, sa, ct, st = sp.cos(alpha), sp.sin(alpha), sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[ct, -st, 0, a],
                      [st * ca, ct * ca, -sa, -sa * d],
                      [st * sa, ct * sa, ca, ca * d],
                      [0, 0, 0, 1]])


def rot(axis, t):
    c, s = sp.cos(t), sp.sin(t)
    if axis == "x":
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def homogeneous(R, o):
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = o
    return T


def apply(T, x):
    return T[:3, :3] * sp.Matrix(x) + T[:3, 3]


class Derivation:
    """Everything SymPy derives, with the wall time of each stage."""

    def __init__(self, coords, params):
        self.times = {}
        self.q = sp.Matrix(sp.symbols(" ".join(coords), real=True))
        self.qd = sp.Matrix(sp.symbols(" ".join("qd_" + c for c in coords), real=True))
        self.qdd = sp.Matrix(sp.symbols(" ".join("qdd_" + c for c in coords), real=True))
        self.p = sp.Matrix(sp.symbols(" ".join(params), real=True))
        self.n = len(coords)

    def stage(self, name, f):
        t0 = time.perf_counter()
        r = f()
        self.times[name] = time.perf_counter() - t0
        return r

    def rate(self, x):
        """d/dt of an expression of q (chain rule through the coordinates)."""
        return sum((sp.diff(x, qj) * vj for qj, vj in zip(self.q, self.qd)), sp.S.Zero)

    def run(self):
        self.stage("kinematics", self.kinematics)
        self.stage("energies", self.energies)
        self.stage("mass matrix M", self.mass_matrix)
        self.stage("gravity g", self.gravity)
        self.stage("h and tau", self.inverse_dynamics)
        self.stage("constraints, J, Jdot qd", self.constraints)
        return self

    def kinematics(self):
        (d15, d25, d35, alpha, beta, gamma, qx, qy, qz, th13, th14, s15) = self.q
        P = {s.name: s for s in self.p}
        psi, r1, r2, a5 = P["psi"], P["r1"], P["r2"], P["a5"]
        # Legs, MODEL.md table 1 rows 1-5: the slider frame 5 of leg k. Rows 6 on
        # (the passive R and S joints) do not enter the dynamics: the rod is
        # placed by its end points B_k and C_k.
        self.B, self.slider, self.C = [], [], []
        R = rot("y", alpha) * rot("x", beta) * rot("z", gamma)  # paper eq. 5
        o = sp.Matrix([qx, qy, qz])
        self.platform = homogeneous(R, o)
        for k, dk in enumerate((d15, d25, d35)):
            phi = 2 * sp.pi / 3 * k
            T5 = (dh(0, 0, phi, 0) * dh(0, r1, 0, 0) * dh(0, 0, -sp.pi / 2, 0) *
                  dh(sp.pi / 2 - psi, 0, 0, 0) * dh(0, 0, -sp.pi / 2, dk))
            self.slider.append(T5)
            self.B.append(apply(T5, [a5, 0, 0]))  # R joint centre, origin of frame 6
            self.C.append(o + R * sp.Matrix([r2 * sp.cos(phi), r2 * sp.sin(phi), 0]))  # eqs. 7-14
        # Arm, MODEL.md table 2; frame 12 is the platform frame.
        self.T13 = self.platform * dh(0, 0, th13, P["d13"])
        self.T14 = self.T13 * dh(-sp.pi / 2, 0, th14, P["d14"])
        self.T15 = self.T14 * dh(sp.pi / 2, 0, 0, s15)

    def body_omega(self, R):
        """Angular velocity in the body's own axes: the vector of R^T dR/dt."""
        W = R.T * R.applyfunc(self.rate)
        return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])

    def energies(self):
        P = {s.name: s for s in self.p}
        m1, G1, m2, G2, a6 = P["m1"], P["G1"], P["m2"], P["G2"], P["a6"]
        m3, r2, m4, G4, d13 = P["m3"], P["r2"], P["m4"], P["G4"], P["d13"]
        m5, G5, m6, G6, g = P["m5"], P["G5"], P["m6"], P["G6"], P["g"]
        gvec = sp.Matrix([0, 0, g])  # paper eq. 54: the robot hangs base up
        K, U = sp.S.Zero, sp.S.Zero

        def point_mass(m, r):
            v = r.applyfunc(self.rate)
            return m * v.dot(v) / 2, -m * gvec.dot(r)

        for k in range(3):
            # Slider: translates along its rail.
            dK, dU = point_mass(m1, apply(self.slider[k], [G1, 0, 0]))
            K, U = K + dK, U + dU
            # Rod B_k -> C_k: slender, centre of mass G2 from B_k, m2 a6^2/12
            # about every perpendicular axis. With omega perpendicular to the rod,
            # 1/2 I |omega|^2 = 1/2 (I / a6^2) |d(C - B)/dt|^2 (exact while
            # |C - B| = a6; the same form as models/README.md's rod).
            D = self.C[k] - self.B[k]
            dK, dU = point_mass(m2, self.B[k] + G2 / a6 * D)
            Dd = D.applyfunc(self.rate)
            K, U = K + dK + (m2 * a6 ** 2 / 12) / a6 ** 2 * Dd.dot(Dd) / 2, U + dU
        # Platform: thin disc of radius r2, centre of mass q.
        dK, dU = point_mass(m3, self.platform[:3, 3])
        w = self.body_omega(self.platform[:3, :3])
        I3 = sp.diag(m3 * r2 ** 2 / 4, m3 * r2 ** 2 / 4, m3 * r2 ** 2 / 2)
        K, U = K + dK + (w.T * I3 * w)[0] / 2, U + dU
        # Link 4: slender rod of length d13 along z13, centre of mass G4 from q.
        dK, dU = point_mass(m4, apply(self.T13, [0, 0, G4 - d13]))
        w = self.body_omega(self.T13[:3, :3])
        I4 = sp.diag(m4 * d13 ** 2 / 12, m4 * d13 ** 2 / 12, 0)
        K, U = K + dK + (w.T * I4 * w)[0] / 2, U + dU
        # Links 5 and 6: point masses.
        for m, T, c in ((m5, self.T14, [0, -G5, 0]), (m6, self.T15, [0, 0, G6])):
            dK, dU = point_mass(m, apply(T, c))
            K, U = K + dK, U + dU
        self.K, self.U = K, U

    def mass_matrix(self):
        n = self.n
        self.dK_dqd = [sp.diff(self.K, v) for v in self.qd]
        M = sp.zeros(n, n)
        for i in range(n):
            for j in range(i, n):
                M[i, j] = M[j, i] = sp.diff(self.dK_dqd[i], self.qd[j])
        self.M = M

    def gravity(self):
        self.g = sp.Matrix([sp.diff(self.U, x) for x in self.q])

    def inverse_dynamics(self):
        # d/dt(dK/dqd) = sum_k d(dK/dqd)/dq_k qd_k + M qdd; the sum less dK/dq is h.
        self.h = sp.Matrix([self.rate(self.dK_dqd[i]) - sp.diff(self.K, self.q[i]) for i in range(self.n)])
        self.tau = self.M * self.qdd + self.h + self.g

    def constraints(self):
        P = {s.name: s for s in self.p}
        a6 = P["a6"]
        rows = []
        for k in range(3):  # rod lengths, Gamma_1-3 (eq. 58), in hybridyn's form (|D|^2 - L^2)/(2 L)
            D = self.C[k] - self.B[k]
            rows.append((D.dot(D) - a6 ** 2) / (2 * a6))
        for k in range(3):  # C_k in the plane of leg k (eqs. 15-17): y of leg frame 1
            phi = 2 * sp.pi / 3 * k
            rows.append(self.C[k].dot(sp.Matrix([-sp.sin(phi), sp.cos(phi), 0])))
        self.Gamma = sp.Matrix(rows)
        self.J = self.Gamma.jacobian(self.q)
        Jqd = self.J * self.qd
        self.bias = Jqd.applyfunc(self.rate)


# ---------------------------------------------------------------------------
# CSE, operation counts and C code.

def gen_ops(e):
    """Operations of e as hybridyn-gen counts them (generator/tape.cpp,
    Tape::ops): n - 1 per sum or product of n terms, a factor -1 free (a
    subtraction), x^k as k - 1 products (one more for a negative k), any
    other power or function one; constant subexpressions free."""
    if e.is_Number or e.is_Symbol or not e.free_symbols:
        return 0
    n = sum(gen_ops(a) for a in e.args)
    if e.is_Add:
        return n + len(e.args) - 1
    if e.is_Mul:
        return n + max(0, len(e.args) - 1 - sum(1 for a in e.args if a == -1))
    if e.is_Pow and e.exp.is_Integer:
        return n + abs(int(e.exp)) - 1 + (1 if e.exp < 0 else 0)
    return n + 1


def count(replacements, reduced, ops=sp.count_ops):
    """Operations of a CSE result: its temporaries' and its outputs'."""
    return sum(ops(e) for _, e in replacements) + sum(ops(e) for e in reduced)


class Printer(C99CodePrinter):
    """sympy's C printer, with the derivation's symbols as the generated
    signature's array elements (q[i], qd[i], qdd[i], p[i])."""

    def __init__(self, names):
        super().__init__()
        self.names = names

    def _print_Symbol(self, s):
        return self.names.get(s, s.name)


# x**2 as x*x: what g++ does for pow(x, 2) anyway, and what hand-written C has
# for higher powers; without it pow(x, 3) stays a library call at -O2.
POW = [create_expand_pow_optimization(4)]


def emit(printer, name, replacements, reduced):
    lines = [f"void {name}(const double* q, const double* qd, const double* qdd, const double* p, "
             "double* out) noexcept {"]
    for s, e in replacements:
        lines.append(f"  const double {s} = {printer.doprint(optimize(e, POW))};")
    for i, e in enumerate(reduced):
        lines.append(f"  out[{i}] = {printer.doprint(optimize(e, POW))};")
    lines.append("}")
    return "\n".join(lines)


def codegen(d, out_dir):
    """CSE of tau and of the set, the counts, and the C++ file that holds them."""
    names = {}
    for i in range(d.n):
        names[d.q[i]], names[d.qd[i]], names[d.qdd[i]] = f"q[{i}]", f"qd[{i}]", f"qdd[{i}]"
    for i, s in enumerate(d.p):
        names[s] = f"p[{i}]"
    printer = Printer(names)
    parts = {"M": list(d.M), "g": list(d.g), "J": list(d.J), "h": list(d.h), "Jdot qd": list(d.bias)}
    r = {"times": {}, "ops": {}, "gen_ops": {}}

    t0 = time.perf_counter()
    tau = sp.cse(list(d.tau))
    r["times"]["cse tau"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    shared = sp.cse(sum(parts.values(), []))
    r["times"]["cse set"] = time.perf_counter() - t0
    # sympy.count_ops, and hybridyn-gen's rule for the ratios: the two differ
    # on negations (count_ops counts each), divisions and integer powers.
    r["ops"]["tau"], r["gen_ops"]["tau"] = count(*tau), count(*tau, ops=gen_ops)
    r["ops"]["set shared"], r["gen_ops"]["set shared"] = count(*shared), count(*shared, ops=gen_ops)
    # The set with one CSE per function, as hybridyn-gen also reports it.
    t0 = time.perf_counter()
    r["ops"]["set per function"] = r["gen_ops"]["set per function"] = 0
    for k, v in parts.items():
        one = sp.cse(v)
        r["ops"][k], r["gen_ops"][k] = count(*one), count(*one, ops=gen_ops)
        r["ops"]["set per function"] += r["ops"][k]
        r["gen_ops"]["set per function"] += r["gen_ops"][k]
    r["times"]["cse per function"] = time.perf_counter() - t0

    path = os.path.join(out_dir, "sympy_3prs_rrp.cpp")
    with open(path, "w") as f:
        f.write("// Written by bench/sympy_compare.py: the 3PRS-RRP dynamics derived with SymPy "
                f"{sp.__version__}, sympy.cse, sympy's C printer.\n#include <cmath>\nusing std::sin;\nusing std::cos;\n"
                "using std::sqrt;\n\n")
        f.write(f"// tau(q, qd, qdd) = M qdd + h + g, 12 entries; {r['ops']['tau']} operations after CSE.\n")
        f.write(emit(printer, "sympy_tau", *tau) + "\n\n")
        f.write(f"// M (12 x 12, row-major), g (12), J (6 x 12, row-major), h (12), Jdot qd (6); "
                f"{r['ops']['set shared']} operations after CSE.\n")
        f.write(emit(printer, "sympy_set", *shared) + "\n")
    r["sizes"] = {k: len(v) for k, v in parts.items()}
    return r


# ---------------------------------------------------------------------------
# States: assembled ones (on the constraints, with rates and accelerations
# that keep them there) and unassembled ones.

# The platform's 3 degrees of freedom and the arm's 3 are chosen; the strokes
# and the parasitic motions (gamma, qx, qy) follow from the constraints.
INDEPENDENT = [3, 4, 8, 9, 10, 11]  # alpha, beta, qz, theta13, theta14, s15
DEPENDENT = [0, 1, 2, 5, 6, 7]      # d15, d25, d35, gamma, qx, qy


class Assembly:
    """Newton on SymPy's own constraints: states of the assembled mechanism."""

    def __init__(self, d, pvals):
        subs = dict(zip(d.p, pvals))
        args = (list(d.q), list(d.qd))
        self.G = sp.lambdify(args, d.Gamma.xreplace(subs), "numpy")
        self.J = sp.lambdify(args, d.J.xreplace(subs), "numpy")
        self.b = sp.lambdify(args, d.bias.xreplace(subs), "numpy")

    def state(self, q, qd, qdd):
        """Solves the dependent coordinates, rates, accelerations for the given
        independent ones (Newton from the given guess)."""
        q, qd, qdd = (np.array(x, dtype=float) for x in (q, qd, qdd))
        z = np.zeros(12)
        for _ in range(50):
            G = np.array(self.G(q, z), dtype=float).ravel()
            if np.max(np.abs(G)) < 1e-14:  # m; the strokes and q are about 0.1 to 0.5 m
                break
            J = np.array(self.J(q, z), dtype=float)
            q[DEPENDENT] -= np.linalg.solve(J[:, DEPENDENT], G)
        else:
            fail(f"no assembly found near q = {q}")
        J = np.array(self.J(q, z), dtype=float)
        Jd, Ji = J[:, DEPENDENT], J[:, INDEPENDENT]
        qd[DEPENDENT] = -np.linalg.solve(Jd, Ji @ qd[INDEPENDENT])
        b = np.array(self.b(q, qd), dtype=float).ravel()
        qdd[DEPENDENT] = -np.linalg.solve(Jd, Ji @ qdd[INDEPENDENT] + b)
        return q, qd, qdd


def states(d, pvals, reference, units):
    """(label, q, qd, qdd) at which both codes are checked and timed."""
    a = Assembly(d, pvals)
    r2 = pvals[2]
    rng = random.Random(14)
    z = [0.0] * 12
    out = [("reference pose, at rest", list(reference), z, z)]
    # The paper's case studies (MODEL.md): 1 deg/s on alpha or beta, theta14
    # following it, s15 at 1 mm/s; qx guessed as printed, solved like the rest.
    deg = np.pi / 180
    for t in (20.0, 45.0):
        q = list(reference)
        q[3], q[6], q[10], q[11] = t * deg, r2 / 2 * (np.cos(t * deg) - 1), t * deg, 1e-3 * t
        qd = [0.0] * 12
        qd[3], qd[10], qd[11] = deg, deg, 1e-3
        out.append((f"alpha sweep, t = {t:g} s", *a.state(q, qd, z)))
    for t in (30.0,):
        q = list(reference)
        q[4], q[6], q[10], q[11] = t * deg, r2 / 2 * (1 - np.cos(t * deg)), t * deg, 1e-3 * t
        qd = [0.0] * 12
        qd[4], qd[10], qd[11] = deg, deg, 1e-3
        out.append((f"beta sweep, t = {t:g} s", *a.state(q, qd, z)))
    for i in range(6):
        q = list(reference)
        q[3], q[4] = rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35)
        q[8] += rng.uniform(-0.03, 0.03)
        q[9], q[10], q[11] = rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(0, 0.09)
        # Lengths move a tenth as fast as angles (m/s against rad/s).
        scale = [0.1 if u == "m" else 1.0 for u in units]
        qd = [rng.uniform(-1, 1) * scale[j] for j in range(12)]
        qdd = [rng.uniform(-2, 2) * scale[j] for j in range(12)]
        out.append((f"random assembled {i + 1}", *a.state(q, qd, qdd)))
    for i in range(3):
        q = [x + rng.uniform(-0.1, 0.1) for x in reference]
        qd = [rng.uniform(-1, 1) for _ in range(12)]
        qdd = [rng.uniform(-3, 3) for _ in range(12)]
        out.append((f"random unassembled {i + 1}", q, qd, qdd))
    return [(s[0], [float(x) for x in s[1]], [float(x) for x in s[2]], [float(x) for x in s[3]]) for s in out]


# ---------------------------------------------------------------------------
# The C++ program: agreement, then timing.

HARNESS = r"""
// Written by bench/sympy_compare.py. Checks the SymPy code against the
// checked-in generated code, then times both on the same states.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include "model.hpp"
#include "states.hpp"
namespace gen = hybridyn_3prs_rrp;

void sympy_tau(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
void sympy_set(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;

// Ours, in the SymPy set's output order.
static void our_set(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  gen::mass_matrix(q, qd, qdd, p, out);
  gen::gravity(q, qd, qdd, p, out + 144);
  gen::constraint_jacobian(q, qd, qdd, p, out + 156);
  gen::velocity_product(q, qd, qdd, p, out + 228);
  gen::constraint_bias(q, qd, qdd, p, out + 240);
}

using Fn = void (*)(const double*, const double*, const double*, const double*, double*) noexcept;
// Ours read the parameters followed by their parameter terms (computed once, below); SymPy's read P.
static double PE[gen::nevaluation_parameters];

// Largest |a_i - b_i| relative to the entry itself: a small term (link 6 weighs
// 10 g, the platform 26.5 kg) must be right too. Entries below 1e-6 of the
// largest are measured against that floor, where rounding alone could exceed
// 1e-9 of the entry. NaN propagates (fmax would drop it).
static double rel(const double* a, const double* b, int n) {
  double s = 0, r = 0;
  for (int i = 0; i < n; ++i) s = std::max({s, std::fabs(a[i]), std::fabs(b[i])});
  for (int i = 0; i < n; ++i) {
    const double d = std::fabs(a[i] - b[i]) / std::max({std::fabs(a[i]), std::fabs(b[i]), 1e-6 * s, 1e-300});
    if (!(d <= r) && r == r) r = d;
  }
  return r;
}

// ns per call over all states, calls rounds.
static double time_one(Fn f, const double* p, double* out, int rounds) {
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r)
    for (int s = 0; s < nstates; ++s) {
      f(Q[s], QD[s], QDD[s], p, out);
      asm volatile("" : : "r"(out) : "memory");  // the result is used
    }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / (rounds * nstates);
}

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 15;
  for (int i = 0; i < gen::np; ++i)
    if (P[i] != gen::parameter_defaults[i]) {
      std::printf("param %d %.17g %.17g\n", i, P[i], gen::parameter_defaults[i]);
      return 2;
    }
  gen::evaluation_parameters(P, PE);
  // Agreement: one line per state, label order; parts of the set by offset.
  static const int offs[] = {0, 144, 156, 228, 240, 246};
  double a[246], b[246];
  for (int s = 0; s < nstates; ++s) {
    sympy_tau(Q[s], QD[s], QDD[s], P, a);
    gen::inverse_dynamics(Q[s], QD[s], QDD[s], PE, b);
    std::printf("agree %d tau %.3e", s, rel(a, b, 12));
    sympy_set(Q[s], QD[s], QDD[s], P, a);
    our_set(Q[s], QD[s], QDD[s], PE, b);
    for (int k = 0; k < 5; ++k) std::printf(" %.3e", rel(a + offs[k], b + offs[k], offs[k + 1] - offs[k]));
    std::printf("\n");
  }
  // Timing: the four functions take turns, SymPy first in even runs. Each run
  // of each function lasts about 10 ms, so that a slow and a fast function
  // are equally exposed to whatever else the machine runs.
  struct T { const char* name; Fn f; const double* p; int rounds; std::vector<double> ns; };
  T t[] = {{"sympy_tau", sympy_tau, P, 0, {}}, {"our_tau", gen::inverse_dynamics, PE, 0, {}},
           {"sympy_set", sympy_set, P, 0, {}}, {"our_set", our_set, PE, 0, {}}};
  for (auto& x : t) x.rounds = std::max(1, static_cast<int>(1e7 / (time_one(x.f, x.p, a, 100) * nstates)));
  for (int r = 0; r < runs; ++r)
    for (int k = 0; k < 4; ++k) {
      T& x = t[r % 2 ? k ^ 1 : k];
      x.ns.push_back(time_one(x.f, x.p, a, x.rounds));
    }
  for (auto& x : t) {
    std::sort(x.ns.begin(), x.ns.end());
    std::printf("time %s %.1f %.1f %.1f %d\n", x.name, x.ns[x.ns.size() / 2], x.ns.front(), x.ns.back(), x.rounds);
  }
}
"""


def write_states(path, pvals, sts):
    def arr(v):
        return "{" + ", ".join(repr(x) for x in v) + "}"
    with open(path, "w") as f:
        f.write("// Written by bench/sympy_compare.py.\n#pragma once\n")
        f.write(f"static const int nstates = {len(sts)};\n")
        f.write(f"static const double P[] = {arr(pvals)};\n")
        for name, k in (("Q", 1), ("QD", 2), ("QDD", 3)):
            f.write(f"static const double {name}[][12] = {{\n" +
                    ",\n".join(f"  // {s[0]}\n  " + arr(s[k]) for s in sts) + "};\n")


def compile_and_run(cxx, out_dir, runs):
    flags = ["-O2", "-std=c++17"]
    objs = []
    t0 = time.monotonic()
    # One file at a time (one core), each its own translation unit as in the
    # library build: neither side is inlined into the timing loop.
    sources = [os.path.join(out_dir, "sympy_3prs_rrp.cpp")] + \
              [os.path.join(GENERATED, f + ".cpp") for f in ["inverse_dynamics", "parameter_terms"] + SET] + \
              [os.path.join(out_dir, "harness.cpp")]
    for src in sources:
        obj = os.path.join(out_dir, os.path.basename(src)[:-4] + ".o")
        subprocess.run([cxx] + flags + ["-I", GENERATED, "-I", out_dir, "-c", src, "-o", obj], check=True)
        objs.append(obj)
    exe = os.path.join(out_dir, "harness")
    subprocess.run([cxx] + objs + ["-o", exe], check=True)
    compile_s = time.monotonic() - t0
    r = subprocess.run([exe, str(runs)], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"harness exited with {r.returncode}:\n{r.stdout}{r.stderr}")
    return r.stdout, compile_s


# ---------------------------------------------------------------------------
# Our side's figures.

def our_ops_from_headers():
    """Operations after CSE as each checked-in generated file states them."""
    ops = {}
    for f in ["inverse_dynamics"] + SET:
        with open(os.path.join(GENERATED, f + ".cpp")) as fh:
            m = re.search(r"^// (\d+) operations after CSE", fh.read(4096), re.M)
        ops[f] = int(m.group(1)) if m else None
    return ops


def our_report(gen):
    """hybridyn-gen's own report: per-function operations, the set's with
    shared temporaries, its derivation time. --check writes nothing and says
    whether the checked-in code (the code timed here) is what it generates."""
    r = subprocess.run([gen, MODEL, "--out", os.path.dirname(GENERATED), "--check"],
                       capture_output=True, text=True)
    rep = r.stdout + r.stderr
    if "derivation" not in rep:
        fail(f"hybridyn-gen failed:\n{rep}")
    if r.returncode != 0:
        print("sympy_compare: WARNING: generated/3prs_rrp differs from what this hybridyn-gen generates: "
              "the operation counts are the fresh generation's, the code checked and timed the checked-in one",
              file=sys.stderr)
    ops = {m.group(1): int(m.group(2)) for m in
           re.finditer(r"^\s+(\w+)\s+\d+\s+\d+\s+(\d+)\s+[\d.]+\s*$", rep, re.M)}
    m = re.search(r"(\d+) after \(per function\), (\d+) sharing temporaries", rep)
    return {"ops": ops, "set per function": int(m.group(1)), "set shared": int(m.group(2)),
            "derive_s": float(re.search(r"derivation ([\d.]+) ms", rep).group(1)) / 1000}


def check_home(d, pvals, reference):
    """MODEL.md's check values at the home pose: B_1 = (319.503, 0, -11.260) mm,
    C_1 = (200, 0, 525.6) mm, the same frames the dynamics are built on."""
    subs = dict(zip(d.p, pvals))
    subs.update(zip(d.q, reference))
    for name, got, want in (("B_1", d.B[0], (0.319503, 0, -0.011260)), ("C_1", d.C[0], (0.2, 0, 0.5256))):
        got = [float(x.xreplace(subs)) for x in got]
        if max(abs(g - w) for g, w in zip(got, want)) > 1e-6:
            fail(f"{name} at the home pose is {got}, MODEL.md says {want}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gen", help="a hybridyn-gen binary, for its report's figures (optional)")
    ap.add_argument("--cxx", default="g++")
    ap.add_argument("--out", default="/tmp/hybridyn-sympy")
    ap.add_argument("--runs", type=int, default=15, help="timing runs (median reported), at least 7")
    a = ap.parse_args()
    if a.runs < 7:
        sys.exit("sympy_compare: --runs must be at least 7")
    if a.gen and not os.access(a.gen, os.X_OK):
        sys.exit(f"sympy_compare: no generator at {a.gen}")
    os.makedirs(a.out, exist_ok=True)

    coords, units, params, pvals, reference = read_model()
    t0 = time.perf_counter()
    d = Derivation(coords, params).run()
    derive_s = time.perf_counter() - t0
    check_home(d, pvals, reference)
    cg = codegen(d, a.out)
    sts = states(d, pvals, reference, units)
    write_states(os.path.join(a.out, "states.hpp"), pvals, sts)
    with open(os.path.join(a.out, "harness.cpp"), "w") as f:
        f.write(HARNESS)
    stdout, compile_s = compile_and_run(a.cxx, a.out, a.runs)

    # Agreement first: a benchmark of two codes that disagree means nothing.
    labels = ["tau", "M", "g", "J", "h", "Jdot qd"]
    diffs = {k: [] for k in labels}  # (relative difference, state)
    for line in stdout.splitlines():
        f = line.split()
        if f[0] == "agree":
            for k, v in zip(labels, [float(f[3])] + [float(x) for x in f[4:]]):
                diffs[k].append((v, sts[int(f[1])][0]))
    # NaN counts as the worst.
    worst = {k: max(v, key=lambda x: x[0] if x[0] == x[0] else float("inf")) for k, v in diffs.items()}
    bad = [(k, v, s) for k in labels for v, s in diffs[k] if not v <= TOL]
    if bad or any(len(v) != len(sts) for v in diffs.values()):
        fail("SymPy and the generated code disagree (tolerance %g, relative to each entry):\n" % TOL +
             "\n".join(f"  {k} {v:.2e} at '{s}'" for k, v, s in bad))
    timing = {f[1]: [float(x) for x in f[2:5]] for f in (l.split() for l in stdout.splitlines()) if f[0] == "time"}
    times = {k: v[0] for k, v in timing.items()}
    load = os.getloadavg()

    ours = our_report(a.gen) if a.gen else None
    our_ops = ours["ops"] if ours else our_ops_from_headers()

    print(f"SymPy {sp.__version__}, {a.cxx} -O2; {len(sts)} states; load average "
          f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; {os.cpu_count()} CPUs")
    print("SymPy stages (s): " + ", ".join(f"{k} {v:.2f}" for k, v in d.times.items()) +
          "; " + ", ".join(f"{k} {v:.2f}" for k, v in cg["times"].items()) + f"; g++ {compile_s:.1f}")
    print("Largest relative difference SymPy vs generated (per entry, over "
          f"{len(sts)} states): " + ", ".join(f"{k} {worst[k][0]:.1e}" for k in labels))
    print()

    def cell(x, fmt="{}"):
        return fmt.format(x) if x is not None else ""

    def ratio(x, y, fmt="{:.1f}x"):
        return fmt.format(x / y) if x is not None and y else ""

    our_tau = our_ops.get("inverse_dynamics")
    our_pf = ours["set per function"] if ours else (
        sum(our_ops[f] for f in SET) if all(our_ops.get(f) for f in SET) else None)
    our_shared = ours["set shared"] if ours else None
    cse_s = cg["times"]["cse tau"] + cg["times"]["cse set"]
    def ops(key, our):
        # sympy.count_ops, then the count by hybridyn-gen's rule that the ratio uses.
        return (f"{cg['ops'][key]} ({cg['gen_ops'][key]})", cell(our), ratio(cg["gen_ops"][key], our))

    rows = [
        # hybridyn-gen's derivation has its CSE built in (the tape), and covers
        # all 19 functions; SymPy's here only the ones below.
        ("derivation, then CSE of tau and the set (s)", f"{derive_s:.1f} + {cse_s:.1f}",
         cell(ours and ours["derive_s"], "{:.2f}"),
         ratio(derive_s + cse_s, ours and ours["derive_s"], "{:.0f}x")),
        ("tau operations after CSE", *ops("tau", our_tau)),
        ("set M, g, J, h, Jdot qd, shared temporaries", *ops("set shared", our_shared)),
        ("set M, g, J, h, Jdot qd, per function", *ops("set per function", our_pf)),
        ("tau per call (ns)", f"{times['sympy_tau']:.0f}", f"{times['our_tau']:.0f}",
         ratio(times["sympy_tau"], times["our_tau"], "{:.2f}x")),
        ("set per call (ns), SymPy one function, ours five", f"{times['sympy_set']:.0f}",
         f"{times['our_set']:.0f}", ratio(times["sympy_set"], times["our_set"], "{:.2f}x")),
    ]
    print("| 3PRS-RRP | SymPy | hybridyn | SymPy / hybridyn |")
    print("|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")
    print(f"\nTimes: medians of {a.runs} interleaved runs of about 10 ms each; fastest and slowest run (ns): " +
          ", ".join(f"{k} {v[1]:.0f} / {v[2]:.0f}" for k, v in timing.items()) + ".")
    names = dict(zip(["M", "g", "J", "h", "Jdot qd"], SET))
    print("Operations per function, SymPy count_ops / hybridyn-gen's rule / hybridyn: " +
          ", ".join(f"{k} {cg['ops'][k]} / {cg['gen_ops'][k]} / {cell(our_ops.get(f))}" for k, f in names.items()) + ".")
    print("SymPy operations: sympy.count_ops (in parentheses by hybridyn-gen's rule, which the ratios use).")
    if not ours:
        print("(no --gen: hybridyn's operation counts from the generated files' headers, "
              "its derivation time and shared-set count not measured)")


if __name__ == "__main__":
    main()
