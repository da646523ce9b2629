# Planar 3-RPR parallel manipulator in a vertical plane (x horizontal, y up),
# written by a helper trying the tool as a new user (its static efforts were
# checked against virtual work by hand); here a test input: a floating body
# with two translations (x, y) and one rotation.
# Each leg: base revolute theta_k at A_k, actuated prismatic d_k, platform
# revolute at B_k (closed by a coincident constraint of the leg tip and B_k).
format: hybridyn-model 1
name: rpr3
title: planar 3-RPR, vertical plane
parameters:
  a1x: {value: -0.5, unit: m}
  a1y: {value: 0.0, unit: m}
  a2x: {value: 0.5, unit: m}
  a2y: {value: 0.0, unit: m}
  a3x: {value: 0.0, unit: m}
  a3y: {value: 0.8, unit: m}
  b1x: {value: -0.1, unit: m}
  b1y: {value: -0.06, unit: m}
  b2x: {value: 0.1, unit: m}
  b2y: {value: -0.06, unit: m}
  b3x: {value: 0.0, unit: m}
  b3y: {value: 0.1, unit: m}
  m_pl: {value: 2.0, unit: kg}
  I_pl: {value: 0.01, unit: kg*m^2}
  m_c: {value: 0.5, unit: kg, source: "cylinder of each leg, rigid with the base revolute"}
  l_c: {value: 0.2, range: "(0, inf)", unit: m}
  m_r: {value: 0.3, unit: kg, source: "piston rod of each leg, rigid with the slider"}
  l_r: {value: 0.2, range: "(0, inf)", unit: m}
  g: {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
coordinates:
  - {name: x, unit: m, reference: 0.02}
  - {name: y, unit: m, reference: 0.35}
  - {name: phi, unit: rad, reference: 0.1}
  - {name: theta1, unit: rad, reference: 0.5814650403956079}
  - {name: theta2, unit: rad, reference: 2.4657529817644215}
  - {name: theta3, unit: rad, reference: -1.5422258712978376}
  - {name: d1, unit: m, reference: 0.5103632607299358, actuated: {effort: F1, unit: N}}
  - {name: d2, unit: m, reference: 0.48002849869362246, actuated: {effort: F2, unit: N}}
  - {name: d3, unit: m, reference: 0.3506426834519586, actuated: {effort: F3, unit: N}}
frames:
  - {name: platform, parent: world, transforms: [{trans_x: x}, {trans_y: y}, {rot_z: phi}]}
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "leg{k}", parent: world, transforms: [{trans_x: "a{k}x"}, {trans_y: "a{k}y"}, {rot_z: "theta{k}"}]}
      - {name: "slider{k}", parent: "leg{k}", transforms: [{trans_x: "d{k}"}]}
points:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "A{k}", frame: world, at: ["a{k}x", "a{k}y", 0]}
      - {name: "B{k}", frame: platform, at: ["b{k}x", "b{k}y", 0]}
      - {name: "E{k}", frame: "slider{k}", at: [0, 0, 0]}
derived:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "psi{k}", unit: rad, angle: {frame: "slider{k}", axis: x, toward: {frame: platform, axis: x}}}
bodies:
  - {name: plate, frame: platform, mass: m_pl, com: [0, 0, 0], inertia: {diag: [I_pl/2, I_pl/2, I_pl]}}
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "cyl{k}", frame: "leg{k}", mass: m_c, com: [l_c/2, 0, 0], inertia: {diag: [0, m_c*l_c^2/12, m_c*l_c^2/12]}}
      - {name: "rod{k}", frame: "slider{k}", mass: m_r, com: [-l_r/2, 0, 0], inertia: {diag: [0, m_r*l_r^2/12, m_r*l_r^2/12]}}
constraints:
  - foreach: {k: [1, 2, 3]}
    do:
      - {name: "loop{k}", coincident: {points: ["E{k}", "B{k}"], components: [x, y]}}
outputs:
  jacobians: [platform]
  tool: platform
# planar: base, platform, 2 per leg = 8 links; 6 R, 3 P: 3 (8 - 9 - 1) + 9 = 3
mobility:
  space: 3
  links: 8
  joints: {R: 6, P: 3}
