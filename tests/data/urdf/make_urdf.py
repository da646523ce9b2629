#!/usr/bin/python3
"""Writes the URDF versions of the shipped planar four-bar and five-bar
(models/fourbar.yaml, models/fivebar.yaml) used by tests/test_urdf.cpp:
the same links, masses and slender-bar inertias, written as a CAD tool would.

fivebar.urdf      the five-bar, tips as fixed joints, closed '3d' (fivebar_3d.yaml)
fivebar_pin.urdf  the same with the end pivot as a revolute joint 'phi3' on the
                  left branch, closed '6d' (fivebar_6d.yaml): 6 equations, 3 independent
fourbar_tilted.urdf  the four-bar in a plane tilted by the rotation R = rpy(0.3, -0.2, 0.5):
                  joint axes R e_z (not coordinate axes), link offsets, centres of mass
                  and inertial frames rotated by R; with gravity R (0, -g, 0) its
                  joint-space dynamics are those of the planar four-bar.
rssr.urdf         a spatial RSSR four-bar (rssr_native.yaml natively, the rod as a distance):
                  each ball joint three revolutes through links of zero mass and inertia,
                  the rod a cylinder that spins about its own axis between them (a passive
                  mode: mobility 2, one motor), closed '6d' (rssr_6d.yaml).
Run from this folder: /usr/bin/python3 make_urdf.py"""
import math

def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # URDF: R = Rz(yaw) Ry(pitch) Rx(roll)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]

def mul(R, v):
    return [sum(R[i][k] * v[k] for k in range(3)) for i in range(3)]

def f(x):
    return repr(float(x))

def vec(v):
    return " ".join(f(x) for x in v)

def bar(name, m, l, R=None, rpy=(0, 0, 0)):
    """A slender bar along the link's x (or R x), inertia about its centre."""
    I = m * l ** 2 / 12
    com = [l / 2, 0, 0] if R is None else mul(R, [l / 2, 0, 0])
    return (f'  <link name="{name}">\n    <inertial>\n      <origin xyz="{vec(com)}" rpy="{vec(rpy)}"/>\n'
            f'      <mass value="{f(m)}"/>\n      <inertia ixx="0" ixy="0" ixz="0" iyy="{f(I)}" iyz="0" izz="{f(I)}"/>\n'
            f'    </inertial>\n    <visual><geometry><mesh filename="package://bars/{name}.stl"/></geometry></visual>\n  </link>\n')

def joint(name, kind, parent, child, xyz, axis=(0, 0, 1), limits=True):
    lim = '\n    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="5"/>' if limits and kind == "revolute" else ""
    ax = f'\n    <axis xyz="{vec(axis)}"/>' if kind != "fixed" else ""
    return (f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>{ax}{lim}\n  </joint>\n')

def robot(name, body):
    return f'<?xml version="1.0"?>\n<!-- written by make_urdf.py -->\n<robot name="{name}">\n  <link name="base"/>\n{body}</robot>\n'

# Five-bar: d = 0.2, l1 = 0.2, l2 = 0.3, m1 = 0.3, m2 = 0.4 (models/fivebar.yaml).
d, l1, l2, m1, m2 = 0.2, 0.2, 0.3, 0.3, 0.4
def fivebar(pin, m1=m1, m2=m2, name=None):
    b = bar("proximal1", m1, l1) + bar("distal1", m2, l2) + bar("proximal2", m1, l1) + bar("distal2", m2, l2)
    b += '  <link name="tip1"/>\n  <link name="tip2"/>\n'
    b += joint("theta1", "revolute", "base", "proximal1", [-d / 2, 0, 0])
    b += joint("theta2", "revolute", "base", "proximal2", [d / 2, 0, 0])
    b += joint("phi1", "continuous", "proximal1", "distal1", [l1, 0, 0])
    b += joint("phi2", "continuous", "proximal2", "distal2", [l1, 0, 0])
    b += joint("phi3" if pin else "tip1_frame", "continuous" if pin else "fixed", "distal1", "tip1", [l2, 0, 0])
    b += joint("tip2_frame", "fixed", "distal2", "tip2", [l2, 0, 0])
    return robot(name or ("fivebar_pin" if pin else "fivebar"), b)

open("fivebar.urdf", "w").write(fivebar(False))
open("fivebar_pin.urdf", "w").write(fivebar(True))
# Masses as published models get them wrong: proximal links of 650 t, distal
# links of 0.4 g (grams read as kilograms the other way round).
open("fivebar_wild_masses.urdf", "w").write(fivebar(False, 6.5e5, 4e-4, "fivebar_wild_masses"))

# Four-bar: l0 = 0.3, l1 = 0.1, l2 = 0.35, l3 = 0.2, m1 = 0.5, m2 = 1, m3 = 0.8 (models/fourbar.yaml).
l0, l1, l2, l3, m1, m2, m3 = 0.3, 0.1, 0.35, 0.2, 0.5, 1.0, 0.8
rpy = (0.3, -0.2, 0.5)
R = rpy_matrix(*rpy)
a = mul(R, [0, 0, 1])
b = bar("crank", m1, l1, R, rpy) + bar("coupler", m2, l2, R, rpy) + bar("rocker", m3, l3, R, rpy)
b += '  <link name="coupler_end"/>\n  <link name="rocker_end"/>\n'
b += joint("theta1", "revolute", "base", "crank", [0, 0, 0], a)
b += joint("theta2", "revolute", "crank", "coupler", mul(R, [l1, 0, 0]), a)
b += joint("theta3", "revolute", "base", "rocker", mul(R, [l0, 0, 0]), a)
b += joint("coupler_tip", "fixed", "coupler", "coupler_end", mul(R, [l2, 0, 0]))
b += joint("rocker_tip", "fixed", "rocker", "rocker_end", mul(R, [l3, 0, 0]))
open("fourbar_tilted.urdf", "w").write(robot("fourbar_tilted", b))
g = mul(R, [0, -9.81, 0])
print("fourbar_tilted gravity R (0, -9.81, 0):", [repr(x) for x in g])

# RSSR: crank (motor) about z at the origin, length a; ball 1 at its end; a
# rod of length L to ball 2 at the end of a rocker of length c turning about x
# at P. Each ball is three revolutes (x, y, z) through zero-mass links, their
# mount rotated so that the design pose has ball angles (0.3, -0.4, 0.5): no
# axis along the rod, away from gimbal lock. The rod's axial inertia is the
# cylinder's; the native model's distance rod has none, which changes no
# motor effort while the spin keeps its own dynamics (d/dt of the spin rate 0).
a, c, P = 0.1, 0.15, [0.25, 0.05, 0.2]
m1, m2, m3, r = 0.4, 0.6, 0.5, 0.01
t1, t3 = 0.6, -1.0  # design pose
ball = (0.3, -0.4, 0.5)

def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

def transpose(A):
    return [list(row) for row in zip(*A)]

def rot(axis, t):
    cs, sn = math.cos(t), math.sin(t)
    if axis == 0: return [[1, 0, 0], [0, cs, -sn], [0, sn, cs]]
    if axis == 1: return [[cs, 0, sn], [0, 1, 0], [-sn, 0, cs]]
    return [[cs, -sn, 0], [sn, cs, 0], [0, 0, 1]]

def rpy_of(R):
    return (math.atan2(R[2][1], R[2][2]), -math.asin(R[2][0]), math.atan2(R[1][0], R[0][0]))

crank_end = [a * math.cos(t1), a * math.sin(t1), 0]
rocker_end = [P[0], P[1] + c * math.cos(t3), P[2] + c * math.sin(t3)]
d = [rocker_end[i] - crank_end[i] for i in range(3)]
L = math.sqrt(sum(x * x for x in d))
e = [x / L for x in d]
# The rod's axes at the design pose: x along it, y horizontal.
yv = [-e[1], e[0], 0]
ny = math.sqrt(yv[0] ** 2 + yv[1] ** 2)
yv = [x / ny for x in yv]
zv = [e[1] * yv[2] - e[2] * yv[1], e[2] * yv[0] - e[0] * yv[2], e[0] * yv[1] - e[1] * yv[0]]
R_rod = transpose([e, yv, zv])
B = matmul(matmul(rot(0, ball[0]), rot(1, ball[1])), rot(2, ball[2]))  # the balls' motion at the design pose
mount1 = matmul(matmul(transpose(rot(2, t1)), R_rod), transpose(B))
mount2 = matmul(matmul(transpose(rot(0, t3)), R_rod), transpose(B))
I_axial, I_perp = m2 * r ** 2 / 2, m2 * L ** 2 / 12 + m2 * r ** 2 / 4

def link(name, m, com, diag):
    return (f'  <link name="{name}">\n    <inertial>\n      <origin xyz="{vec(com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{f(m)}"/>\n      <inertia ixx="{f(diag[0])}" ixy="0" ixz="0" iyy="{f(diag[1])}" iyz="0" izz="{f(diag[2])}"/>\n'
            f'    </inertial>\n  </link>\n')

def rjoint(name, kind, parent, child, xyz, rpy, axis, limit):
    return (f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n    <axis xyz="{vec(axis)}"/>{limit}\n  </joint>\n')

def spherical(k, parent, xyz, mount, last, limit):
    """Three revolutes about x, y, z through two zero-mass links."""
    names = [f"ball{k}_a", f"ball{k}_b", last]
    s = "".join(link(n, 0, [0, 0, 0], [0, 0, 0]) for n in names[:2])
    s += rjoint(f"ball{k}_x", "continuous", parent, names[0], xyz, rpy_of(mount), [1, 0, 0], limit)
    s += rjoint(f"ball{k}_y", "continuous", names[0], names[1], [0, 0, 0], [0, 0, 0], [0, 1, 0], limit)
    s += rjoint(f"ball{k}_z", "continuous", names[1], names[2], [0, 0, 0], [0, 0, 0], [0, 0, 1], limit)
    return s

b = link("crank", m1, [a / 2, 0, 0], [0, m1 * a ** 2 / 12, m1 * a ** 2 / 12])
b += link("rod", m2, [L / 2, 0, 0], [I_axial, I_perp, I_perp])
b += link("rocker", m3, [0, c / 2, 0], [m3 * c ** 2 / 12, 0, m3 * c ** 2 / 12])
b += link("ball2_c", 0, [0, 0, 0], [0, 0, 0]) + '  <link name="rod_end"/>\n'
b += rjoint("theta1", "revolute", "base", "crank", [0, 0, 0], [0, 0, 0], [0, 0, 1],
            '\n    <limit lower="-1.2" upper="1.5" effort="12" velocity="6.5"/>')
b += spherical(1, "crank", [a, 0, 0], mount1, "rod", "")
b += joint("rod_tip", "fixed", "rod", "rod_end", [L, 0, 0])
b += rjoint("theta3", "revolute", "base", "rocker", P, [0, 0, 0], [1, 0, 0],
            '\n    <limit lower="-2.5" upper="0.5" effort="0" velocity="4"/>')
b += spherical(2, "rocker", [0, c, 0], mount2, "ball2_c", '\n    <limit effort="0" velocity="20"/>')
open("rssr.urdf", "w").write(robot("rssr", b))
print("rssr: L =", repr(L), "I_perp =", repr(I_perp), "I_axial =", repr(I_axial))
