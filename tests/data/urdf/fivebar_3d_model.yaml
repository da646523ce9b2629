# models/fivebar.yaml from a URDF: the native file's reference pose and gravity (in its plane, along -y).
format: hybridyn-model 1
name: fivebar_urdf
urdf:
  file: fivebar.urdf
  closures: fivebar_3d.yaml
  reference: {theta1: 2.4134643185088205, theta2: 0.7281283350809726, phi1: -1.8234765819369751, phi2: 1.8234765819369754}
gravity: [0, -g, 0]
