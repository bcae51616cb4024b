// The page: reads the embedded plan, builds the plane and the plots, runs the
// controls (play/pause, slider, speed, frame step, keys) and exposes the test
// interface window.twolink = {duration, sampleCount, seek(t), state()}.
"use strict";

(() => {
  const data = JSON.parse(document.getElementById("twolink-data").textContent);
  const samples = TwolinkData.decodeTable(data.samples);
  const count = samples.t.length;
  const duration = data.duration;
  const speeds = [0.1, 0.25, 0.5, 1, 2, 5, 10];
  const cell = data.cell || null;

  // A simulated run, drawn as a ghost arm with its own tip path.
  let simulation = null;
  if (data.simulation) {
    simulation = TwolinkData.decodeTable(data.simulation);
    if (simulation.t.length < 2) simulation = null;
    else {
      simulation.tipY = new Float64Array(simulation.t.length);
      simulation.tipZ = new Float64Array(simulation.t.length);
      for (let k = 0; k < simulation.t.length; ++k) {
        const tip = TwolinkData.tipOf(data.arm, simulation.phi1[k], simulation.phi2[k]);
        simulation.tipY[k] = tip[0];
        simulation.tipZ[k] = tip[1];
      }
    }
  }

  function header() {
    const method = data.variant ? `${data.method} (${data.variant})` : data.method;
    document.getElementById("title").textContent = data.title;
    const parts = [`method ${method}`, `${data.knot_count} knots`,
      `duration ${duration.toFixed(3)} s`];
    const b = data.binding;
    if (b) {
      const which = b.joint ? `${b.quantity} of joint ${b.joint}` : b.quantity;
      parts.push(`binding limit: ${which} at ${(100 * b.ratio).toFixed(1)} % (t = ${b.t.toFixed(2)} s)`);
    }
    const near = cell && cell.min_clearance;
    if (near)
      parts.push(`closest ${near.distance.toFixed(4)} m: ${near.body} to '${near.obstacle}' ` +
        `(t = ${near.t.toFixed(2)} s)`);
    if (cell && cell.waits && cell.waits.length)
      parts.push(`${cell.waits.length} wait(s) for moving obstacles, ` +
        `${cell.delay_s.toFixed(3)} s later than without them`);
    document.getElementById("facts").textContent = parts.join(" \u00b7 ");
    const status = document.getElementById("status");
    const ok = data.status.code === "ok";
    status.textContent = ok ? "status ok: within every limit"
      : `status ${data.status.code}: ${data.status.message}`;
    status.className = ok ? "ok" : "bad";
    document.title = `${data.title} - twolink viewer`;
  }

  function legend() {
    const c = TwolinkPlane.colors;
    const items = [[c.link, "arm now"], [c.trace, "tip trace"], [c.path, "planned path"],
      [c.knot, "knots"], [c.reach, "reach"]];
    if (data.binding) items.push([c.binding, "pose of the binding limit"]);
    if (simulation) items.push([c.ghost, data.simulation.label || "simulation"]);
    if (cell) {
      const k = TwolinkCell.colors;
      items.push([k.obstacleEdge, "obstacles"]);
      if (cell.clearance > 0) items.push([k.clearance, "required clearance"]);
      items.push([k.body, "link capsules, tool"], [k.tooClose, "closer than required"]);
      if (cell.waits && cell.waits.length) items.push([TwolinkPlots.waitColor, "waits (plots)"]);
    }
    const box = document.getElementById("plane-legend");
    for (const [color, label] of items) {
      const item = document.createElement("span");
      const swatch = document.createElement("i");
      swatch.style.background = color;
      item.append(swatch, label);
      box.append(item);
    }
  }

  header();
  legend();
  const plane = new TwolinkPlane.Plane(document.getElementById("plane"), data, samples, simulation);
  const slider = document.getElementById("slider");
  const timeLabel = document.getElementById("time");
  const readout = document.getElementById("readout");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  slider.max = String(duration);

  let current = TwolinkData.stateAt(samples, data.arm, 0);
  let ghost = null;
  // The plan's least distance to the obstacles at the sample nearest to the current
  // time (trajectory.csv's clearance column), and whether it is below the required one.
  const clearanceNow = () => (samples.clearance ? samples.clearance[current.index] : null);
  const tooClose = () => clearanceNow() !== null && clearanceNow() < cell.clearance;
  let playing = false;
  let lastFrame = null;

  function render() {
    plane.draw(current, ghost, tooClose());
    plots.show(current.t);
    slider.value = String(current.t);
    timeLabel.textContent = `t = ${current.t.toFixed(3)} s / ${duration.toFixed(3)} s`;
    const f = (v) => (Number.isFinite(v) ? v.toFixed(4) : "-");
    readout.textContent = `phi = (${f(current.phi[0])}, ${f(current.phi[1])}) rad   ` +
      `dphi = (${f(current.dphi[0])}, ${f(current.dphi[1])}) rad/s   ` +
      `tip = (${f(current.tip[0])}, ${f(current.tip[1])}) m` +
      (clearanceNow() === null ? "" : `   clearance = ${f(clearanceNow())} m` +
        (tooClose() ? ` < ${f(cell.clearance)} m required` : ""));
    readout.className = tooClose() ? "bad" : "";
  }

  // The state changes at once (state() tells it); the drawing follows at the next
  // frame, once however many seeks came before it (a dragged slider, a test).
  let renderPending = false;
  function setTime(t) {
    const time = Math.min(duration, Math.max(0, Number(t)));
    if (!Number.isFinite(time)) return;
    current = TwolinkData.stateAt(samples, data.arm, time);
    ghost = simulation ? TwolinkData.stateAt(simulation, data.arm, time) : null;
  }

  function seek(t) {
    setTime(t);
    if (renderPending) return;
    renderPending = true;
    requestAnimationFrame(() => {
      renderPending = false;
      render();
    });
  }

  const plots = new TwolinkPlots.Plots(document.getElementById("plots"), data, samples, seek);

  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? "Pause" : "Play";
    if (on) {
      if (current.t >= duration) seek(0);
      lastFrame = null;
      requestAnimationFrame(frame);
    }
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      const t = current.t + ((now - lastFrame) / 1000) * Number(speedSelect.value);
      setTime(t);
      render();
      if (t >= duration) {
        setPlaying(false);
        return;
      }
    }
    lastFrame = now;
    requestAnimationFrame(frame);
  }

  // One sample forward or back from the current time.
  function step(direction) {
    setPlaying(false);
    const i = TwolinkData.interval(samples.t, current.t);
    let k = i + 1;
    if (direction < 0) k = samples.t[i] < current.t ? i : i - 1;
    seek(samples.t[Math.min(count - 1, Math.max(0, k))]);
  }

  function changeSpeed(direction) {
    const k = speeds.indexOf(Number(speedSelect.value));
    speedSelect.value = String(speeds[Math.min(speeds.length - 1, Math.max(0, k + direction))]);
  }

  playButton.addEventListener("click", () => setPlaying(!playing));
  document.getElementById("back").addEventListener("click", () => step(-1));
  document.getElementById("forward").addEventListener("click", () => step(1));
  slider.addEventListener("input", () => {
    setPlaying(false);
    seek(Number(slider.value));
  });
  document.addEventListener("keydown", (e) => {
    if (e.target === speedSelect) return;  // the select's own arrow keys
    const keys = {
      " ": () => setPlaying(!playing),
      ArrowRight: () => step(1),
      ArrowLeft: () => step(-1),
      ArrowUp: () => changeSpeed(1),
      ArrowDown: () => changeSpeed(-1),
    };
    if (!keys[e.key]) return;
    e.preventDefault();
    keys[e.key]();
  });
  window.addEventListener("resize", () => {
    plane.resize();
    plots.resize();
    render();
  });

  window.twolink = {
    duration,
    sampleCount: count,
    seek,
    state: () => ({
      t: current.t,
      phi: current.phi.slice(),
      tip: current.tip.slice(),
      dphi: current.dphi.slice(),
      playing,
      ghost: ghost ? { phi: ghost.phi.slice() } : null,
      obstacles: cell ? cell.obstacles.map((o) => ({
        name: o.name, offset: TwolinkCell.offsetAt(o.motion, current.t) })) : [],
      clearance: clearanceNow(),
      tooClose: tooClose(),
    }),
  };

  setTime(0);
  render();
  // uPlot finishes its first drawing in a microtask: ready at the next frame.
  requestAnimationFrame(() => {
    document.documentElement.dataset.ready = "true";
  });
})();
