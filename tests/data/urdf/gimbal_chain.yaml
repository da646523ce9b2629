# The gimbal chain as an open tree, every joint a motor.
name_mot: [j1, j2, j3, j4, j5]
