# Review model: a branched tree like a pair of legs. A prismatic pelvis lift,
# ball hips and ankles written as revolutes through massless frames, a knee,
# a torso turned by an expression of two coordinates, an arm whose rotation
# and shift both depend on its coordinate (and on z), parameter-expression
# and zero steps, a frame without steps, a body on world, bodies of zero
# mass, of zero inertia, of zero mass with inertia, a spring, gravity along x.
format: hybridyn-model 1
name: legtree
title: review - two legs with ball hips, prismatic pelvis, gravity along x
parameters:
  g: {value: 9.81, unit: m/s^2}
  lt: {value: 0.42, unit: m}
  ls: {value: 0.40, unit: m}
  mt: {value: 7.0, unit: kg}
  ms: {value: 3.2, unit: kg}
  mf: {value: 1.1, unit: kg}
  w: {value: 0.09, unit: m}
  m0: {value: 0, unit: kg}
  ks: {value: 120, unit: N/m}
gravity: [-g, 0, 0]
coordinates:
  - {name: z, unit: m, reference: 0.9, actuated: {effort: Fz, unit: N}}
  - foreach: {k: [1, 2]}
    do:
      - {name: "hz{k}", unit: rad, reference: 0.1}
      - {name: "hx{k}", unit: rad, reference: -0.2}
      - {name: "hy{k}", unit: rad, reference: 0.3}
      - {name: "kn{k}", unit: rad, reference: 0.5}
      - {name: "ay{k}", unit: rad, reference: -0.2}
      - {name: "ax{k}", unit: rad, reference: 0.05}
  - {name: qa, unit: rad, reference: 0.4}
frames:
  - {name: pelvis, parent: world, transforms: [{trans_z: z}, {rot_x: 0}, {rot_y: "pi/2 - 1.4"}, {trans_x: "0*lt"}]}
  - {name: pelvis_copy, parent: pelvis, transforms: []}
  - foreach: {k: [1, 2]}
    do:
      - {name: "hip{k}_z", parent: pelvis_copy, transforms: [{trans_y: "w*(3 - 2*{k})"}, {rot_z: "hz{k}"}]}
      - {name: "hip{k}_x", parent: "hip{k}_z", transforms: [{rot_x: "hx{k}"}]}
      - {name: "thigh{k}", parent: "hip{k}_x", transforms: [{rot_y: "hy{k}"}]}
      - {name: "shin{k}", parent: "thigh{k}", transforms: [{trans_z: "-lt"}, {rot_y: "kn{k}"}]}
      - {name: "ankle{k}", parent: "shin{k}", transforms: [{trans_z: -ls}, {rot_y: "ay{k}"}]}
      - {name: "foot{k}", parent: "ankle{k}", transforms: [{rot_x: "ax{k}"}, {trans_x: 0.05}]}
  - {name: torso, parent: pelvis, transforms: [{rot_z: "0.5*(hz1 - hz2)"}, {trans_z: 0.2}, {rot_x: "qa*z"}]}
  - {name: arm_f, parent: torso, dh: {alpha: "pi/2", a: 0.1, theta: qa, d: "0.05*qa"}}
points:
  - {name: anchor, frame: pelvis, at: [0, 0, 0.3]}
  - {name: toe1, frame: foot1, at: [0.1, 0, 0]}
bodies:
  - {name: base, frame: world, mass: 5, com: [1, 2, 3], inertia: {diag: [1, 1, 1]}}
  - {name: pelvis_b, frame: pelvis, mass: 10, com: [0.01, 0, 0.05], inertia: {matrix: [[0.1, 0.01, -0.02], [0.01, 0.12, 0.005], [-0.02, 0.005, 0.09]]}}
  - {name: pelvis_extra, frame: pelvis_copy, mass: 0.5, com: [0.01, 0.02, 0.03], inertia: {diag: [0.002, 0.003, 0.004]}}
  - foreach: {k: [1, 2]}
    do:
      - {name: "hipz{k}_b", frame: "hip{k}_z", mass: m0, com: [0, 0, 0], inertia: zero}
      - {name: "hipx{k}_rotor", frame: "hip{k}_x", mass: 0, com: [0, 0, 0], inertia: {diag: [0.001, 0.001, 0.0015]}}
      - {name: "thigh{k}_b", frame: "thigh{k}", mass: mt, com: [0.02, "0.01*(3 - 2*{k})", "-lt/2"], inertia: {diag: ["mt*lt^2/12", "mt*lt^2/12", 0.02]}}
      - {name: "shin{k}_b", frame: "shin{k}", mass: ms, com: [0.01, 0.005, "-ls/2"], inertia: {diag: ["ms*ls^2/12", "ms*ls^2/12", 0.01]}}
      - {name: "foot{k}_b", frame: "foot{k}", mass: mf, com: [0.03, 0, -0.02], inertia: zero}
  - {name: torso_b, frame: torso, mass: 15, com: [0, 0, 0.25], inertia: {diag: [0.4, 0.3, 0.2]}}
  - {name: arm_b, frame: arm_f, mass: 2, com: [0.15, 0.01, 0], inertia: {diag: [0.001, 0.02, 0.02]}}
constraints: []
forces:
  - {name: lift_spring, spring: {between: [anchor, toe1], stiffness: ks, rest_length: 0.8, damping: 2}}
mobility:
  space: 6
  links: 15
  joints: {P: 1, R: 13}
