# The five-bar's end pivot: the two tips' origins coincide (3 equations, the z one dependent).
closed_loop: [[tip1, tip2]]
type: ['3d']
name_mot: [theta1, theta2]
