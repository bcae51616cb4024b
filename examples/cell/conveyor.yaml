# A pick-and-place beside a conveyor: the SCARA of the README's cell section
# carries a part up the line y = 0.30 m, round the arc and back to (0.10, 0.15),
# while a part on a conveyor crossing the workspace upwards at y = 0.15 m
# (0.5 m/s for 2 s) passes where the motion ends, at about the time the free
# plan would get there. The optimal method waits at the start until the part
# will have gone by when the arm gets there: see cell.waits and cell.delay_s in
# summary.json (conveyor_feeder.yaml makes it rest on the way).
#   twolink plan examples/cell/conveyor.yaml -o out && twolink plot out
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
  tolerance: 1.0e-4
limits:
  velocity: [6.0, 8.0]
  acceleration: [30.0, 50.0]
  torque: [20.0, 8.0]
  position: [[-2.6, 2.6], [-2.6, 2.6]]
speed_limit: 2.0
cell:
  link_radius: [0.03, 0.025]
  tool_radius: 0.04
  clearance: 0.01
  obstacles:
    - {name: fixture, circle: {center: [0.45, -0.30], radius: 0.04}}
    - {name: part, circle: {center: [0.15, -0.05], radius: 0.03},
       motion: {waypoints: [[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]}}
