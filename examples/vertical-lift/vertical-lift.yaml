# A vertical arm (gravity along -z) lifting a 2 kg payload from low in front of the
# shoulder to high and close, along a line, a quarter circle and a line, with the
# time-optimal method and torque limits of 90 N m (shoulder) and 30 N m (elbow).
method: optimal
arm:
  l1: 0.5      # [m]
  l2: 0.4
  lc1: 0.25    # [m] joint to the link's centre of mass
  lc2: 0.2
  m1: 4.0      # [kg] link 1
  m2: 2.5      # [kg] link 2
  ma: 1.5      # [kg] elbow motor and gearbox
  mb: 2.0      # [kg] gripper and payload at the tip
  I1: 0.0833   # [kg m^2] m1 l1^2 / 12
  I2: 0.0333   # [kg m^2] m2 l2^2 / 12
  g: 9.81      # vertical arm
elbow: negative
path:
  start: [0.70, -0.20]
  segments:
    - line: {to: [0.70, 0.10]}
    - arc: {center: [0.50, 0.10], sweep_deg: 90}
    - line: {to: [0.30, 0.30]}
  tolerance: 1.0e-4          # [m]
limits:
  velocity: [2.0, 3.0]       # [rad/s]
  acceleration: [8.0, 12.0]  # [rad/s^2]
  torque: [90.0, 30.0]       # [N m]
joints: [shoulder, elbow]
output:
  rate: 500    # [Hz]
