closed_loop: [[coupler_end, rocker_end]]
type: ['3d']
name_mot: [theta1]
