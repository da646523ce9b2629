# A planar four-bar linkage loaded by a spring-damper between a coupler point
# and the ground and driven by a crank torque, with an optional force on the
# coupler and torque on the rocker: the closed loop with force elements of
# issue 13. The load case follows the classic spring-loaded, torque-driven
# planar benchmark (Andrews' squeezing mechanism: a spring between a body
# point and the ground and a constant driving torque; E. Hairer, G. Wanner,
# "Solving Ordinary Differential Equations II", sect. VII.7), here on the
# geometry of the shipped four-bar (models/fourbar.yaml); the load values are
# this project's illustrative assumptions. Angles from the x axis,
# counter-clockwise about z; gravity along -y.
format: hybridyn-model 1
name: fourbar_spring
title: planar four-bar with a spring-damper to the ground and a crank torque
parameters:
  l0: {value: 0.3, range: "(0, inf)",  unit: m, source: "ground link (pivot distance), as models/fourbar.yaml"}
  l1: {value: 0.1, range: "(0, inf)",  unit: m, source: "crank, as models/fourbar.yaml"}
  l2: {value: 0.35, range: "(0, inf)", unit: m, source: "coupler, as models/fourbar.yaml"}
  l3: {value: 0.2, range: "(0, inf)",  unit: m, source: "rocker, as models/fourbar.yaml"}
  m1: {value: 0.5,  unit: kg, source: "crank mass, as models/fourbar.yaml"}
  m2: {value: 1.0,  unit: kg, source: "coupler mass, as models/fourbar.yaml"}
  m3: {value: 0.8,  unit: kg, source: "rocker mass, as models/fourbar.yaml"}
  g:  {value: 9.81, unit: m/s^2, source: "standard gravity"}
  xa: {value: 0.15, unit: m, source: "spring anchor on the ground, x", assumption: "illustrative value"}
  ya: {value: 0.35, unit: m, source: "spring anchor on the ground, y", assumption: "illustrative value"}
  ks: {value: 200, unit: N/m, source: "spring stiffness", assumption: "illustrative value"}
  ls: {value: 0.15, unit: m, source: "spring rest length", assumption: "illustrative value"}
  cs: {value: 2, unit: N*s/m, source: "spring damping", assumption: "illustrative value"}
  T0: {value: 0.5, unit: N*m, source: "constant driving torque on the crank", assumption: "illustrative value"}
  Ta: {value: 0, unit: N*m, source: "amplitude of a harmonic crank torque Ta sin(w t)", assumption: "none unless set"}
  w:  {value: 2, unit: rad/s, source: "frequency of the harmonic crank torque", assumption: "illustrative value"}
  Fx: {value: 0, unit: N, source: "force on the coupler tip, coupler x", assumption: "none unless set"}
  Fy: {value: 0, unit: N, source: "force on the coupler tip, coupler y", assumption: "none unless set"}
  Tr: {value: 0, unit: N*m, source: "torque on the rocker about world z", assumption: "none unless set"}
gravity: [0, -g, 0]
coordinates:
  - {name: theta1, unit: rad, reference: 1.5708, actuated: {effort: T1, unit: N*m}}
  - {name: theta2, unit: rad, reference: -1.27, note: relative to the crank}
  - {name: theta3, unit: rad, reference: 1.40}
frames:
  - {name: crank, parent: world, transforms: [{rot_z: theta1}]}
  - {name: coupler, parent: crank, dh: {alpha: 0, a: l1, theta: theta2, d: 0}}
  - {name: rocker, parent: world, dh: {alpha: 0, a: l0, theta: theta3, d: 0}}
points:
  - {name: coupler_end, frame: coupler, at: [l2, 0, 0]}
  - {name: rocker_end, frame: rocker, at: [l3, 0, 0]}
  - {name: coupler_mid, frame: coupler, at: [l2/2, 0, 0]}
  - {name: anchor, frame: world, at: [xa, ya, 0]}
bodies:
  - {name: crank_link, frame: crank, mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}, assumption: slender bar}
  - {name: coupler_link, frame: coupler, mass: m2, com: [l2/2, 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}, assumption: slender bar}
  - {name: rocker_link, frame: rocker, mass: m3, com: [l3/2, 0, 0], inertia: {diag: [0, m3*l3^2/12, m3*l3^2/12]}, assumption: slender bar}
constraints:
  - {name: loop, coincident: {points: [coupler_end, rocker_end], components: [x, y]}}
forces:
  - {name: spring, spring: {between: [anchor, coupler_mid], stiffness: ks, rest_length: ls, damping: cs}}
  - {name: drive, generalized: {coordinate: theta1, value: T0 + Ta*sin(w*t)}}
  - {name: tip_load, point_force: {point: coupler_end, value: [Fx, Fy, 0], in: coupler}}
  - {name: rocker_torque, body_torque: {frame: rocker, value: [0, 0, Tr], in: world}}
mobility:
  space: 3
  links: 4
  joints: {R: 4}
