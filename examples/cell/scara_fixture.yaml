# A SCARA (0.325 m + 0.275 m, horizontal: g = 0) moving its tip out and back
# around the front, beside a fixture. On the positive elbow branch the elbow
# swings below, through the fixture; `elbow: auto` takes the negative branch.
#   twolink plan examples/cell/scara_fixture.yaml -o scara_fixture
#   twolink plan examples/cell/scara_fixture.yaml -o scara_fixture --set elbow=positive  # exit 4
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 5.0, m2: 3.0, I1: 0.05, I2: 0.02, g: 0.0}
elbow: auto
path:
  knots: [[0.352, 0.296], [0.432, 0.157], [0.46, 0.0], [0.432, -0.157], [0.352, -0.296]]
limits: {velocity: [3.0, 3.0], acceleration: [10.0, 10.0]}
cell:
  link_radius: [0.03, 0.025]   # [m] each link a capsule of this radius about its axis
  tool_radius: 0.04            # [m] a disc at the tip
  clearance: 0.01              # [m] least distance kept from every obstacle
  obstacles:
    - {name: fixture, circle: {center: [0.17, -0.2], radius: 0.05}}
    - {name: wall, polygon: [[0.68, -0.4], [0.72, -0.4], [0.72, 0.4], [0.68, 0.4]]}
output: {rate: 200}
