#!/usr/bin/env python3
"""Plan the paper's example, print its summary, plot the tip speed.

    python3 examples/python/01_plan.py [OUT_DIR]

Writes OUT_DIR/tip_speed.png (default: the current folder) when matplotlib is
available, and OUT_DIR/joint_trajectory.yaml (ROS 2 JointTrajectory).
"""
import json
import os
import sys

import twolink

out_dir = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(out_dir, exist_ok=True)

config = twolink.paper_example(61)
result = twolink.plan(config)
summary = result.summary()
print("status:", result.status.name, "| duration %.4f s | limits hold: %s" % (result.duration,
                                                                            result.checks.all_hold()))
print("final:", json.dumps({k: summary["final"][k] for k in ("tf", "max_velocity", "max_acceleration",
                                                             "error_norm", "max_torque")}, indent=2))
fit = result.report()["summary"]["speed_fit"]  # the paper method's own report
best = fit["best_iteration"]
print("speed fit: best iteration %d of %d, error norm %.6f" % (best, len(fit["history"]) - 1,
                                                               fit["history"][best]["error_norm"]))

optimal = twolink.plan(config.problem, twolink.Method.optimal)
print("optimal method on the same task: %.4f s" % optimal.duration)

with open(os.path.join(out_dir, "joint_trajectory.yaml"), "w") as f:
    f.write(result.joint_trajectory_yaml(["shoulder", "elbow"]))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not available: no plot")
    sys.exit(0)

s = result.sample(100.0)
o = optimal.sample(100.0)
fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(s["t"], s["speed"], label="tip speed, paper method")
ax.plot(s["t"], s["profile_speed"], "--", label="profile")
ax.plot(o["t"], o["speed"], label="tip speed, optimal method (profile as a bound)")
ax.set_xlabel("t [s]")
ax.set_ylabel("tip speed [m/s]")
ax.legend()
ax.grid(True, alpha=0.3)
path = os.path.join(out_dir, "tip_speed.png")
fig.tight_layout()
fig.savefig(path, dpi=120)
print("wrote", path)
