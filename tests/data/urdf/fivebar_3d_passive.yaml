# The five-bar closed at its end pivot, no motor (every joint passive): a model with constraints and nothing to
# move (forward kinematics without a seed crashed on it).
closed_loop: [[tip1, tip2]]
type: ['3d']
