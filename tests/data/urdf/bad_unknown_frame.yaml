closed_loop: [[tip1, tip3]]
type: ['3d']
name_mot: [theta1, theta2]
