method: optimal
path:
  start: [1.0, 1.0]
  segments:
    - line: {to: [1.6, 1.0]}
    - line: {to: [1.6, 1.6]}
    - arc: {center: [0.0, 0.0], sweep_deg: 20}
  tolerance: 1.0e-3
limits:
  velocity: [0.35, 0.5]
  acceleration: [0.4, 0.8]
  jerk: [2.0, 4.0]
