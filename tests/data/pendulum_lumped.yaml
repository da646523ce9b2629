# Test data, not a shipped model: the double pendulum of models/pendulum.yaml
# with a payload mp at the tip of rod 2, lumped with the rod into one body
# whose centre of mass is the mass-weighted mean, l2 (m2/2 + mp) / (m2 + mp).
# With m2 = mp = 0 that is 0/0: the rules (masses >= 0, a finite inertia)
# pass, and the mass matrix would be NaN; the model refuses it (test
# expect_error.nan_dynamics_refused).
format: hybridyn-model 1
name: pendulum_lumped
title: planar double pendulum with a payload lumped into rod 2
parameters:
  l1: {value: 0.5, range: "(0, inf)", unit: m}
  l2: {value: 0.4, range: "(0, inf)", unit: m}
  m1: {value: 1.0, unit: kg}
  m2: {value: 0.7, unit: kg}
  mp: {value: 0.3, unit: kg}
  g:  {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
coordinates:
  - {name: theta1, unit: rad, reference: -1.2, actuated: {effort: T1, unit: N*m}}
  - {name: theta2, unit: rad, reference: 0.5, actuated: {effort: T2, unit: N*m}}
frames:
  - {name: rod1, parent: world, transforms: [{rot_z: theta1}]}
  - {name: rod2, parent: rod1, dh: {alpha: 0, a: l1, theta: theta2, d: 0}}
points:
  - {name: tip, frame: rod2, at: [l2, 0, 0]}
bodies:
  - {name: rod1_body, frame: rod1, mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}}
  - {name: rod2_payload, frame: rod2, mass: m2 + mp, com: ["l2*(m2/2 + mp)/(m2 + mp)", 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}}
constraints: []
mobility:
  space: 3
  links: 3
  joints: {R: 2}
