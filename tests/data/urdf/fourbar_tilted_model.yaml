# models/fourbar.yaml in a tilted plane (make_urdf.py): gravity R (0, -9.81, 0), the native reference pose.
format: hybridyn-model 1
name: fourbar_tilted_urdf
urdf: {file: fourbar_tilted.urdf, closures: fourbar_tilted_3d.yaml, reference: {theta1: 1.5708, theta2: -1.27, theta3: 1.40}}
parameters:
  gx: 4.998550971628384
  gy: -7.948446413387214
  gz: -2.8412651755063076
gravity: [gx, gy, gz]
