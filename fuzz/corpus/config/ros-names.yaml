path:
  knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]
limits:
  velocity: [0.35, 0.5]
  acceleration: [0.4, 0.8]
joints: ["shoulder/pan_joint", "elbow joint: 'two'\n#"]
