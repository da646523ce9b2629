# The RSSR closed at ball 2: the rod's end frame and the last link of ball 2
# coincide in position and orientation (6 equations, 6 independent); the
# crank is the one motor, the rod's spin a passive mode.
closed_loop: [[rod_end, ball2_z]]
type: ['6d']
name_mot: [theta1]
