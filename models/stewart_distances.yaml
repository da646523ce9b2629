# The Gough-Stewart 6-UPS platform of stewart_ups.yaml (SimMechanics demo
# geometry) with each leg written as one variable-length distance: the leg's
# length l_k is a coordinate, and the constraint |A_k P_k| = l_k stands for the
# U joint, the prismatic joint and the S joint together. The legs carry no
# mass; stewart_ups.yaml with m_cyl = m_pis = 0 is the same machine, and the
# tests check that both give the same forces. 6 + 6 = 12 coordinates, 6
# constraints, mobility 6. The angles are written as expressions of degrees.
format: hybridyn-model 1
name: stewart_distances
title: Gough-Stewart 6-UPS platform (6-6), SimMechanics demo geometry, massless legs as variable-length distances
source: "MathWorks SimMechanics Stewart platform demo (controls case study), geometry and inertia script and inertiaCylinder.m, (c) 2002-2003 The MathWorks"

parameters:
  r_b:     {value: 3.0, range: "(0, inf)", unit: m, source: "demo: radius_b = 3.0, base joint circle"}
  r_t:     {value: 1.0, range: "(0, inf)", unit: m, source: "demo: radius_t = 1.0, platform joint circle"}
  alpha_b: {value: "2.5*pi/180", range: "[0, 1.0471975511965976)", unit: rad, source: "demo: alpha_b = 2.5 deg, +- offset from the 120 deg spacing on the base"}
  alpha_t: {value: "10*pi/180", range: "[0, 1.0471975511965976)", unit: rad, source: "demo: alpha_t = 10 deg, +- offset from the 120 deg spacing on the platform (pairs turned by 60 deg)"}
  t_top:   {value: 0.05, range: "[0, inf)", unit: m, source: "demo: top_thickness = 0.05"}
  rho:     {value: "76e3/9.81", range: "[0, inf)", unit: kg/m^3, source: "demo: density = 76e3/9.81 (steel weight density / g)"}
  m_top:   {value: "pi*r_t^2*t_top*rho", range: "[0, inf)", unit: kg, source: "demo: top plate, solid cylinder radius r_t, thickness t_top"}
  g:       {value: 9.81, unit: m/s^2, source: "demo: gravity along -z (z up from the base)", assumption: "g = 9.81 along -z"}

gravity: [0, 0, -g]

# Platform pose (R = Ry(alpha) Rx(beta) Rz(gamma), as in stewart_ups.yaml),
# then the six leg lengths. Reference: the demo's home pose, 2 m up, level,
# all six legs 3.1538 m long.
coordinates:
  - {name: qx, unit: m, reference: 0}
  - {name: qy, unit: m, reference: 0}
  - {name: qz, unit: m, reference: 2.0}
  - {name: alpha, unit: rad, reference: 0}
  - {name: beta, unit: rad, reference: 0}
  - {name: gamma, unit: rad, reference: 0}
  - {name: l1, unit: m, reference: 3.153800683985283, actuated: {effort: F1, unit: N}}
  - {name: l2, unit: m, reference: 3.153800683985283, actuated: {effort: F2, unit: N}}
  - {name: l3, unit: m, reference: 3.153800683985283, actuated: {effort: F3, unit: N}}
  - {name: l4, unit: m, reference: 3.153800683985283, actuated: {effort: F4, unit: N}}
  - {name: l5, unit: m, reference: 3.153800683985283, actuated: {effort: F5, unit: N}}
  - {name: l6, unit: m, reference: 3.153800683985283, actuated: {effort: F6, unit: N}}

# Joint positions as in stewart_ups.yaml (the demo's numbering).
frames:
  - name: platform
    parent: world
    transforms: [{trans_x: qx}, {trans_y: qy}, {trans_z: qz}, {rot_y: alpha}, {rot_x: beta}, {rot_z: gamma}]

points:
  - foreach: {k: [1, 3, 5]}
    do:
      - {name: "A{k}", frame: world, at: ["r_b*cos(2*pi/3*({k}-1)/2 - alpha_b)", "r_b*sin(2*pi/3*({k}-1)/2 - alpha_b)", 0], note: "U joint centre on the base"}
      - {name: "P{k}", frame: platform, at: ["r_t*cos(2*pi/3*({k}-1)/2 - pi/3 + alpha_t)", "r_t*sin(2*pi/3*({k}-1)/2 - pi/3 + alpha_t)", 0], note: "S joint centre on the platform"}
  - foreach: {k: [2, 4, 6]}
    do:
      - {name: "A{k}", frame: world, at: ["r_b*cos(2*pi/3*({k}-2)/2 + alpha_b)", "r_b*sin(2*pi/3*({k}-2)/2 + alpha_b)", 0], note: "U joint centre on the base"}
      - {name: "P{k}", frame: platform, at: ["r_t*cos(2*pi/3*({k}-2)/2 + pi/3 - alpha_t)", "r_t*sin(2*pi/3*({k}-2)/2 + pi/3 - alpha_t)", 0], note: "S joint centre on the platform"}

bodies:
  - name: top_plate
    frame: platform
    mass: m_top
    com: [0, 0, 0]
    inertia: {diag: ["m_top*(3*r_t^2 + t_top^2)/12", "m_top*(3*r_t^2 + t_top^2)/12", "m_top*r_t^2/2"]}
    assumption: "demo's inertiaCylinder for a solid disc; its centre of mass taken in the plane of the platform joints"

# Each leg: the distance between its joints is its length coordinate.
constraints:
  - foreach: {k: [1, 2, 3, 4, 5, 6]}
    do:
      - {name: "leg{k}", distance: {between: ["A{k}", "P{k}"], value: "l{k}"}}

outputs:
  jacobians: [platform]
  tool: platform

# Grübler-Kutzbach with each leg a UPS chain: base, platform and 2 bodies per
# leg = 14 links; 6 U, 6 P, 6 S: 6 (14 - 18 - 1) + 12 + 6 + 18 = 6. (The legs'
# idle spin about their own axes does not appear here: a distance leaves it out.)
mobility:
  space: 6
  links: 14
  joints: {U: 6, P: 6, S: 6}
