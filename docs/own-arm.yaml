method: paper
arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0,
      I1: 0.0667, I2: 0.0225, g: 0.0}
elbow: auto                    # the branch that keeps limits.position
path:
  start: [0.45, 0.10]          # [m] (y, z) of the first tip position
  segments:
    - line: {to: [0.45, 0.30]}
    - arc: {center: [0.30, 0.30], sweep_deg: 180}   # tangent to both lines
    - line: {to: [0.15, 0.18]}
  tolerance: 1.0e-4            # [m] largest tip distance from the exact path
tf: auto                       # scale until the binding limit is met exactly
limits:
  velocity: [3.0, 5.0]         # [rad/s]
  acceleration: [10.0, 20.0]   # [rad/s^2]
  position: [[-2.6, 2.6], [-2.6, 2.6]]   # [rad] [lower, upper] per joint
speed_limit: 0.5               # [m/s] cap on the tip speed
