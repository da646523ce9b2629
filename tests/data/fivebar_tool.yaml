# The shipped five-bar (models/fivebar.yaml) with its end point named as the
# output: a frame 'end' at P1 on the left distal link, outputs: {tool: end}.
# The tests use it for the output's inverse (type I) test (singular
# --tool-output position): the end point still while a motor moves, where a
# leg is stretched or folded (its proximal and distal links in line).

# A planar five-bar linkage (5R symmetrical parallel mechanism): two base
# joints actuated (T1, T2), two passive elbows, the two distal links pinned
# together at the end-effector point P. Closed by one `coincident`
# constraint (x, y) between the ends of the two distal links.
# Mechanism and notation (base half-distance r3, proximal r1, distal r2,
# working modes): X.-J. Liu, J. Wang, G. Pritschow, "Kinematics, singularity
# and workspace of planar 5R symmetrical parallel mechanisms", Mechanism and
# Machine Theory 41(2):145-169, 2006. The numbers below are this project's
# choice of a symmetric geometry inside that paper's design space (distal
# longer than proximal, base shorter than both), not values printed there.
format: hybridyn-model 1
name: fivebar_tool
title: planar five-bar linkage (5R), both base joints actuated
source: "Liu, Wang, Pritschow, Mech. Mach. Theory 41 (2006) 145-169 (mechanism, symmetric 5R); geometry and masses: project assumption"
parameters:
  d:  {value: 0.2, range: "(0, inf)", unit: m, source: "base distance A1A2 = 2 r3 (Liu et al. 2006 notation)", assumption: "value chosen by the project"}
  l1: {value: 0.2, range: "(0, inf)", unit: m, source: "proximal (actuated) links, r1 in Liu et al. 2006", assumption: "value chosen by the project"}
  l2: {value: 0.3, range: "(0, inf)", unit: m, source: "distal links, r2 in Liu et al. 2006", assumption: "value chosen by the project"}
  m1: {value: 0.3, unit: kg, source: "mass of each proximal link", assumption: "value chosen by the project"}
  m2: {value: 0.4, unit: kg, source: "mass of each distal link", assumption: "value chosen by the project"}
  g:  {value: 9.81, unit: m/s^2, source: "standard gravity"}
# Mounted in a vertical plane (gravity along -y) so that gravity enters the efforts.
gravity: [0, -g, 0]
# Reference: end effector at (0, 0.3) m in the working mode with both elbows
# outward (left elbow left of A1, right elbow right of A2): no singularity
# there (elbow angles about -+104 deg, distal links not aligned). Given to full
# precision so the generator takes no Gauss-Newton step (its last bits are not
# reproducible from run to run; an assembled input stays as written).
coordinates:
  - {name: theta1, unit: rad, reference: 2.4134643185088205, actuated: {effort: T1, unit: N*m}, note: "left proximal link, absolute angle at A1 = (-d/2, 0)"}
  - {name: theta2, unit: rad, reference: 0.7281283350809726, actuated: {effort: T2, unit: N*m}, note: "right proximal link, absolute angle at A2 = (d/2, 0)"}
  - {name: phi1, unit: rad, reference: -1.8234765819369751, note: "left elbow B1, distal relative to proximal"}
  - {name: phi2, unit: rad, reference: 1.8234765819369754, note: "right elbow B2, distal relative to proximal"}
frames:
  - {name: proximal1, parent: world, transforms: [{trans_x: -d/2}, {rot_z: theta1}]}
  - {name: distal1, parent: proximal1, dh: {alpha: 0, a: l1, theta: phi1, d: 0}}
  - {name: proximal2, parent: world, transforms: [{trans_x: d/2}, {rot_z: theta2}]}
  - {name: distal2, parent: proximal2, dh: {alpha: 0, a: l1, theta: phi2, d: 0}}
  - {name: end, parent: distal1, transforms: [{trans_x: l2}]}
points:
  - {name: P1, frame: distal1, at: [l2, 0, 0], note: "end of the left distal link"}
  - {name: P2, frame: distal2, at: [l2, 0, 0], note: "end of the right distal link"}
derived:
  - {name: phi3, unit: rad, angle: {frame: distal1, axis: x, toward: {frame: distal2, axis: x}}, note: "pivot at P between the distal links"}
bodies:
  - {name: proximal_link1, frame: proximal1, mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}, assumption: slender bar}
  - {name: distal_link1, frame: distal1, mass: m2, com: [l2/2, 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}, assumption: slender bar}
  - {name: proximal_link2, frame: proximal2, mass: m1, com: [l1/2, 0, 0], inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}, assumption: slender bar}
  - {name: distal_link2, frame: distal2, mass: m2, com: [l2/2, 0, 0], inertia: {diag: [0, m2*l2^2/12, m2*l2^2/12]}, assumption: slender bar}
constraints:
  - {name: loop, coincident: {points: [P1, P2], components: [x, y]}}
# Planar Gruebler: base + 4 links, 5 R joints: 3 (5 - 5 - 1) + 5 = 2.
mobility:
  space: 3
  links: 5
  joints: {R: 5}
outputs:
  tool: end
