# The pin five-bar closed '3d' (its pivot link turns freely), gravity in its plane as in models/fivebar.yaml.
format: hybridyn-model 1
name: fivebar_free_pivot_urdf
urdf: {file: fivebar_pin.urdf, closures: fivebar_pin_3d.yaml}
gravity: [0, -g, 0]
