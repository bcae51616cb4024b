# The conveyor case (conveyor.yaml) with a feeder: it pushes the next part up
# the line y = 0.30 m to the pick position behind the arm, within 0.3 s. The arm
# cannot wait at the start for the conveyor's part to pass: the optimal method
# sets off at once, stops on the way, waits until the part has gone by and
# finishes behind it: see cell.waits and cell.delay_s in summary.json.
#   twolink plan examples/cell/conveyor_feeder.yaml -o out && twolink plot out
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
    - {name: feeder, circle: {center: [0.30, -0.35], radius: 0.03},
       motion: {waypoints: [[0.0, 0.0, 0.0], [0.3, 0.0, 0.12]]}}
    - {name: part, circle: {center: [0.15, -0.05], radius: 0.03},
       motion: {waypoints: [[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]}}
