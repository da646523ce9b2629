# The five-bar with the pivot as a joint, closed '6d': phi3 = theta2 + phi2 - theta1 - phi1 at the reference pose.
format: hybridyn-model 1
name: fivebar_pin_urdf
urdf:
  file: fivebar_pin.urdf
  closures: fivebar_6d.yaml
  reference: {theta1: 2.4134643185088205, theta2: 0.7281283350809726, phi1: -1.8234765819369751, phi2: 1.8234765819369754, phi3: 1.9615}
gravity: [0, -g, 0]
