# The RSSR (rssr.urdf) at its design pose (make_urdf.py): crank 0.6 rad,
# rocker -1.0 rad, both balls at (0.3, -0.4, 0.5). Gravity along -z, the default.
format: hybridyn-model 1
name: rssr_urdf
urdf:
  file: rssr.urdf
  closures: rssr_6d.yaml
  reference: {theta1: 0.6, ball1_x: 0.3, ball1_y: -0.4, ball1_z: 0.5, theta3: -1.0, ball2_x: 0.3, ball2_y: -0.4, ball2_z: 0.5}
