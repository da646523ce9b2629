# Test data, not a shipped model: a 2-PRR "biglide" (two carriages on the x
# rail, force-driven, each with a passive revolute and a link; the links meet
# at a pin) whose reference values are a user's slip: a1 = -60 deg with
# a2 = 120 deg. Gauss-Newton from there lands on the stretched pose (both
# links along the rail), 2e-5 of sigma_min/sigma_max from a forward
# singularity, and outside a1's limits; info says both (test
# cli.info_reference_near_singular). From a user's trial of a biglide with a
# wrist.
format: hybridyn-model 1
name: biglide_stretched
title: 2-PRR biglide, reference values next to the stretched pose
parameters:
  L1: {value: 0.4, range: "(0, inf)", unit: m}
  L2: {value: 0.4, range: "(0, inf)", unit: m}
  ms: {value: 1.5, unit: kg}
  m1: {value: 0.6, unit: kg}
  g:  {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
coordinates:
  - {name: s1, unit: m, reference: -0.2, actuated: {effort: F1, unit: N}}
  - {name: a1, unit: rad, reference: -1.0472, limits: {lower: -1.5, upper: -0.5}}
  - {name: s2, unit: m, reference: 0.2, actuated: {effort: F2, unit: N}}
  - {name: a2, unit: rad, reference: 2.0944}
frames:
  - {name: cart1, parent: world, transforms: [{trans_x: s1}]}
  - {name: link1, parent: cart1, transforms: [{rot_z: a1}]}
  - {name: cart2, parent: world, transforms: [{trans_x: s2}]}
  - {name: link2, parent: cart2, transforms: [{rot_z: a2}]}
points:
  - {name: P1, frame: link1, at: [L1, 0, 0]}
  - {name: P2, frame: link2, at: [L2, 0, 0]}
bodies:
  - {name: carriage1, frame: cart1, mass: ms, com: [0, 0, 0], inertia: zero}
  - {name: carriage2, frame: cart2, mass: ms, com: [0, 0, 0], inertia: zero}
  - {name: link1_b, frame: link1, mass: m1, com: [L1/2, 0, 0], inertia: {diag: [0, m1*L1^2/12, m1*L1^2/12]}}
  - {name: link2_b, frame: link2, mass: m1, com: [L2/2, 0, 0], inertia: {diag: [0, m1*L2^2/12, m1*L2^2/12]}}
constraints:
  - {name: pin, coincident: {points: [P1, P2], components: [x, y]}}
mobility:
  space: 3
  links: 5
  joints: {R: 3, P: 2}  # the pin is the third revolute
