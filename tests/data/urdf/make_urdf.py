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
def fivebar(pin):
    b = bar("proximal1", m1, l1) + bar("distal1", m2, l2) + bar("proximal2", m1, l1) + bar("distal2", m2, l2)
    b += '  <link name="tip1"/>\n  <link name="tip2"/>\n'
    b += joint("theta1", "revolute", "base", "proximal1", [-d / 2, 0, 0])
    b += joint("theta2", "revolute", "base", "proximal2", [d / 2, 0, 0])
    b += joint("phi1", "continuous", "proximal1", "distal1", [l1, 0, 0])
    b += joint("phi2", "continuous", "proximal2", "distal2", [l1, 0, 0])
    b += joint("phi3" if pin else "tip1_frame", "continuous" if pin else "fixed", "distal1", "tip1", [l2, 0, 0])
    b += joint("tip2_frame", "fixed", "distal2", "tip2", [l2, 0, 0])
    return robot("fivebar_pin" if pin else "fivebar", b)

open("fivebar.urdf", "w").write(fivebar(False))
open("fivebar_pin.urdf", "w").write(fivebar(True))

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
