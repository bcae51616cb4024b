// The time plots (uPlot): joint angles, velocities, accelerations, jerks, torques and
// the tip speed with their limits, one cursor at the current time in every plot,
// hover values in the legends (synchronised), click to seek; where the data has
// them, program moves, dwells, corners and a cell's waits on the time axis and a
// clearance plot.
"use strict";

const TwolinkPlots = (() => {
  const jointColors = ["#1f77b4", "#2ca02c"];
  const capColor = "rgba(214, 39, 40, 0.85)";
  const waitColor = "rgba(140, 86, 75, 0.16)";
  const format = (v) => {
    if (v == null || Number.isNaN(v)) return "-";
    return v !== 0 && Math.abs(v) < 1e-3 ? v.toExponential(2) : v.toPrecision(4);
  };

  // uPlot draws a gap at null, not at NaN.
  const withGaps = (values) => Array.from(values, (v) => (Number.isFinite(v) ? v : null));

  // The specs of the plots the data supports.
  function specs(data, s) {
    const L = data.limits;
    const joints = (prefix, label) => [1, 2].map((j) => ({
      label: `${label}${j}`, values: s[`${prefix}${j}`], color: jointColors[j - 1],
    }));
    // A joint's limits are dashed lines in the joint's colour.
    const symmetric = (pair) => (pair ? pair.map((v, j) => ({ values: [-v, v], color: jointColors[j] }))
      : []);
    const list = [
      { key: "phi", title: "joint angles [rad]", series: joints("phi", "phi"),
        limits: L.position ? L.position.map((v, j) => ({ values: v, color: jointColors[j] })) : [] },
      { key: "velocity", title: "joint velocities [rad/s]", series: joints("dphi", "dphi"),
        limits: symmetric(L.velocity) },
      { key: "acceleration", title: "joint accelerations [rad/s\u00b2]",
        series: joints("ddphi", "ddphi"), limits: symmetric(L.acceleration) },
      { key: "jerk", title: "joint jerks [rad/s\u00b3]", series: joints("dddphi", "dddphi"),
        limits: symmetric(L.jerk) },
      { key: "torque", title: "joint torques [N m]", series: joints("tau", "tau"),
        limits: symmetric(L.torque) },
    ];
    const speed = [{ label: "tip speed", values: s.speed, color: "#1f77b4" }];
    if (s.profile_speed)
      speed.push({ label: "profile", values: withGaps(s.profile_speed), color: "#000", dash: [6, 4] });
    list.push({ key: "speed", title: "tip speed [m/s]", series: speed,
      limits: L.speed != null ? [{ values: [L.speed], color: capColor }] : [] });
    // The least distance of the arm's bodies to the obstacles, the required one dashed.
    if (data.cell && s.clearance)
      list.push({ key: "clearance", title: "clearance [m]",
        series: [{ label: "clearance", values: s.clearance, color: "#8c564b" }],
        limits: [{ values: [data.cell.clearance], color: capColor }] });
    return list;
  }

  // Dashed limit lines, the binding peak's time, and program marks, under the curves.
  function drawMarks(u, spec, data) {
    const g = u.ctx;
    const { left, top, width, height } = u.bbox;
    g.save();
    g.beginPath();
    g.rect(left, top, width, height);
    g.clip();
    const xAt = (t) => u.valToPos(t, "x", true);
    const px = u.pxRatio || window.devicePixelRatio || 1;  // canvas pixels per CSS pixel
    for (const m of data.moves || []) {
      if (m.kind !== "dwell") continue;
      g.fillStyle = "rgba(127, 127, 127, 0.12)";
      g.fillRect(xAt(m.t_from), top, xAt(m.t_to) - xAt(m.t_from), height);
    }
    // Where the arm rests for a moving obstacle.
    for (const w of (data.cell && data.cell.waits) || []) {
      g.fillStyle = waitColor;
      g.fillRect(xAt(w.t_start), top, xAt(w.t_end) - xAt(w.t_start), height);
    }
    g.lineWidth = px;
    for (const m of data.moves || []) {
      g.strokeStyle = "rgba(80, 80, 80, 0.5)";
      g.setLineDash([2 * px, 3 * px]);
      g.beginPath();
      g.moveTo(xAt(m.t_from), top);
      g.lineTo(xAt(m.t_from), top + height);
      g.stroke();
    }
    for (const t of data.corners || []) {
      g.fillStyle = "rgba(80, 80, 80, 0.8)";
      g.beginPath();
      g.moveTo(xAt(t) - 4 * px, top);
      g.lineTo(xAt(t) + 4 * px, top);
      g.lineTo(xAt(t), top + 7 * px);
      g.fill();
    }
    if (data.binding) {
      g.strokeStyle = "rgba(255, 127, 14, 0.8)";
      g.setLineDash([4 * px, 3 * px]);
      g.beginPath();
      g.moveTo(xAt(data.binding.t), top);
      g.lineTo(xAt(data.binding.t), top + height);
      g.stroke();
    }
    g.lineWidth = 1.5 * px;
    g.setLineDash([6 * px, 4 * px]);
    for (const limit of spec.limits) {
      g.strokeStyle = limit.color;
      for (const v of limit.values) {
        const y = u.valToPos(v, "y", true);
        g.beginPath();
        g.moveTo(left, y);
        g.lineTo(left + width, y);
        g.stroke();
      }
    }
    g.restore();
  }

  class Plots {
    // onSeek(t) is called on a click in a plot.
    constructor(container, data, samples, onSeek) {
      this.container = container;
      this.hovering = false;
      this.plots = [];
      this.cursors = [];
      for (const spec of specs(data, samples)) {
        const box = document.createElement("div");
        box.className = "plot";
        box.dataset.key = spec.key;
        container.appendChild(box);
        const limitValues = spec.limits.flatMap((l) => l.values);
        const options = {
          title: spec.limits.length ? `${spec.title}, limits dashed` : spec.title,
          width: 400,
          height: 200,
          cursor: { sync: { key: "twolink" }, drag: { x: false, y: false }, points: { size: 6 } },
          legend: { live: true },
          scales: {
            x: { time: false },
            y: {
              range: (u, lo, hi) => {
                const all = [lo, hi, ...limitValues].filter(Number.isFinite);
                let a = Math.min(...all);
                let b = Math.max(...all);
                if (a === b) { a -= 1; b += 1; }
                const pad = 0.06 * (b - a);
                return [a - pad, b + pad];
              },
            },
          },
          axes: [{ size: 30 }, { size: 52 }],
          series: [
            { label: "t [s]", value: (u, v) => (v == null ? "-" : v.toFixed(3)) },
            ...spec.series.map((c) => ({
              label: c.label, stroke: c.color, width: 1.5, dash: c.dash, value: (u, v) => format(v),
            })),
          ],
          hooks: { drawClear: [(u) => drawMarks(u, spec, data)] },
        };
        const x = spec.x || samples.t;
        const plot = new uPlot(options, [x, ...spec.series.map((c) => c.values)], box);
        plot.over.addEventListener("click", (e) => onSeek(plot.posToVal(e.offsetX, "x")));
        // Hovering shows the values under the mouse; otherwise those at the current time.
        plot.over.addEventListener("mouseenter", () => { this.hovering = true; });
        plot.over.addEventListener("mouseleave", () => {
          this.hovering = false;
          setTimeout(() => this.show(this.time), 0);
        });
        const cursor = document.createElement("div");
        cursor.className = "now";
        plot.over.appendChild(cursor);
        this.plots.push(plot);
        this.cursors.push(cursor);
      }
      this.resize();
    }

    resize() {
      const rect = this.container.getBoundingClientRect();
      const columns = rect.width > 700 ? 2 : 1;
      const rows = Math.ceil(this.plots.length / columns);
      const chrome = 52;  // [px] a plot's title and legend rows
      const box = Math.floor(rect.width / columns) - 4;  // [px] a plot's box, 4 px apart
      const width = box - 10;  // its padding and border
      const height = Math.max(90, Math.floor(rect.height / rows) - chrome);
      for (const p of this.plots) {
        p.root.parentElement.style.width = `${box}px`;
        p.setSize({ width, height });
      }
      this.show(this.time || 0);
    }

    // Moves the current-time line of every plot to `time`; the legends show the
    // values of the sample nearest to it unless the mouse is over a plot.
    show(time) {
      this.time = time;
      this.plots.forEach((p, k) => {
        const x = p.valToPos(time, "x");
        this.cursors[k].style.left = `${x}px`;
        if (this.hovering) return;
        const t = p.data[0];
        const i = TwolinkData.interval(t, time);
        p.setLegend({ idx: time - t[i] <= t[i + 1] - time ? i : i + 1 }, false);
      });
    }
  }

  return { Plots, waitColor };
})();
