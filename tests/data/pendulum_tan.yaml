# Test data, not a shipped model: the double pendulum of models/pendulum.yaml
# with its second joint moved along rod 1 by 0.01 tan(theta1) (m), so that the
# generated code has a tan beside the sin and cos of one angle (the lane-wise
# form pairs only sin with cos; test cli.verify_tan_beside_sincos).
#
# A planar double pendulum of two uniform slender rods in the vertical x-y
# plane (gravity along -y), the smallest underactuated open chain: joint 1
# (base, theta1) is driven by torque T1, joint 2 (elbow, theta2, relative to
# rod 1) is passive. So nu = 1 < nq = 2: there are fewer motors than
# coordinates, and no constraints to take up the difference; a motion exists
# only where tau_2 = 0 (the Acrobot/Pendubot class). Angles are measured from
# the x axis, counter-clockwise about z.
format: hybridyn-model 1
name: pendulum_tan
title: planar double pendulum, base joint actuated, elbow passive
parameters:
  l1: {value: 0.5, range: "(0, inf)", unit: m, source: "rod 1 length", assumption: "illustrative value"}
  l2: {value: 0.4, range: "(0, inf)", unit: m, source: "rod 2 length", assumption: "illustrative value"}
  m1: {value: 1.0, unit: kg, source: "rod 1 mass", assumption: "illustrative value"}
  m2: {value: 0.7, unit: kg, source: "rod 2 mass", assumption: "illustrative value"}
  g:  {value: 9.81, unit: m/s^2, source: "standard gravity"}
gravity: [0, -g, 0]
coordinates:
  - {name: theta1, unit: rad, reference: -1.2, actuated: {effort: T1, unit: N*m}}
  - {name: theta2, unit: rad, reference: 0.5, note: "relative to rod 1; passive (no motor)"}
frames:
  - {name: rod1, parent: world, transforms: [{rot_z: theta1}, {trans_x: "0.01*tan(theta1)"}]}
  - {name: rod2, parent: rod1, dh: {alpha: 0, a: l1, theta: theta2, d: 0}}
points:
  - {name: tip, frame: rod2, at: [l2, 0, 0]}
bodies:
  - {name: rod1_body, frame: rod1, mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}, assumption: "uniform slender rod"}
  - {name: rod2_body, frame: rod2, mass: m2, com: [l2/2, 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}, assumption: "uniform slender rod"}
# An open chain: no loop closes.
constraints: []
# Gruebler (planar): 3 (3 - 2 - 1) + 2 = 2 (base and two rods, two R joints).
mobility:
  space: 3
  links: 3
  joints: {R: 2}
