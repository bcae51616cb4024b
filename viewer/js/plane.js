// The y-z plane on a canvas: reach circle, knots, the planned tip path, the arm at
// the current time with its trace, the pose of the binding limit and, where the
// data has them, a simulated (ghost) arm and the cell (js/cell.js).
"use strict";

const TwolinkPlane = (() => {
  const colors = {
    grid: "#e6e6e6",
    axis: "#b8b8b8",
    label: "#666",
    reach: "#9a9a9a",
    path: "#c9c9c9",
    knot: "#555",
    trace: "#1f77b4",
    link: "#1a3a6b",
    joint: "#ffffff",
    tip: "#d62728",
    binding: "rgba(255, 127, 14, 0.55)",
    ghost: "rgba(120, 120, 120, 0.55)",
  };

  // A step of 1, 2 or 5 times a power of ten giving about `count` grid lines over `span`.
  function niceStep(span, count) {
    const raw = span / count;
    const power = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) if (m * power >= raw) return m * power;
    return 10 * power;
  }

  class Plane {
    constructor(canvas, data, samples, simulation) {
      this.canvas = canvas;
      this.data = data;
      this.samples = samples;
      this.simulation = simulation;
      this.cell = data.cell || null;
      const reach = data.arm.l1 + data.arm.l2;
      let lo = [-reach, -reach];
      let hi = [reach, reach];
      if (this.cell) {
        const [clo, chi] = TwolinkCell.bounds(this.cell, 0, data.duration);
        lo = [Math.min(lo[0], clo[0]), Math.min(lo[1], clo[1])];
        hi = [Math.max(hi[0], chi[0]), Math.max(hi[1], chi[1])];
      }
      const margin = 0.06 * Math.max(hi[0] - lo[0], hi[1] - lo[1]);
      this.lo = [lo[0] - margin, lo[1] - margin];
      this.hi = [hi[0] + margin, hi[1] + margin];
      this.resize();
    }

    resize() {
      const ratio = window.devicePixelRatio || 1;
      const rect = this.canvas.getBoundingClientRect();
      this.width = Math.max(50, rect.width);
      this.height = Math.max(50, rect.height);
      this.canvas.width = Math.round(this.width * ratio);
      this.canvas.height = Math.round(this.height * ratio);
      this.ratio = ratio;
      const pad = 28;  // [px] room for the axis labels
      const sx = (this.width - 2 * pad) / (this.hi[0] - this.lo[0]);
      const sz = (this.height - 2 * pad) / (this.hi[1] - this.lo[1]);
      this.scale = Math.min(sx, sz);  // [px/m], equal on both axes
      this.cy = this.width / 2 - this.scale * (this.lo[0] + this.hi[0]) / 2;
      this.cz = this.height / 2 + this.scale * (this.lo[1] + this.hi[1]) / 2;
      this.background = null;
    }

    px(y, z) {
      return [this.cy + this.scale * y, this.cz - this.scale * z];
    }

    // Grid, reach circle, planned path, knots and the binding pose: drawn once a size.
    drawBackground() {
      const off = document.createElement("canvas");
      off.width = this.canvas.width;
      off.height = this.canvas.height;
      const g = off.getContext("2d");
      g.scale(this.ratio, this.ratio);
      g.fillStyle = "#fff";
      g.fillRect(0, 0, this.width, this.height);
      this.drawGrid(g);
      const reach = this.data.arm.l1 + this.data.arm.l2;
      const [ox, oz] = this.px(0, 0);
      g.setLineDash([5, 4]);
      g.strokeStyle = colors.reach;
      g.lineWidth = 1;
      g.beginPath();
      g.arc(ox, oz, reach * this.scale, 0, 2 * Math.PI);
      g.stroke();
      g.setLineDash([]);
      this.polyline(g, this.samples.y, this.samples.z, this.samples.t.length, colors.path, 3);
      if (this.simulation && this.simulation.tipY) {
        g.setLineDash([4, 3]);
        this.polyline(g, this.simulation.tipY, this.simulation.tipZ, this.simulation.tipY.length,
          colors.ghost, 1.5);
        g.setLineDash([]);
      }
      g.fillStyle = colors.knot;
      const knots = this.data.knots;
      for (let k = 0; k < knots.y.length; ++k) {
        const [x, z] = this.px(knots.y[k], knots.z[k]);
        g.beginPath();
        g.arc(x, z, 2.2, 0, 2 * Math.PI);
        g.fill();
      }
      const b = this.data.binding;
      if (b) {
        const st = TwolinkData.stateAt(this.samples, this.data.arm, b.t);
        this.drawArm(g, st.phi, colors.binding, colors.binding, 5);
        const [tx, tz] = this.px(st.tip[0], st.tip[1]);
        g.fillStyle = "#b35900";
        g.font = "12px sans-serif";
        const label = `binding limit, t = ${b.t.toFixed(2)} s`;
        // Right of the tip, or left of it where the canvas ends.
        const left = tx + 8 + g.measureText(label).width > this.width - 4;
        g.textAlign = left ? "right" : "left";
        g.fillText(label, left ? tx - 8 : tx + 8, tz - 8);
        g.textAlign = "left";
      }
      this.background = off;
    }

    drawGrid(g) {
      const step = niceStep(Math.max(this.hi[0] - this.lo[0], this.hi[1] - this.lo[1]), 8);
      g.lineWidth = 1;
      g.font = "11px sans-serif";
      g.fillStyle = colors.label;
      for (let y = Math.ceil(this.lo[0] / step) * step; y <= this.hi[0]; y += step) {
        const [x] = this.px(y, 0);
        g.strokeStyle = Math.abs(y) < step / 2 ? colors.axis : colors.grid;
        g.beginPath();
        g.moveTo(x, 0);
        g.lineTo(x, this.height);
        g.stroke();
        g.fillText(`${+y.toFixed(6)}`, x + 2, this.height - 4);
      }
      for (let z = Math.ceil(this.lo[1] / step) * step; z <= this.hi[1]; z += step) {
        const [, pz] = this.px(0, z);
        g.strokeStyle = Math.abs(z) < step / 2 ? colors.axis : colors.grid;
        g.beginPath();
        g.moveTo(0, pz);
        g.lineTo(this.width, pz);
        g.stroke();
        g.fillText(`${+z.toFixed(6)}`, 3, pz - 2);
      }
      g.fillStyle = "#333";
      g.font = "12px sans-serif";
      g.fillText("y [m]", this.width - 40, this.height - 16);
      g.fillText("z [m]", 6, 14);
    }

    polyline(g, ys, zs, count, color, width) {
      if (count < 2) return;
      g.strokeStyle = color;
      g.lineWidth = width;
      g.lineJoin = "round";
      g.beginPath();
      for (let k = 0; k < count; ++k) {
        const [x, z] = this.px(ys[k], zs[k]);
        if (k === 0) g.moveTo(x, z);
        else g.lineTo(x, z);
      }
      g.stroke();
    }

    drawArm(g, phi, linkColor, jointColor, width) {
      const elbow = TwolinkData.elbowOf(this.data.arm, phi[0]);
      const tip = TwolinkData.tipOf(this.data.arm, phi[0], phi[1]);
      const p0 = this.px(0, 0);
      const p1 = this.px(elbow[0], elbow[1]);
      const p2 = this.px(tip[0], tip[1]);
      g.strokeStyle = linkColor;
      g.lineWidth = width;
      g.lineCap = "round";
      g.beginPath();
      g.moveTo(p0[0], p0[1]);
      g.lineTo(p1[0], p1[1]);
      g.lineTo(p2[0], p2[1]);
      g.stroke();
      for (const p of [p0, p1]) {
        g.beginPath();
        g.arc(p[0], p[1], width * 0.9, 0, 2 * Math.PI);
        g.fillStyle = jointColor;
        g.fill();
        g.lineWidth = 2;
        g.stroke();
      }
      return p2;
    }

    // One frame: the arm in `state` (from TwolinkData.stateAt), `ghost` a second arm or
    // null; `tooClose` marks the arm's bodies (closer than the cell's clearance).
    draw(state, ghost, tooClose) {
      if (!this.background) this.drawBackground();
      const g = this.canvas.getContext("2d");
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.drawImage(this.background, 0, 0);
      g.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
      if (this.cell) TwolinkCell.drawObstacles(g, this, this.cell, state.t);
      // The trace so far: the samples up to the current time, then the tip itself.
      const s = this.samples;
      const last = TwolinkData.interval(s.t, state.t) + (state.t >= s.t[s.t.length - 1] ? 1 : 0);
      g.strokeStyle = colors.trace;
      g.lineWidth = 2.5;
      g.beginPath();
      for (let k = 0; k <= last; ++k) {
        const [x, z] = this.px(s.y[k], s.z[k]);
        if (k === 0) g.moveTo(x, z);
        else g.lineTo(x, z);
      }
      const [tx, tz] = this.px(state.tip[0], state.tip[1]);
      g.lineTo(tx, tz);
      g.stroke();
      if (this.cell)
        TwolinkCell.drawBodies(g, this, this.data.arm, this.cell, state.phi, tooClose);
      if (ghost) this.drawArm(g, ghost.phi, colors.ghost, "rgba(255,255,255,0.6)", 5);
      this.drawArm(g, state.phi, colors.link, colors.joint, 7);
      g.beginPath();
      g.arc(tx, tz, 5, 0, 2 * Math.PI);
      g.fillStyle = colors.tip;
      g.fill();
    }
  }

  return { Plane, colors };
})();
