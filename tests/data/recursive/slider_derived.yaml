# Review model: a slider-crank closed by a coincident pin, the pin's passive
# angle a derived angle that turns two further frames (one by the derived
# angle alone, one by the derived angle plus a coordinate, tilted out of the
# plane), a shift and a turn that are nonlinear in a derived angle and the
# coordinates, gravity along +x, a prismatic slider coordinate.
format: hybridyn-model 1
name: slider_derived
title: review - slider-crank with a derived angle driving bodies
parameters:
  l1: {value: 0.12, unit: m}
  l2: {value: 0.40, unit: m}
  m1: {value: 0.6, unit: kg}
  m2: {value: 1.2, unit: kg}
  m3: {value: 2.0, unit: kg}
  m4: {value: 0.7, unit: kg}
  g: {value: 9.81, unit: m/s^2}
gravity: [g, 0, 0]
coordinates:
  - {name: th1, unit: rad, reference: 0.8, actuated: {effort: T1, unit: N*m}}
  - {name: th2, unit: rad, reference: -0.9}
  - {name: s, unit: m, reference: 0.48}
frames:
  - {name: crank, parent: world, transforms: [{rot_z: th1}]}
  - {name: rod, parent: crank, transforms: [{trans_x: l1}, {rot_z: th2}]}
  - {name: slider, parent: world, transforms: [{trans_x: s}]}
  - {name: pin, parent: slider, transforms: [{rot_z: th4}]}
  - {name: flap, parent: pin, transforms: [{trans_x: 0.05}, {rot_x: 0.3}, {rot_z: "th4 + 0.5*th1"}, {trans_y: 0.02}]}
  - {name: bob, parent: flap, transforms: [{trans_y: "0.05*sin(th1) + 0.1*th4 + s"}, {rot_y: "atan2(sin(th2), 2 + cos(s))"}]}
points:
  - {name: rod_end, frame: rod, at: [l2, 0, 0]}
  - {name: slider_o, frame: slider, at: [0, 0, 0]}
derived:
  - {name: th4, unit: rad, angle: {frame: slider, axis: x, toward: {frame: rod, axis: -x}}}
bodies:
  - {name: crank_b, frame: crank, mass: m1, com: ["l1/2", 0, 0], inertia: {diag: [0, "m1*l1^2/12", "m1*l1^2/12"]}}
  - {name: rod_b, frame: rod, mass: m2, com: ["l2/2", 0.01, 0], inertia: {diag: [0.0005, "m2*l2^2/12", "m2*l2^2/12"]}}
  - {name: slider_b, frame: slider, mass: m3, com: [0, 0, 0], inertia: zero}
  - {name: pin_b, frame: pin, mass: m4, com: [0.08, 0.01, 0.02], inertia: {matrix: [[0.002, 0.0003, 0], [0.0003, 0.003, 0.0001], [0, 0.0001, 0.004]]}}
  - {name: flap_b, frame: flap, mass: 0.3, com: [0.02, 0.03, -0.01], inertia: {diag: [0.001, 0.0015, 0.002]}}
  - {name: bob_b, frame: bob, mass: 0.4, com: [0.01, 0, 0.03], inertia: {matrix: [[0.001, 0.0002, 0.0001], [0.0002, 0.002, -0.0003], [0.0001, -0.0003, 0.0025]]}}
constraints:
  - {name: loop, coincident: {points: [rod_end, slider_o], components: [x, y]}}
mobility:
  space: 3
  links: 4
  joints: {R: 3, P: 1}
