# A mass on a linear spring-damper, the damped harmonic oscillator: a slider
# of mass m on a frictionless horizontal guide (coordinate x along world x),
# tied to the ground at the origin by a spring of stiffness k, rest length l0
# and damping c. Its motion m x'' + c x' + k (x - l0) = F has the closed form
# of free damped vibration (e.g. J. L. Meriam, L. G. Kraige, "Engineering
# Mechanics: Dynamics", the chapter on vibration, viscous damping), which
# tests/test_force_elements.cpp compares with. Values are illustrative; the
# spring's length is |x|, so the model is meant for x > 0.
format: hybridyn-model 1
name: spring_mass
title: a mass on a linear spring-damper (damped harmonic oscillator)
parameters:
  m:  {value: 2.0, range: "(0, inf)", unit: kg, source: "slider mass", assumption: "illustrative value"}
  k:  {value: 50.0, unit: N/m, source: "spring stiffness", assumption: "illustrative value"}
  l0: {value: 0.5, unit: m, source: "spring rest length", assumption: "illustrative value"}
  c:  {value: 1.5, unit: N*s/m, source: "spring damping", assumption: "illustrative value"}
coordinates:
  - {name: x, unit: m, reference: 0.5, actuated: {effort: F, unit: N}, note: "distance of the slider from the anchor"}
frames:
  - {name: slider, parent: world, transforms: [{trans_x: x}]}
points:
  - {name: anchor, frame: world, at: [0, 0, 0]}
  - {name: attach, frame: slider, at: [0, 0, 0]}
bodies:
  - {name: slider_body, frame: slider, mass: m, com: [0, 0, 0], inertia: zero, assumption: "a point mass on the guide"}
constraints: []
forces:
  - {name: spring, spring: {between: [anchor, attach], stiffness: k, rest_length: l0, damping: c}}
# Gruebler (planar): 3 (2 - 1 - 1) + 1 = 1 (ground and slider, one P joint).
mobility:
  space: 3
  links: 2
  joints: {P: 1}
