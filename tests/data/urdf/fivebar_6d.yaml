# The five-bar with its end pivot 'phi3' as a joint: the pivot's frame (the
# joint name) and the right tip coincide in position and orientation, 6
# equations of which 3 are independent in the plane.
closed_loop: [[phi3, tip2]]
type: ['6d']
name_mot: [theta1, theta2]
