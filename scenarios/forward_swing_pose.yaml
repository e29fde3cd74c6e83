# The front legs at beta -45 deg and alpha 45 deg, every other front joint at 0 in the appendix
# convention (seed 9.4, figure 92: gamma 0 is the designed coxa direction, 32.16 deg behind the
# lateral axis on Robot V, along it on Robot III): where the front foot lies relative to its BC
# joint. The text says beta = -45 deg (the caption prints +45 deg); this file takes the text's: on Robot V a negative beta lowers the leg toward the
# ground, as in stance, and beta +45 deg lies outside every Robot V ROM set (design: -70..0 deg).
# studies/forward_swing_r3_vs_r5.yaml runs it on Robot III and Robot V, both signs.
#   blaberus run scenarios/forward_swing_pose.yaml
schema_version: 1
name: forward_swing_pose
description: Front legs at beta -45 deg, alpha 45 deg (figure 92); foot positions relative to the BC joints and a side view.
task: pose
robot: robots/robot5.yaml
pose:
  convention: appendix
  legs:
    front: {beta: -45 deg, alpha: 45 deg}
    # The other legs stand (poses/standing.yaml), out of the way of the side view.
    middle: {beta: -40 deg, alpha: 40 deg, cf: 5 deg, ft: 40 deg}
    rear: {beta: -10 deg, cf: 10 deg, ft: 0 deg}
render: {views: [top, side], at: [0 s]}
