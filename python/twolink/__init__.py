"""twolink: joint trajectories for two-link planar arms.

The C++ library's vocabulary with numpy arrays in and out (SI units, radians):

    import twolink
    config = twolink.load_config("data/paper-61.yaml")   # or YAML text
    result = twolink.plan(config)                          # the configuration's method
    result.duration, result.status.ok, result.checks.velocity_ratio
    result.report()           # the method's own report (lambdas, speed fit, grid) as a dict
    result.summary()          # == the CLI's summary.json, as a dict
    result.sample(100.0)      # == trajectory.csv, as a dict of 1-D arrays
    result.joint_trajectory() # ROS 2 trajectory_msgs/msg/JointTrajectory as a dict
    twolink.plan_many([config] * 100)   # in parallel, the GIL released

Invalid input raises twolink.InputError (a ValueError) with the message the CLI
prints after "error: ". NumPy is imported only when an array is made.
"""

import os as _os

from ._twolink import (  # noqa: F401
    __version__,
    ArmParams,
    Body,
    Cell,
    Config,
    Elbow,
    GeometricPath,
    InputError,
    JointLimits,
    KnotSpeedError,
    LimitChecks,
    LimitKind,
    LinearScalingVariant,
    Maxima,
    Method,
    MethodOptions,
    MinClearance,
    Move,
    MoveRecord,
    Obstacle,
    OptimalOptions,
    OutputOptions,
    PaperOptions,
    PointBound,
    Problem,
    Program,
    Result,
    SpeedFitIteration,
    SpeedFitOptions,
    SpeedFitResult,
    SpeedProfile,
    StartState,
    JointState,
    Status,
    StatusCode,
    TimeLaw,
    clearance,
    forward_dynamics,
    inverse_dynamics,
    joint_trajectory_points_check,
    mass_matrix,
    methods,
    paper_arm,
    paper_example,
    paper_example_yaml,
    paper_limits,
    paper_problem,
    parse_config,
    plan,
    plan_many,
)
from ._twolink import _load_config_file

__all__ = [
    "ArmParams", "Body", "Cell", "Config", "Elbow", "GeometricPath", "InputError", "JointLimits", "JointState",
    "KnotSpeedError", "LimitChecks", "LimitKind", "LinearScalingVariant", "Maxima", "Method",
    "MethodOptions", "MinClearance", "Move", "Obstacle", "MoveRecord", "OptimalOptions", "OutputOptions", "PaperOptions",
    "PointBound", "Problem", "Program", "Result", "SpeedFitIteration", "SpeedFitOptions",
    "SpeedFitResult", "SpeedProfile", "StartState", "Status", "StatusCode", "TimeLaw",
    "clearance", "forward_dynamics", "inverse_dynamics",
    "joint_trajectory_points_check", "load_config", "mass_matrix", "methods", "paper_arm",
    "paper_example", "paper_example_yaml", "paper_limits", "paper_problem", "parse_config", "plan",
    "plan_many", "sweep", "__version__",
]


def _looks_like_path(text):
    return "\n" not in text and ":" not in text and text.strip().endswith((".yaml", ".yml"))


def load_config(path_or_text):
    """The configuration as `twolink plan` reads it.

    `path_or_text` is a path (str or os.PathLike) to a YAML file, or YAML text:
    a one-line string naming an existing file is read (relative ``path.knots_file``
    entries resolved against the file's folder, as the CLI does); a one-line
    string ending in .yaml/.yml is taken as a path too (so a missing file is
    reported as such); anything else is parsed as text (relative knot files
    against the current folder). A path that is not a regular file (a folder,
    a device such as /dev/zero, a FIFO) and text above the CLI's 16 MiB bound
    are refused. Raises InputError with the CLI's message.
    """
    if isinstance(path_or_text, _os.PathLike):
        return _load_config_file(_os.fspath(path_or_text))
    if not isinstance(path_or_text, str):
        raise TypeError("load_config takes a path or YAML text, got %s" % type(path_or_text).__name__)
    # A one-line string naming anything that exists (a folder, /dev/zero, a FIFO) is
    # a path: the reader refuses what is not a regular file, never parsing the name.
    one_line = "\n" not in path_or_text
    if one_line and (_os.path.lexists(path_or_text) or _looks_like_path(path_or_text)):
        return _load_config_file(path_or_text)
    return parse_config(path_or_text, "<text>", ".")

# twolink.sweep(base, axes): the module is callable (twolink/sweep.py).
from . import sweep  # noqa: E402,F401
