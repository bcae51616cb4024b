#!/usr/bin/python3
"""Generate tests/data/spline_reference.hpp: scipy CubicSpline reference data.

twolink::CubicSpline mirrors scipy.interpolate.CubicSpline (same end
conditions, same coefficient order). This script builds scipy splines on
non-uniform knots (2, 3, 4, 5, 12 and 40 points, some with very unequal
spacing) for the end conditions 'clamped', 'natural', 'not-a-knot', the
mixed ((1, 0.7), (2, -1.3)) and its reverse ((2, 0.9), (1, -0.4)), and
writes, for each case: x, y, the coefficients c (scipy's c[k, i], stored
transposed as one row of 4 per piece), and the spline value and its 1st and
2nd derivatives at ~50 evaluation points: every knot exactly, points outside
[x0, xn] (extrapolation) and random points inside. 'not-a-knot' on 3 points
is scipy's parabola special case, on 2 points its straight line.

Everything is seeded, so the output is reproducible for a given
numpy/scipy; the versions used are written into the header.

Run from the repository root with Debian's Python (python3-numpy,
python3-scipy):

    /usr/bin/python3 tools/gen_spline_reference.py > tests/data/spline_reference.hpp

or, equivalently, let the script write the file itself:

    /usr/bin/python3 tools/gen_spline_reference.py -o tests/data/spline_reference.hpp
"""

import argparse
import math
import sys

import numpy as np
import scipy
from scipy.interpolate import CubicSpline

SEED = 20240611
EVAL_POINTS = 50  # per case, at least; all knots are always included

# Name for C++, scipy's bc_type, and each end as (order, value), order 0 for
# not-a-knot, as the C++ side maps it onto twolink::BoundaryCondition.
BOUNDARY_CONDITIONS = [
    ("clamped", "clamped", ((1, 0.0), (1, 0.0))),
    ("natural", "natural", ((2, 0.0), (2, 0.0))),
    ("not_a_knot", "not-a-knot", ((0, 0.0), (0, 0.0))),
    ("mixed", ((1, 0.7), (2, -1.3)), ((1, 0.7), (2, -1.3))),
    # The other way round, so a non-zero start curvature and end slope are
    # exercised too (a sign slip there is invisible with zero values).
    ("mixed_reversed", ((2, 0.9), (1, -0.4)), ((2, 0.9), (1, -0.4))),
]


def knot_sets(rng):
    """(name, x, y) on non-uniform knots."""
    sets = []
    # 2 points: one piece; not-a-knot degenerates to the chord.
    sets.append(("n2", np.array([-0.3, 1.45]), np.array([0.8, -0.45])))
    # 3 points, spacing ratio 24: not-a-knot at both ends is the parabola.
    sets.append(("n3_unequal", np.array([0.0, 0.1, 2.5]), rng.uniform(-2.0, 2.0, 3)))
    # 4 and 5 points, moderately non-uniform; 5 has one gap 100x smaller.
    x4 = np.cumsum(np.concatenate(([-1.0], rng.uniform(0.2, 2.0, 3))))
    sets.append(("n4", x4, rng.uniform(-2.0, 2.0, 4)))
    x5 = np.cumsum(np.array([0.5, 1.3, 0.013, 0.9, 2.1]))
    sets.append(("n5_tiny_gap", x5, rng.uniform(-2.0, 2.0, 5)))
    # 12 points, gaps spread over 3.5 decades, on a smooth curve plus noise
    # (a wiggly random y on 1e-3 gaps would give slopes of 1e3 and more).
    x12 = np.cumsum(np.concatenate(([0.2], 10.0 ** rng.uniform(-3.0, 0.5, 11))))
    y12 = np.sin(1.3 * x12) + 0.5 * np.cos(0.4 * x12) + 0.01 * rng.standard_normal(12)
    sets.append(("n12_very_unequal", x12, y12))
    # 40 points, gaps 0.01..1.
    x40 = np.cumsum(np.concatenate(([-3.0], rng.uniform(0.01, 1.0, 39))))
    y40 = np.sin(x40) + 0.3 * x40 + 0.1 * rng.standard_normal(40)
    sets.append(("n40", x40, y40))
    return sets


def evaluation_points(rng, x):
    """Every knot, 4 points outside [x0, xn], and random points inside."""
    span = x[-1] - x[0]
    outside = [x[0] - 0.5 * span, x[0] - 1e-3 * span, x[-1] + 1e-3 * span, x[-1] + 0.5 * span]
    inside = rng.uniform(x[0], x[-1], max(EVAL_POINTS - len(x) - len(outside), 10))
    return np.sort(np.concatenate((x, outside, inside)))


def lit(value):
    """A C++ double literal that round-trips (Python's shortest repr)."""
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"non-finite reference value {value!r}")
    return repr(value)


def vector(values, indent):
    items = [lit(v) for v in values]
    lines, line = [], ""
    for item in items:
        if line and len(line) + len(item) + 2 > 96 - indent:
            lines.append(line)
            line = ""
        line += item + ", "
    lines.append(line)
    pad = " " * indent
    return "{\n" + "\n".join(pad + "  " + ln.rstrip() for ln in lines) + "\n" + pad + "}"


def emit_case(out, name, bc_repr, ends, x, y, cs, xe):
    c = cs.c  # shape (4, pieces)
    assert c.shape == (4, len(x) - 1)
    out.append("    {")
    out.append(f'      "{name}",')
    out.append(f"      {cpp_string(bc_repr)},")
    out.append(f"      {{{ends[0][0]}, {lit(ends[0][1])}}},")
    out.append(f"      {{{ends[1][0]}, {lit(ends[1][1])}}},")
    out.append(f"      {vector(x, 6)},")
    out.append(f"      {vector(y, 6)},")
    out.append("      {")
    for i in range(c.shape[1]):
        out.append("        {" + ", ".join(lit(c[k, i]) for k in range(4)) + "},")
    out.append("      },")
    out.append(f"      {vector(xe, 6)},")
    out.append(f"      {vector(cs(xe), 6)},")
    out.append(f"      {vector(cs(xe, 1), 6)},")
    out.append(f"      {vector(cs(xe, 2), 6)},")
    out.append("    },")


def cpp_string(text):
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def generate():
    rng = np.random.default_rng(SEED)
    out = [
        "// GENERATED by tools/gen_spline_reference.py -- do not edit",
        f"// scipy {scipy.__version__}, numpy {np.__version__}, seed {SEED}.",
        "// Regenerate from the repository root:",
        "//   /usr/bin/python3 tools/gen_spline_reference.py > tests/data/spline_reference.hpp",
        "#pragma once",
        "",
        "#include <array>",
        "#include <vector>",
        "",
        "namespace twolink_test::spline_reference {",
        "",
        f'inline constexpr const char* scipy_version = "{scipy.__version__}";',
        "",
        "/// One end as scipy's (order, value): order 1 first derivative, 2 second",
        "/// derivative, 0 not-a-knot (value unused).",
        "struct End {",
        "  int order;",
        "  double value;",
        "};",
        "",
        "struct Case {",
        "  const char* name;",
        "  const char* bc_type;  // as passed to scipy",
        "  End start, end;",
        "  std::vector<double> x, y;",
        "  std::vector<std::array<double, 4>> c;  // c[i][k] = scipy's c[k, i]",
        "  std::vector<double> xe;                // evaluation points",
        "  std::vector<double> value, d1, d2;     // spline, 1st, 2nd derivative at xe",
        "};",
        "",
        "inline const std::vector<Case>& cases() {",
        "  static const std::vector<Case> all = {",
    ]
    for set_name, x, y in knot_sets(rng):
        xe = evaluation_points(rng, x)
        for bc_name, bc_type, ends in BOUNDARY_CONDITIONS:
            cs = CubicSpline(x, y, bc_type=bc_type)
            emit_case(out, f"{set_name}_{bc_name}", bc_type, ends, x, y, cs, xe)
    out += ["  };", "  return all;", "}", "", "}  // namespace twolink_test::spline_reference", ""]
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", help="write here instead of to stdout")
    args = parser.parse_args()
    text = generate()
    if args.output:
        with open(args.output, "w", encoding="utf-8") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
