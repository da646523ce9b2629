format: hybridyn-model 1
name: x
parameters: {a: 1}
coordinates: [{name: q, unit: rad, reference: 0}]
frames: [{name: f, parent: world, transforms: [{rot_z: "q*9^9^9"}]}]
bodies: [{name: b, frame: f, mass: a, com: [a, 0, 0], inertia: zero}]
constraints: []
mobility: {space: 3, links: 2, joints: {R: 1}}
