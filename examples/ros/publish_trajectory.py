#!/usr/bin/env python3
"""Sends a twolink plan to a ROS 2 arm, whatever its size.

    python3 publish_trajectory.py DIR/joint_trajectory.yaml [--topic /arm_controller/joint_trajectory]
    python3 publish_trajectory.py DIR/follow_joint_trajectory_goal.yaml \\
        --action /arm_controller/follow_joint_trajectory

The first publishes a trajectory_msgs/msg/JointTrajectory once (what
`ros2 topic pub --once TOPIC trajectory_msgs/msg/JointTrajectory --yaml-file FILE`
does on ros2cli releases that have --yaml-file); the second sends a
control_msgs/action/FollowJointTrajectory goal and waits for its result. Either
file is what `twolink plan CONFIG -o DIR --ros` (or `--ros-goal`) writes. The
reading and checking part (load_trajectory) needs only PyYAML; rclpy and the message
packages are imported only to send.
"""
import argparse
import math
import sys

import yaml


class TrajectoryFileError(ValueError):
    """A file that is not a JointTrajectory (or a goal holding one)."""


def load_trajectory(path):
    """Reads a JointTrajectory (or the trajectory of a FollowJointTrajectory goal) as
    a dict: joint_names [2 str], points [dict of positions, velocities,
    accelerations, effort (lists of floats) and time_from_start {sec, nanosec}].
    Raises TrajectoryFileError naming the file and the item that is wrong."""
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    if not isinstance(doc, dict):
        raise TrajectoryFileError(f"{path}: not a mapping")
    msg = doc["trajectory"] if "trajectory" in doc else doc
    if not isinstance(msg, dict) or "joint_names" not in msg or "points" not in msg:
        raise TrajectoryFileError(f"{path}: no joint_names and points")
    names = msg["joint_names"]
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise TrajectoryFileError(f"{path}: joint_names must be a list of strings")
    previous = -1
    for i, p in enumerate(msg["points"]):
        for key in ("positions", "velocities", "accelerations", "effort"):
            values = p.get(key)
            if (not isinstance(values, list) or len(values) != len(names)
                    or not all(isinstance(v, float) and math.isfinite(v) for v in values)):
                raise TrajectoryFileError(
                    f"{path}: points[{i}].{key} must be {len(names)} finite floats, got {values!r}")
        t = p.get("time_from_start", {})
        sec, nsec = t.get("sec"), t.get("nanosec")
        if not isinstance(sec, int) or not isinstance(nsec, int) or not 0 <= nsec < 10**9:
            raise TrajectoryFileError(f"{path}: points[{i}].time_from_start must be {{sec, nanosec}}")
        ns = sec * 10**9 + nsec
        if ns <= previous:
            raise TrajectoryFileError(f"{path}: points[{i}] is not later than points[{i - 1}]")
        previous = ns
    return {"joint_names": names, "points": msg["points"]}


def to_message(trajectory):
    """The dict of load_trajectory as a trajectory_msgs/msg/JointTrajectory."""
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    msg = JointTrajectory()
    msg.joint_names = list(trajectory["joint_names"])
    for p in trajectory["points"]:
        point = JointTrajectoryPoint()
        point.positions = p["positions"]
        point.velocities = p["velocities"]
        point.accelerations = p["accelerations"]
        point.effort = p["effort"]
        point.time_from_start = Duration(sec=p["time_from_start"]["sec"],
                                         nanosec=p["time_from_start"]["nanosec"])
        msg.points.append(point)
    return msg


def publish(trajectory, topic):
    import rclpy

    from trajectory_msgs.msg import JointTrajectory

    rclpy.init()
    node = rclpy.create_node("twolink_publisher")
    pub = node.create_publisher(JointTrajectory, topic, 1)
    # A message published before the controller subscribes is lost.
    while pub.get_subscription_count() == 0:
        node.get_logger().info(f"waiting for a subscriber on {topic}")
        rclpy.spin_once(node, timeout_sec=0.5)
    pub.publish(to_message(trajectory))
    rclpy.spin_once(node, timeout_sec=0.5)
    node.destroy_node()
    rclpy.shutdown()


def send_goal(trajectory, action):
    import rclpy
    from rclpy.action import ActionClient

    from control_msgs.action import FollowJointTrajectory

    rclpy.init()
    node = rclpy.create_node("twolink_goal")
    client = ActionClient(node, FollowJointTrajectory, action)
    client.wait_for_server()
    goal = FollowJointTrajectory.Goal()
    goal.trajectory = to_message(trajectory)
    handle_future = client.send_goal_async(goal)
    rclpy.spin_until_future_complete(node, handle_future)
    handle = handle_future.result()
    if not handle.accepted:
        print("goal rejected", file=sys.stderr)
        return 1
    result_future = handle.get_result_async()
    rclpy.spin_until_future_complete(node, result_future)
    result = result_future.result().result
    print(f"error_code {result.error_code} {result.error_string}")
    node.destroy_node()
    rclpy.shutdown()
    return 0 if result.error_code == 0 else 1


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", help="joint_trajectory.yaml or follow_joint_trajectory_goal.yaml")
    parser.add_argument("--topic", default="/arm_controller/joint_trajectory")
    parser.add_argument("--action", help="send a FollowJointTrajectory goal to this action instead")
    args = parser.parse_args(argv)
    try:
        trajectory = load_trajectory(args.file)
    except (OSError, yaml.YAMLError, TrajectoryFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{len(trajectory['points'])} points for {trajectory['joint_names']}")
    if args.action:
        return send_goal(trajectory, args.action)
    publish(trajectory, args.topic)
    return 0


if __name__ == "__main__":
    sys.exit(main())
