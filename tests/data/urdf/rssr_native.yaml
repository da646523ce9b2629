# The RSSR of rssr.urdf written natively (make_urdf.py's numbers): crank and
# rocker as coordinates, the rod a distance between the ball centres with
# its mass and perpendicular inertia (no spin coordinate, no axial inertia).
format: hybridyn-model 1
name: rssr_native
title: spatial RSSR four-bar, crank actuated
parameters:
  a: {value: 0.1, unit: m, source: crank}
  c: {value: 0.15, unit: m, source: rocker}
  L: {value: 0.19761260361910424, unit: m, source: "rod, the ball centres' distance at the design pose"}
  px: {value: 0.25, unit: m, source: rocker pivot}
  py: {value: 0.05, unit: m, source: rocker pivot}
  pz: {value: 0.2, unit: m, source: rocker pivot}
  m1: {value: 0.4, unit: kg, source: crank}
  m2: {value: 0.6, unit: kg, source: rod}
  m3: {value: 0.5, unit: kg, source: rocker}
  I2: {value: 0.0019675370554560604, unit: kg*m^2, source: "rod, m2 L^2/12 + m2 r^2/4 (a cylinder of radius 0.01 m)"}
  g: {value: 9.81, unit: m/s^2, source: standard gravity}
gravity: [0, 0, -g]
coordinates:
  - {name: theta1, unit: rad, reference: 0.6, actuated: {effort: tau_theta1, unit: N*m}}
  - {name: theta3, unit: rad, reference: -1.0}
frames:
  - {name: crank, parent: world, transforms: [{rot_z: theta1}]}
  - {name: rocker, parent: world, transforms: [{trans_x: px}, {trans_y: py}, {trans_z: pz}, {rot_x: theta3}]}
points:
  - {name: ball1, frame: crank, at: [a, 0, 0]}
  - {name: ball2, frame: rocker, at: [0, c, 0]}
bodies:
  - {name: crank_link, frame: crank, mass: m1, com: [a/2, 0, 0], inertia: {diag: [0, m1*a^2/12, m1*a^2/12]}, assumption: slender bar}
  - {name: rocker_link, frame: rocker, mass: m3, com: [0, c/2, 0], inertia: {diag: [m3*c^2/12, 0, m3*c^2/12]}, assumption: slender bar}
  - name: rod
    rod: {from: ball1, to: ball2, length: L}
    mass: m2
    com_from_start: L/2
    inertia_perpendicular: I2
constraints:
  - {name: rod_length, distance: {between: [ball1, ball2], value: L}}
# 4 links (ground, crank, rod, rocker), R R S U: 6 (4 - 4 - 1) + 1 + 1 + 3 + 2 = 1
# (a distance leaves out the rod's spin, so one ball counts as a universal joint).
mobility:
  space: 6
  links: 4
  joints: {R: 2, S: 1, U: 1}
