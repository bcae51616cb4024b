// The plan's data: decoding the embedded columns, and the motion between samples.
"use strict";

const TwolinkData = (() => {
  const bytesPerValue = { float64: 8, float32: 4 };

  // One column: {dtype, base64} of little-endian values, as io/viewer.cpp writes them.
  function decodeColumn(column, name) {
    const size = bytesPerValue[column.dtype];
    if (!size) throw new Error(`column ${name}: unknown dtype ${column.dtype}`);
    const text = atob(column.base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    if (bytes.length % size !== 0) throw new Error(`column ${name}: ${bytes.length} bytes`);
    const view = new DataView(bytes.buffer);
    const values = new Float64Array(bytes.length / size);
    for (let i = 0; i < values.length; ++i)
      values[i] = size === 8 ? view.getFloat64(8 * i, true) : view.getFloat32(4 * i, true);
    return values;
  }

  // {name: Float64Array} of a {columns: {name: {dtype, base64}}} entry.
  function decodeTable(table) {
    const out = {};
    for (const [name, column] of Object.entries(table.columns))
      out[name] = decodeColumn(column, name);
    return out;
  }

  // The index i with t[i] <= time < t[i + 1], clamped to [0, t.length - 2].
  function interval(t, time) {
    let lo = 0;
    let hi = t.length - 1;
    if (time <= t[0]) return 0;
    if (time >= t[hi]) return hi - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  // Quintic Hermite on one interval of length h from position, velocity and
  // acceleration at both ends: the polynomial that matches all six, so a motion
  // of degree five or less (a cubic spline piece, a constant-jerk stage) comes
  // back exactly. Returns [position, velocity, acceleration] at s in [0, 1].
  function hermite5(p0, v0, a0, p1, v1, a1, h, s) {
    const s2 = s * s;
    const s3 = s2 * s;
    const s4 = s3 * s;
    const s5 = s4 * s;
    const h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
    const h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
    const h2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
    const h3 = 0.5 * (s3 - 2 * s4 + s5);
    const h4 = -4 * s3 + 7 * s4 - 3 * s5;
    const h5 = 10 * s3 - 15 * s4 + 6 * s5;
    // d/ds of each basis function, divided by h for d/dt.
    const d0 = -30 * s2 + 60 * s3 - 30 * s4;
    const d1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
    const d2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
    const d3 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
    const d4 = -12 * s2 + 28 * s3 - 15 * s4;
    const d5 = 30 * s2 - 60 * s3 + 30 * s4;
    const e0 = -60 * s + 180 * s2 - 120 * s3;
    const e1 = -36 * s + 96 * s2 - 60 * s3;
    const e2 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3);
    const e3 = 0.5 * (6 * s - 24 * s2 + 20 * s3);
    const e4 = -24 * s + 84 * s2 - 60 * s3;
    const e5 = 60 * s - 180 * s2 + 120 * s3;
    const hh = h * h;
    const p = h0 * p0 + h1 * h * v0 + h2 * hh * a0 + h3 * hh * a1 + h4 * h * v1 + h5 * p1;
    const v = (d0 * p0 + d1 * h * v0 + d2 * hh * a0 + d3 * hh * a1 + d4 * h * v1 + d5 * p1) / h;
    const a = (e0 * p0 + e1 * h * v0 + e2 * hh * a0 + e3 * hh * a1 + e4 * h * v1 + e5 * p1) / hh;
    return [p, v, a];
  }

  // The tip of the arm at joint angles phi (the arm's forward kinematics).
  function tipOf(arm, phi1, phi2) {
    return [
      arm.l1 * Math.cos(phi1) + arm.l2 * Math.cos(phi1 + phi2),
      arm.l1 * Math.sin(phi1) + arm.l2 * Math.sin(phi1 + phi2),
    ];
  }

  function elbowOf(arm, phi1) {
    return [arm.l1 * Math.cos(phi1), arm.l1 * Math.sin(phi1)];
  }

  // The state at `time` of sampled joint motion s (t, phi1, phi2, dphi1, ...):
  // at a sample's time that sample itself, in between the quintic through the two
  // samples around it. Without dphi/ddphi columns (a simulation), linear.
  function stateAt(s, arm, time) {
    const i = interval(s.t, time);
    const h = s.t[i + 1] - s.t[i];
    const u = Math.min(1, Math.max(0, (time - s.t[i]) / h));
    if (u === 0 || u === 1) {
      const k = u === 0 ? i : i + 1;
      const phi = [s.phi1[k], s.phi2[k]];
      const tip = s.y && s.z ? [s.y[k], s.z[k]] : tipOf(arm, phi[0], phi[1]);
      const dphi = s.dphi1 ? [s.dphi1[k], s.dphi2[k]] : [NaN, NaN];
      const ddphi = s.ddphi1 ? [s.ddphi1[k], s.ddphi2[k]] : [NaN, NaN];
      return { t: time, index: k, phi, dphi, ddphi, tip };
    }
    const joint = (j) => {
      const p = s[`phi${j}`];
      if (!s.dphi1) return [p[i] + u * (p[i + 1] - p[i]), NaN, NaN];
      const v = s[`dphi${j}`];
      const a = s[`ddphi${j}`];
      return hermite5(p[i], v[i], a[i], p[i + 1], v[i + 1], a[i + 1], h, u);
    };
    const j1 = joint(1);
    const j2 = joint(2);
    const phi = [j1[0], j2[0]];
    return {
      t: time,
      index: u < 0.5 ? i : i + 1,
      phi,
      dphi: [j1[1], j2[1]],
      ddphi: [j1[2], j2[2]],
      tip: tipOf(arm, phi[0], phi[1]),
    };
  }

  // Linear interpolation of y(x) on increasing x, clamped at the ends.
  function lerpAt(x, y, at) {
    const i = interval(x, at);
    const u = Math.min(1, Math.max(0, (at - x[i]) / (x[i + 1] - x[i])));
    return y[i] + u * (y[i + 1] - y[i]);
  }

  return { decodeColumn, decodeTable, interval, hermite5, tipOf, elbowOf, stateAt, lerpAt };
})();
