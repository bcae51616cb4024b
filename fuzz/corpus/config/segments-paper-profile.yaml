path:
  start: [1.2, 0.4]
  segments:
    - arc: {center: [0.0, 0.0], sweep_deg: 45}
    - line: {to: [0.5, 1.6]}
  tolerance: 1.0e-4
limits:
  velocity: [0.35, 0.5]
  acceleration: [0.4, 0.8]
  torque: [200, 100]
speed_profile: [[1, 0.0], [2, 0.2], [3, 0.0]]
