# A pick-and-place of four segments on a SCARA (0.325 m + 0.275 m, g = 0): down to
# the part, through the pick, along a quarter arc and a line to the place, with the
# time-optimal method, torque limits and a 2 m/s tip-speed cap. The benchmarks
# (BM_PickPlaceOptimal, BM_PickPlaceJerk with limits.jerk: [500, 800]) and the
# jerk-limited corpus of the tests plan this file.
method: optimal
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.12, m1: 4.0, m2: 2.0, ma: 1.5, mb: 0.5,
      I1: 0.035, I2: 0.0126, g: 0.0}
elbow: auto
path:
  start: [0.30, -0.20]
  segments:
    - line: {to: [0.30, -0.05]}
    - line: {to: [0.30, 0.05]}
    - arc: {center: [0.20, 0.05], sweep_deg: 90}
    - line: {to: [0.10, 0.15]}
  tolerance: 1.0e-4          # [m]
limits:
  velocity: [6.0, 8.0]       # [rad/s]
  acceleration: [30.0, 50.0] # [rad/s^2]
  torque: [20.0, 8.0]        # [N m]
  position: [[-2.6, 2.6], [-2.6, 2.6]]  # [rad]
speed_limit: 2.0             # [m/s]
