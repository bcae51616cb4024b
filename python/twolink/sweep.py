"""Design sweeps: many plans of one task over a grid of arm parameters, on one
machine (`twolink.plan_many`) or on a dask.distributed cluster.

A design is a plain tuple of numbers (payload mass mb [kg], link lengths l1, l2
[m]; centres of mass at the links' middles), so tasks sent to dask workers carry
numbers, not twolink objects; every worker builds its configurations itself.

    import twolink.sweep as sw
    designs = sw.grid(payloads=[0, 2, 4], lengths1=[1.6, 1.8], lengths2=[1.6, 1.8])
    rows = sw.run_local(designs)                  # plan_many, all cores
    rows = sw.run_dask(designs, client)           # the same on a cluster

Any configuration over any keys: `twolink.sweep(base, {"arm.mb": [...], "arm.l1": [...]})`
(the module itself is callable; `sweep.sweep` is the same function).
"""

import itertools
import os
import sys
import types

import twolink

#: Columns of a sweep's rows (and of its CSV).
COLUMNS = ("mb", "l1", "l2", "status", "duration", "max_torque1", "max_torque2")

#: Joint limits of the sweep's task: a faster arm than the paper's, so that the
#: inertial torques matter beside gravity.
VELOCITY_LIMITS = (1.0, 1.5)       # [rad/s]
ACCELERATION_LIMITS = (2.0, 3.0)   # [rad/s^2]
TORQUE_LIMITS = (250.0, 120.0)     # [N m]


def task_config(mb, l1, l2, method=twolink.Method.optimal):
    """The sweep's task: the paper's path (61 knots) and arm, no speed profile,
    the limits above, with payload `mb` [kg] and links `l1`, `l2` [m]."""
    c = twolink.paper_example(61)
    c.problem.profile = None
    arm = c.problem.arm
    arm.mb, arm.l1, arm.l2, arm.lc1, arm.lc2 = float(mb), float(l1), float(l2), l1 / 2.0, l2 / 2.0
    c.problem.limits.velocity = list(VELOCITY_LIMITS)
    c.problem.limits.acceleration = list(ACCELERATION_LIMITS)
    c.problem.limits.torque = list(TORQUE_LIMITS)
    c.method.method = method
    return c


def grid(payloads, lengths1, lengths2):
    """Every (mb, l1, l2) combination, as a list of tuples."""
    return [tuple(float(x) for x in d) for d in itertools.product(payloads, lengths1, lengths2)]


def _row(design, result):
    mb, l1, l2 = design
    if result.status.code == twolink.StatusCode.invalid_input or result.duration == 0.0:
        # Not plannable (gravity above a torque limit, a knot out of reach, ...).
        return (mb, l1, l2, result.status.name, None, None, None)
    tau = result.max_torque()
    return (mb, l1, l2, result.status.name, result.duration, float(tau[0]), float(tau[1]))


def plan_rows(designs, threads=None):
    """Plans every design with `plan_many` and returns one row (COLUMNS) each;
    the duration and torques are None where the design cannot be planned. A
    top-level function, so dask workers import it rather than unpickle it."""
    designs = [tuple(d) for d in designs]
    results = twolink.plan_many([task_config(*d) for d in designs], threads=threads, errors="status")
    return [_row(d, r) for d, r in zip(designs, results)]


def run_local(designs, threads=None):
    """All designs on this machine: one plan_many call."""
    return plan_rows(designs, threads=threads)


def run_dask(designs, client, chunk=100):
    """All designs on a dask.distributed cluster (`client`), in chunks of `chunk`
    designs per task (each task plans its chunk with plan_many on one thread per
    worker thread); rows in the designs' order."""
    designs = [tuple(d) for d in designs]
    chunks = [designs[i:i + chunk] for i in range(0, len(designs), chunk)]
    futures = client.map(plan_rows, chunks, threads=1, pure=False)
    rows = []
    for part in client.gather(futures):
        rows.extend(part)
    return rows


def write_csv(rows, path):
    """Writes rows as CSV (empty fields where a design cannot be planned)."""
    import csv
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow(["" if v is None else (repr(v) if isinstance(v, float) else v) for v in r])


def _configs(base, keys, designs):
    """One configuration per design. `base` is a path or YAML text: each design is
    applied as the CLI's `--set KEY=VALUE` (any YAML key). `base` a Config: each
    dotted key is an attribute path from config.problem (arm.mb, limits.torque,
    speed_limit, tolerance, ...) or from the config itself (method.method, output.rate)."""
    if isinstance(base, (str, os.PathLike)):
        text = str(base)
        is_path = twolink._looks_like_path(text) or os.path.isfile(text)
        out = []
        for d in designs:
            sets = [f"{k}={_yaml(v)}" for k, v in zip(keys, d)]
            if is_path:
                out.append(twolink._load_config_file(text, sets))
            else:
                out.append(twolink.parse_config(text, "<sweep>", ".", sets))
        return out
    out = []
    for d in designs:
        c = base.copy()
        for k, v in zip(keys, d):
            parts = k.split(".")
            for root in (c.problem, c):
                obj = root
                try:
                    for p in parts[:-1]:
                        obj = getattr(obj, p)
                    getattr(obj, parts[-1])
                except AttributeError:
                    continue
                setattr(obj, parts[-1], v)
                break
            else:
                raise twolink.InputError(f"sweep: '{k}' is neither an attribute of the problem nor of "
                                         "the configuration")
        out.append(c)
    return out


def _yaml(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml(x) for x in v) + "]"
    if isinstance(v, (int, float)):
        return repr(float(v))
    return str(v)


def sweep(base, axes, threads=None):
    """Plans `base` (a configuration file, YAML text or a Config) over every
    combination of `axes` ({"arm.mb": [0, 2, 4], "arm.l1": [1.4, 1.6]}) with
    plan_many; returns one dict a design: its values by key, status (name),
    duration [s] (None where nothing was planned), max_torque [N m, 2] (None
    likewise), limits_ok and the Result itself."""
    keys = list(axes)
    designs = list(itertools.product(*(list(axes[k]) for k in keys)))
    results = twolink.plan_many(_configs(base, keys, designs), threads=threads, errors="status")
    rows = []
    for d, r in zip(designs, results):
        planned = r.status.code != twolink.StatusCode.invalid_input and r.duration > 0.0
        row = dict(zip(keys, d))
        row.update(status=r.status.name, duration=r.duration if planned else None,
                   max_torque=[float(x) for x in r.max_torque()] if planned else None,
                   limits_ok=bool(r.checks.all_hold()) if planned else False, result=r)
        rows.append(row)
    return rows


class _CallableModule(types.ModuleType):
    """twolink.sweep(base, axes) calls sweep(); the module's other names stay."""

    def __call__(self, base, axes, threads=None):
        return sweep(base, axes, threads=threads)


sys.modules[__name__].__class__ = _CallableModule
