# A model written by a new user from models/README.md alone (a trial of the
# tool, not one of the shipped models): the tests use it for a robot the
# features were not designed on. rrr3_wrist_type_ii.csv holds its actuated
# coordinates along a platform motion (px = 0.05, py = 0, phi from -60 to
# -10 deg in 1 s, by the user's own inverse kinematics) that crosses a
# forward (type II) singularity at t = 0.4675 (det J_p changes sign there).
# Planar 3-RRR parallel manipulator with a 1-R wrist on the platform (hybrid).
# Base joints A_k at radius Rb, angles 90, 210, 330 deg; platform joints C_k at
# radius rp in the platform frame at the same angles. Each leg: actuated base
# revolute theta_k (absolute), passive elbow psi_k (relative), distal link pinned
# to the platform at C_k (coincident x, y). Vertical plane, gravity -y.
format: hybridyn-model 1
name: rrr3_wrist
title: planar 3-RRR with a revolute wrist
parameters:
  Rb: {value: 0.5, range: "(0, inf)", unit: m}
  rp: {value: 0.1, range: "(0, inf)", unit: m}
  l1: {value: 0.3, range: "(0, inf)", unit: m}
  l2: {value: 0.3, range: "(0, inf)", unit: m}
  lw: {value: 0.1, range: "(0, inf)", unit: m}
  m1: {value: 1.0, unit: kg}
  m2: {value: 0.8, unit: kg}
  mp: {value: 2.0, unit: kg}
  mw: {value: 0.3, unit: kg}
  g:  {value: 9.81, unit: m/s^2}
  ks: {value: 50, unit: N/m}
  ls: {value: 0.2, unit: m}
  cs: {value: 1.0, unit: N*s/m}
  be: {value: 0.05, unit: N*m*s/rad}
gravity: [0, -g, 0]
coordinates:
  - {name: px, unit: m, reference: 0}
  - {name: py, unit: m, reference: 0}
  - {name: phi, unit: rad, reference: 0}
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "theta{k}", unit: rad, reference: "-0.7297276562269664 + 2*pi/3*({k}-1)", actuated: {effort: "T{k}", unit: N*m}}
      - {name: "psi{k}", unit: rad, reference: -1.682137341135861}
  - {name: qw, unit: rad, reference: 0, actuated: {effort: Tw, unit: N*m}}
frames:
  - {name: platform, parent: world, transforms: [{trans_x: px}, {trans_y: py}, {rot_z: phi}]}
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "prox{k}", parent: world, transforms: [{trans_x: "Rb*cos(pi/2 + 2*pi/3*({k}-1))"}, {trans_y: "Rb*sin(pi/2 + 2*pi/3*({k}-1))"}, {rot_z: "theta{k}"}]}
      - {name: "dist{k}", parent: "prox{k}", dh: {alpha: 0, a: l1, theta: "psi{k}", d: 0}}
  - {name: wrist, parent: platform, transforms: [{rot_z: qw}]}
  - {name: tool, parent: wrist, transforms: [{trans_x: lw}]}
points:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "C{k}", frame: platform, at: ["rp*cos(pi/2 + 2*pi/3*({k}-1))", "rp*sin(pi/2 + 2*pi/3*({k}-1))", 0]}
      - {name: "D{k}", frame: "dist{k}", at: [l2, 0, 0]}
  - {name: tip, frame: wrist, at: [lw, 0, 0]}
  - {name: anchor, frame: world, at: [0, 0.3, 0]}
bodies:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "prox_link{k}", frame: "prox{k}", mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}}
      - {name: "dist_link{k}", frame: "dist{k}", mass: m2, com: [l2/2, 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}}
  - {name: plate, frame: platform, mass: mp, com: [0, 0, 0], inertia: {diag: [mp*rp^2/8, mp*rp^2/8, mp*rp^2/4]}, assumption: "equilateral triangular plate"}
  - {name: wrist_link, frame: wrist, mass: mw, com: [lw/2, 0, 0], inertia: {diag: [0, mw*lw^2/12, mw*lw^2/12]}}
constraints:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "leg{k}", coincident: {points: ["D{k}", "C{k}"], components: [x, y]}}
forces:
  - {name: spring, spring: {between: [anchor, tip], stiffness: ks, rest_length: ls, damping: cs}}
  - {name: elbow_damper, generalized: {coordinate: psi1, value: -be*psi1_dot}}
outputs:
  jacobians: [tool, platform]
  tool: tool
# Planar: base + 3 prox + 3 dist + platform + wrist = 9 links; 10 R joints.
# 3 (9 - 10 - 1) + 10 = 4.
mobility: {space: 3, links: 9, joints: {R: 10}}
