# fivebar_3d_model.yaml with masses off by many orders (make_urdf.py): 650 t
# proximal links, 0.4 g distal links. The native file with the same masses
# must give the same efforts and accelerations.
format: hybridyn-model 1
name: fivebar_wild_masses
urdf:
  file: fivebar_wild_masses.urdf
  closures: fivebar_3d.yaml
  reference: {theta1: 2.4134643185088205, theta2: 0.7281283350809726, phi1: -1.8234765819369751, phi2: 1.8234765819369754}
gravity: [0, -g, 0]
