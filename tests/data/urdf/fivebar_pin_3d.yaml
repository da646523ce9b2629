# The pin five-bar closed by position only: the massless pivot link 'tip1'
# turns freely (a passive internal mode), mobility 3 with 2 motors.
closed_loop: [[phi3, tip2]]
type: ['3d']
name_mot: [theta1, theta2]
