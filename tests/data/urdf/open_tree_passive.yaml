# An empty closure file: the URDF as an open tree, every joint passive (no motors, no closures).
