closed_loop: [[tip1, tip2]]
type: ['3d']
name_mot: [theta1, tip2_frame]
