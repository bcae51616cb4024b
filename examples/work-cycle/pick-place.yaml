# A pick-and-place cycle on a SCARA (0.325 m + 0.275 m, g = 0): approach the
# part, carry it along an arc and a line with 1.2 kg in the gripper, place it,
# retreat and return. The arm rests 0.15 s to pick and 0.10 s to place; the
# retreat goes on into the return without stopping (blend: a 10 mm fillet at
# the corner between them). One plan: one trajectory.csv (with a `move`
# column), one ROS file, one summary.
method: optimal
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.2,
      I1: 0.035, I2: 0.016, g: 0.0}   # mb: the empty gripper [kg]
limits:
  velocity: [3.0, 5.0]         # [rad/s]
  acceleration: [10.0, 20.0]   # [rad/s^2]
  torque: [20.0, 8.0]          # [N m]
speed_limit: 1.0               # [m/s] every move, unless it sets its own
moves:
  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}
    dwell: 0.15                # [s] pick
    payload: 0.0               # [kg] tip mass during this move
  - path: {segments: [{arc: {center: [0.20, 0.05], sweep_deg: 90}}, {line: {to: [0.10, 0.15]}}]}
    payload: 1.2               # carrying the part
    speed_limit: 0.8
    dwell: 0.10                # [s] place
  - path: {segments: [{line: {to: [0.10, 0.05]}}]}    # retreat, empty (arm.mb)
    blend: 0.01                # [m] on into the return, without stopping
  - path: {segments: [{line: {to: [0.30, -0.20]}}]}   # back, empty (arm.mb)
