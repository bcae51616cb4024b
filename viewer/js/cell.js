// The arm's cell on the y-z plane: each obstacle where its motion law puts it at
// the current time, the required clearance as a faint band around it, its name,
// and the arm's bodies (the link capsules and the tool disc). Distances are not
// computed here: the plan's clearance column says how close the arm is.
"use strict";

const TwolinkCell = (() => {
  const colors = {
    obstacle: "rgba(140, 86, 75, 0.30)",
    obstacleEdge: "rgba(110, 60, 50, 0.9)",
    name: "#4a2a22",
    clearance: "rgba(140, 86, 75, 0.13)",
    body: "rgba(26, 58, 107, 0.16)",
    tooClose: "rgba(214, 39, 40, 0.40)",
  };

  // The shape's offset [dy, dz] [m] at time t [s], as ObstacleMotion::offset_at
  // (src/cell/cell.cpp) computes it: a velocity from t = 0 (zero before), or the
  // waypoints [t, dy, dz] linear between and held before the first and after the last.
  function offsetAt(motion, t) {
    if (!motion) return [0, 0];
    if (motion.velocity) {
      const since = Math.max(t, 0);
      return [motion.velocity[0] * since, motion.velocity[1] * since];
    }
    const w = motion.waypoints || [];
    if (w.length === 0) return [0, 0];
    if (t <= w[0][0]) return [w[0][1], w[0][2]];
    const last = w[w.length - 1];
    if (t >= last[0]) return [last[1], last[2]];
    let i = 1;  // the first waypoint after t (the times increase)
    while (!(t < w[i][0])) ++i;
    const a = w[i - 1];
    const b = w[i];
    const u = (t - a[0]) / (b[0] - a[0]);
    return [a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])];
  }

  // The obstacle at time t: {circle: [y, z, r]} or {polygon: [[y, z], ...]}, and
  // `label`, the point its name is written at [m].
  function shapeAt(o, t) {
    const [dy, dz] = offsetAt(o.motion, t);
    if (o.circle) {
      const c = [o.circle.center[0] + dy, o.circle.center[1] + dz];
      return { circle: [c[0], c[1], o.circle.radius], label: c };
    }
    const polygon = o.polygon.map((p) => [p[0] + dy, p[1] + dz]);
    const mean = (k) => polygon.reduce((sum, p) => sum + p[k], 0) / polygon.length;
    return { polygon, label: [mean(0), mean(1)] };
  }

  // [lo, hi] corners [m] of everything the cell draws over [t0, t1]: an offset is
  // linear between the ends and the waypoint times, so its extremes lie there.
  function bounds(cell, t0, t1) {
    let lo = [Infinity, Infinity];
    let hi = [-Infinity, -Infinity];
    const grow = cell.clearance;
    for (const o of cell.obstacles) {
      const times = [t0, t1];
      for (const w of (o.motion && o.motion.waypoints) || [])
        if (w[0] > t0 && w[0] < t1) times.push(w[0]);
      for (const t of times) {
        const s = shapeAt(o, t);
        const points = s.circle
          ? [[s.circle[0] - s.circle[2], s.circle[1] - s.circle[2]],
            [s.circle[0] + s.circle[2], s.circle[1] + s.circle[2]]]
          : s.polygon;
        for (const p of points) {
          lo = [Math.min(lo[0], p[0] - grow), Math.min(lo[1], p[1] - grow)];
          hi = [Math.max(hi[0], p[0] + grow), Math.max(hi[1], p[1] + grow)];
        }
      }
    }
    return [lo, hi];
  }

  // The outline of shape `s` as the current path of g, in the plane's pixels.
  function outline(g, plane, s) {
    if (s.circle) {
      const [x, z] = plane.px(s.circle[0], s.circle[1]);
      g.moveTo(x + s.circle[2] * plane.scale, z);
      g.arc(x, z, s.circle[2] * plane.scale, 0, 2 * Math.PI);
      return;
    }
    s.polygon.forEach((p, k) => {
      const [x, z] = plane.px(p[0], p[1]);
      if (k === 0) g.moveTo(x, z);
      else g.lineTo(x, z);
    });
    g.closePath();
  }

  // The obstacles at `time`, each with its required clearance: a band of that
  // width outside it (a round-joined stroke twice as wide, clipped to the outside,
  // has the offset outline as its edge).
  function drawObstacles(g, plane, cell, time) {
    for (const o of cell.obstacles) {
      const s = shapeAt(o, time);
      if (cell.clearance > 0) {
        g.save();
        g.beginPath();
        g.rect(0, 0, plane.width, plane.height);
        outline(g, plane, s);
        g.clip("evenodd");
        g.beginPath();
        outline(g, plane, s);
        g.strokeStyle = colors.clearance;
        g.lineWidth = 2 * cell.clearance * plane.scale;
        g.lineJoin = "round";
        g.stroke();
        g.restore();
      }
      g.beginPath();
      outline(g, plane, s);
      g.fillStyle = colors.obstacle;
      g.fill();
      g.strokeStyle = colors.obstacleEdge;
      g.lineWidth = 1.5;
      g.stroke();
      const [x, z] = plane.px(s.label[0], s.label[1]);
      g.fillStyle = colors.name;
      g.font = "11px sans-serif";
      g.textAlign = "center";
      g.fillText(o.name, x, z + 4);
      g.textAlign = "left";
    }
  }

  // The arm's bodies at joint angles phi: link 1 from the shoulder to the elbow and
  // link 2 from the elbow to the tip as capsules, the tool a disc at the tip; in red
  // when the plan's clearance at the current sample is below the required one.
  function drawBodies(g, plane, arm, cell, phi, tooClose) {
    const elbow = TwolinkData.elbowOf(arm, phi[0]);
    const tip = TwolinkData.tipOf(arm, phi[0], phi[1]);
    const color = tooClose ? colors.tooClose : colors.body;
    const links = [[[0, 0], elbow, cell.link_radius[0]], [elbow, tip, cell.link_radius[1]]];
    g.strokeStyle = color;
    g.lineCap = "round";
    for (const [from, to, radius] of links) {
      if (!(radius > 0)) continue;
      const a = plane.px(from[0], from[1]);
      const b = plane.px(to[0], to[1]);
      g.lineWidth = 2 * radius * plane.scale;
      g.beginPath();
      g.moveTo(a[0], a[1]);
      g.lineTo(b[0], b[1]);
      g.stroke();
    }
    if (cell.tool_radius > 0) {
      const [x, z] = plane.px(tip[0], tip[1]);
      g.fillStyle = color;
      g.beginPath();
      g.arc(x, z, cell.tool_radius * plane.scale, 0, 2 * Math.PI);
      g.fill();
    }
  }

  return { colors, offsetAt, shapeAt, bounds, drawObstacles, drawBodies };
})();
