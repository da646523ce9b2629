# A planar 2R arm (link lengths l1, l2) with its tool at the tip of link 2
# and a passive link 3 hanging beyond it (a reviewer's model): the tool
# frame does not see q3. Used by the output's inverse (type I) test
# (tests/CMakeLists.txt, singular_passive_joint_beyond_the_tool).
format: hybridyn-model 1
name: arm2r_pend
title: planar 2R arm with tool at the tip
parameters:
  l1: {value: 0.5, range: "(0, inf)", unit: m}
  l2: {value: 0.3, range: "(0, inf)", unit: m}
  l3: {value: 0.2, range: "(0, inf)", unit: m}
  m1: {value: 1.0, unit: kg}
  m2: {value: 0.7, unit: kg}
  g:  {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
coordinates:
  - {name: q1, unit: rad, reference: 0.3, actuated: {effort: T1, unit: N*m}}
  - {name: q2, unit: rad, reference: 0.8, actuated: {effort: T2, unit: N*m}}
  - {name: q3, unit: rad, reference: 0.4}
frames:
  - {name: link1, parent: world, transforms: [{rot_z: q1}]}
  - {name: link2, parent: link1, dh: {alpha: 0, a: l1, theta: q2, d: 0}}
  - {name: link3, parent: link2, dh: {alpha: 0, a: l2, theta: q3, d: 0}}
  - {name: tip, parent: link2, transforms: [{trans_x: l2}]}
bodies:
  - {name: b1, frame: link1, mass: m1, com: [0.25, 0, 0], inertia: {diag: [0, 0.02, 0.02]}}
  - {name: b2, frame: link2, mass: m2, com: [0.15, 0, 0], inertia: {diag: [0, 0.005, 0.005]}}
  - {name: b3, frame: link3, mass: 0.3, com: [0.1, 0, 0], inertia: {diag: [0, 0.001, 0.001]}}
constraints: []
mobility:
  space: 3
  links: 4
  joints: {R: 3}
outputs:
  tool: tip
