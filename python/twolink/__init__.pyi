"""Type stubs of the twolink Python module (SI units, radians)."""
import enum
import os
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

Vec2Like = Union[Sequence[float], npt.NDArray[np.float64]]
Array = npt.NDArray[np.float64]

class InputError(ValueError):
    """Invalid input; the message is what the CLI prints after 'error: '."""

class Elbow(enum.Enum):
    positive = 0
    negative = 1
    automatic = 2

class Method:
    """A planning method by its registered name."""
    paper: Method
    optimal: Method
    def __init__(self, name: str) -> None: ...
    @property
    def name(self) -> str: ...

def methods() -> List[str]: ...

class LinearScalingVariant(enum.Enum):
    paper = 0
    tight = 1

class StatusCode(enum.Enum):
    ok = 0
    invalid_input = 1
    limits_exceeded = 2
    infeasible = 3
    not_converged = 4

class ArmParams:
    l1: float
    l2: float
    lc1: float
    lc2: float
    m1: float
    m2: float
    ma: float
    mb: float
    I1: float
    I2: float
    g: float
    def __init__(self) -> None: ...
    def copy(self) -> ArmParams: ...

def paper_arm() -> ArmParams: ...

class JointLimits:
    velocity: Array
    acceleration: Array
    torque: Optional[Array]
    jerk: Optional[Array]                       # [rad/s^3]
    position: Optional[Tuple[Array, Array]]     # [rad] ([lo1, hi1], [lo2, hi2])
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, velocity: Vec2Like, acceleration: Vec2Like, torque: Optional[Vec2Like] = None) -> None: ...
    def copy(self) -> JointLimits: ...

def paper_limits() -> JointLimits: ...

class SpeedProfile:
    breakpoints: List[Tuple[int, float]]
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, breakpoints: Sequence[Tuple[int, float]]) -> None: ...
    def copy(self) -> SpeedProfile: ...

class GeometricPath:
    @staticmethod
    def from_segments(start: Vec2Like, segments: Sequence[Dict[str, Dict[str, Any]]],
                      corners: Optional[Sequence[float]] = None) -> GeometricPath: ...
    @staticmethod
    def polyline(points: npt.ArrayLike, blend: float = 0.0) -> GeometricPath: ...
    def corners(self) -> List[float]: ...
    def length(self) -> float: ...
    knots: Array
    def copy(self) -> GeometricPath: ...

class StartState:
    phi: np.ndarray   # [rad]
    dphi: np.ndarray  # [rad/s]
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, phi: Vec2Like, dphi: Vec2Like) -> None: ...
    def copy(self) -> StartState: ...

class Body(enum.Enum):
    link1 = ...
    link2 = ...
    tool = ...

class Obstacle:
    name: str
    kind: str  # 'circle' or 'polygon'
    center: Optional[np.ndarray]  # [m] a circle's
    radius: Optional[float]       # [m] a circle's
    points: Optional[Array]       # (N, 2) [m] a polygon's
    moves: bool
    @staticmethod
    def circle(name: str, center: Vec2Like, radius: float, velocity: Optional[Vec2Like] = ...,
               waypoints: Optional[Sequence[Sequence[float]]] = ...) -> Obstacle: ...
    @staticmethod
    def polygon(name: str, points: npt.ArrayLike, velocity: Optional[Vec2Like] = ...,
                waypoints: Optional[Sequence[Sequence[float]]] = ...) -> Obstacle: ...
    def offset_at(self, t: float) -> np.ndarray: ...
    def copy(self) -> Obstacle: ...

class Cell:
    link_radius: np.ndarray       # [m] link 1, link 2
    tool_radius: Optional[float]  # [m] None: link_radius[1]
    clearance: float              # [m]
    obstacles: List[Obstacle]     # assign a whole list (a copy is returned)
    def __init__(self) -> None: ...
    def tool(self) -> float: ...
    def copy(self) -> Cell: ...

class CellWait:
    t_start: float
    t_end: float
    s: float

class MinClearance:
    distance: float  # [m]
    obstacle: int    # index into problem.cell.obstacles
    body: Body
    t: float         # [s]
    s: float         # [m] tip arc length

def clearance(arm: ArmParams, cell: Cell, phi: Vec2Like, t: float = ...) -> Tuple[float, str, Body]: ...

class Problem:
    arm: ArmParams
    elbow: Elbow
    knots: Array  # (N, 2), a copy
    limits: JointLimits
    profile: Optional[SpeedProfile]
    payload_range: Optional[Tuple[float, float]]  # [kg] (lightest, heaviest)
    geometry: Optional[GeometricPath]           # setting one sets knots
    tolerance: Optional[float]                  # [m]
    speed_limit: Optional[float]                # [m/s]
    arc_length_profile: Optional[List[Tuple[float, float]]]  # [(m, m/s), ...]
    start_speed: float                          # [m/s]
    end_speed: float                            # [m/s]
    start_acceleration: Optional[float]         # [m/s^2]
    end_acceleration: Optional[float]           # [m/s^2]
    start_state: Optional[StartState]
    cell: Optional[Cell]
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, arm: ArmParams, knots: npt.ArrayLike, limits: JointLimits,
                 profile: Optional[SpeedProfile] = None, elbow: Elbow = Elbow.positive) -> None: ...
    def validate(self) -> None: ...
    def copy(self) -> Problem: ...

def paper_problem(knots: npt.ArrayLike) -> Problem: ...

class SpeedFitOptions:
    iterations: int
    first_clamp: List[float]
    clamp: List[float]
    plateau: float
    def __init__(self) -> None: ...
    def copy(self) -> SpeedFitOptions: ...

class PaperOptions:
    tf: Optional[float]
    linear_scaling: LinearScalingVariant
    speed_fit: SpeedFitOptions
    enforce_limits: bool
    def __init__(self) -> None: ...
    def copy(self) -> PaperOptions: ...

class OptimalOptions:
    min_stages: int
    refine_factor: int
    max_refinements: int
    jerk_time_limit: float
    def __init__(self) -> None: ...
    def copy(self) -> OptimalOptions: ...

class MethodOptions:
    method: Method
    paper: PaperOptions
    optimal: OptimalOptions
    @overload
    def __init__(self) -> None: ...
    @overload
    def __init__(self, method: Method) -> None: ...
    def copy(self) -> MethodOptions: ...

class OutputOptions:
    rate: float
    def __init__(self) -> None: ...

class PointBound:
    max_points: Optional[int]
    rate: Optional[float]
    def __init__(self) -> None: ...

class Move:
    problem: Problem   # problem.arm.mb is the move's payload [kg]
    dwell: float       # [s] at rest after the move
    blend: float       # [m] 0: ends at rest; R > 0: goes on into the next move (a fillet)
    def __init__(self, problem: Problem = ..., dwell: float = 0.0, blend: float = 0.0) -> None: ...
    def copy(self) -> Move: ...

class Program:
    moves: List[Move]
    def __init__(self, moves: Sequence[Move] = ...) -> None: ...
    def validate(self) -> None: ...
    def copy(self) -> Program: ...

class MoveRecord:
    index: int
    t_start: float     # [s]
    t_end: float       # [s]
    dwell: float       # [s]
    payload: float     # [kg]
    duration: float    # [s]
    binding_limit: str
    max_path_deviation: Optional[float]  # [m]

class Config:
    problem: Problem
    program: Program   # `moves:`; no moves for a configuration with `path:`
    method: MethodOptions
    output: OutputOptions
    joints: List[str]
    joint_offset: np.ndarray      # [rad] q = joint_direction * phi + joint_offset
    joint_direction: np.ndarray   # +1 or -1 per joint
    ros: PointBound
    path_warnings: List[str]
    repeated_points_dropped: int
    def __init__(self) -> None: ...
    def copy(self) -> Config: ...

def load_config(path_or_text: Union[str, os.PathLike]) -> Config: ...
def parse_config(text: str, source: str = "<text>", base_dir: str = ".") -> Config: ...
def paper_example(knots: int = 61) -> Config: ...
def paper_example_yaml(knots: int = 61) -> str: ...

class Status:
    @property
    def code(self) -> StatusCode: ...
    @property
    def message(self) -> str: ...
    @property
    def ok(self) -> bool: ...
    @property
    def name(self) -> str: ...

class JointState:
    @property
    def phi(self) -> Array: ...
    @property
    def dphi(self) -> Array: ...
    @property
    def ddphi(self) -> Array: ...
    @property
    def dddphi(self) -> Array: ...

class Maxima:
    @property
    def velocity(self) -> Array: ...
    @property
    def acceleration(self) -> Array: ...

class LimitKind(enum.Enum):
    velocity = ...
    acceleration = ...
    jerk = ...
    torque = ...
    position = ...
    speed_limit = ...
    speed_profile = ...

class LimitChecks:
    tolerance: float
    velocity_ratio: Array
    acceleration_ratio: Array
    torque_ratio: Optional[Array]
    jerk_ratio: Optional[Array]
    tip_speed_ratio: Optional[float]
    def holds(self, kind: LimitKind) -> bool: ...
    def all_hold(self) -> bool: ...

class KnotSpeedError:
    speed: Array
    profile_speed: Array
    error: Array
    error_norm: float

class SpeedFitIteration:
    iteration: int
    tf: float
    error_norm: float
    lambda_norm: float

class SpeedFitResult:
    history: List[SpeedFitIteration]
    best_iteration: int
    iterations: Array
    tf: Array
    error_norm: Array
    lambda_norm: Array
    def knot_times(self, iteration: int) -> Array: ...
    def knot_speeds(self, iteration: int) -> Array: ...

class TimeLaw:
    s: Array
    t: Array
    sdot: Array
    sddot: Array
    sdddot: Array

class Result:
    method: Method
    status: Status
    problem: Problem
    moves: List[MoveRecord]  # a program's moves; empty for a single move
    min_clearance: Optional[MinClearance]  # with obstacles
    elbow_choice: str
    cell_waits: List[CellWait]  # rests for moving obstacles (optimal method)
    cell_delay: float  # [s] against the same plan without moving obstacles
    def simulate(self, *, arm: Union[Dict[str, float], ArmParams, None] = ..., rate: float = ...,
                 bandwidth: float = ..., kp: Sequence[float] = ..., kd: Sequence[float] = ...,
                 feedforward: bool = ..., encoder_resolution: float = ...) -> Dict[str, Any]: ...
    duration: float
    knot_times: Array
    knot_angles: Array
    maxima: Maxima
    checks: LimitChecks
    law: TimeLaw
    knot_speed_error: Optional[KnotSpeedError]
    def report(self) -> Dict[str, Any]: ...
    rate: float
    joint_names: List[str]
    breaks: Array
    @overload
    def state(self, t: float) -> JointState: ...
    @overload
    def state(self, times: npt.ArrayLike) -> Dict[str, Array]: ...
    @overload
    def torque(self, t: float) -> Array: ...
    @overload
    def torque(self, times: npt.ArrayLike) -> Array: ...
    @overload
    def tip(self, t: float) -> Array: ...
    @overload
    def tip(self, times: npt.ArrayLike) -> Array: ...
    @overload
    def tip_speed(self, t: float) -> float: ...
    @overload
    def tip_speed(self, times: npt.ArrayLike) -> Array: ...
    def profile_speed(self, t: float) -> Optional[float]: ...
    def max_torque(self) -> Array: ...
    def max_torque_at(self, payload: float) -> Array: ...
    def max_jerk(self) -> Array: ...
    def sample(self, rate: Optional[float] = None) -> Dict[str, Array]: ...
    def summary(self, rate: Optional[float] = None) -> Dict[str, Any]: ...
    def summary_json(self, rate: Optional[float] = None) -> str: ...
    def waypoints(self) -> Dict[str, Array]: ...
    def joint_trajectory(self, joint_names: Optional[Sequence[str]] = None) -> Dict[str, Any]: ...
    def joint_trajectory_yaml(self, joint_names: Optional[Sequence[str]] = None) -> str: ...
    def write_plan_folder(self, dir: str, rate: Optional[float] = None) -> None: ...

@overload
def plan(config: Config) -> Result: ...
@overload
def plan(problem: Problem, options: Union[MethodOptions, Method] = ...) -> Result: ...
@overload
def plan(program: Program, options: MethodOptions = ...) -> Result: ...
def plan_many(configs: Sequence[Config], threads: Optional[int] = None,
              errors: Literal["raise", "status"] = "raise") -> List[Result]: ...
def joint_trajectory_points_check(result: Result, samples: int = 64) -> Dict[str, Any]: ...
def inverse_dynamics(arm: ArmParams, phi: npt.ArrayLike, dphi: npt.ArrayLike,
                     ddphi: npt.ArrayLike) -> np.ndarray: ...
def forward_dynamics(arm: ArmParams, phi: npt.ArrayLike, dphi: npt.ArrayLike,
                     tau: npt.ArrayLike) -> np.ndarray: ...
def mass_matrix(arm: ArmParams, phi: npt.ArrayLike) -> np.ndarray: ...

def sweep(base: Union[str, os.PathLike, Config], axes: Dict[str, Sequence[Any]],
          threads: Optional[int] = None) -> List[Dict[str, Any]]: ...
