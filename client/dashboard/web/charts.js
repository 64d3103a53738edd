// Charts drawn by uPlot (the maintained library the page embeds): the
// time-series charts of runs (one chart per channel, one series per run, so
// runs overlay and compare) and the sweep chart (one curve per combination
// of the other axes over the first axis). Redraws are coalesced to one per
// animation frame, so a fast stream never queues work behind the screen.

export const COLORS = ["#1d5fd1", "#d1431d", "#2a9d3a", "#9b3dc7", "#c79a1d", "#1da7b8", "#6b7380", "#e0609a"];
const RAD_TO_DEG = 180 / Math.PI;

// Angles arrive in rad (SI); charts show degrees, as the summary does.
export function displayUnit(unit) { return unit === "rad" ? "deg" : unit; }
export function displayScale(unit) { return unit === "rad" ? RAD_TO_DEG : 1; }

function width(el) { return Math.max(320, el.clientWidth - 4); }

// Calls draw() once in the next animation frame however often it is asked.
function frameCoalescer(draw) {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; draw(); });
  };
}

export class TimeCharts {
  constructor(container) {
    this.container = container;
    this.charts = new Map();  // channel -> {plot, unit}
    this.runs = [];
    this.invalidate = frameCoalescer(() => this.draw());
  }

  // channels: [{name, unit}] to draw.
  setChannels(channels) {
    const wanted = new Set(channels.map(c => c.name));
    for (const [name, c] of this.charts) {
      if (!wanted.has(name)) { c.plot.destroy(); c.el.remove(); this.charts.delete(name); }
    }
    for (const ch of channels) {
      if (this.charts.has(ch.name)) continue;
      const el = document.createElement("div");
      el.className = "chart";
      el.dataset.channel = ch.name;
      this.container.append(el);
      this.charts.set(ch.name, { el, unit: ch.unit, plot: this.makePlot(el, ch) });
    }
    this.rebuild();
  }

  makePlot(el, ch) {
    const opts = {
      title: `${ch.name} [${displayUnit(ch.unit)}]`,
      width: width(this.container), height: 170,
      scales: { x: { time: false } },
      axes: [{ label: "t [s]" }, { size: 70 }],
      series: [{ label: "t" }],
      legend: { live: false },
      cursor: { drag: { x: true, y: false } },
    };
    return new uPlot(opts, [[]], el);
  }

  // A run: {id, label, color, t: [], columns: {name: []}} (arrays grow while it streams).
  addRun(run) { this.runs.push(run); this.rebuild(); }
  removeRun(id) { this.runs = this.runs.filter(r => r.id !== id); this.rebuild(); }
  clear() { this.runs = []; this.rebuild(); }

  // Series changed: recreate each plot's series list.
  rebuild() {
    for (const [name, c] of this.charts) {
      while (c.plot.series.length > 1) c.plot.delSeries(c.plot.series.length - 1);
      for (const run of this.runs) {
        c.plot.addSeries({ label: run.label, stroke: run.color, width: 1.5, spanGaps: true,
                           points: { show: false } });
      }
      c.dataFor = name;
    }
    this.invalidate();
  }

  draw() {
    for (const [name, c] of this.charts) {
      const scale = displayScale(c.unit);
      const tables = this.runs.map(run => [run.t, (run.columns[name] || []).map(v => v === null ? null : v * scale)]);
      let data;
      if (tables.length === 0) data = [[]];
      else if (tables.length === 1) data = tables[0];
      else data = uPlot.join(tables);
      c.plot.setData(data);
    }
  }

  // The last drawn value of `channel` for run `id` (display units), for checks.
  lastValue(channel, id) {
    const c = this.charts.get(channel);
    const k = this.runs.findIndex(r => r.id === id);
    if (!c || k < 0) return null;
    const ys = c.plot.data[k + 1] || [];
    for (let i = ys.length - 1; i >= 0; --i) if (ys[i] !== null && ys[i] !== undefined) return ys[i];
    return null;
  }

  resize() {
    for (const c of this.charts.values()) c.plot.setSize({ width: width(this.container), height: 170 });
  }
}

// Sweep results: x = the first axis, one curve per combination of the others.
export class SweepChart {
  constructor(container) {
    this.container = container;
    this.plot = null;
    this.invalidate = frameCoalescer(() => this.draw());
  }

  reset(fields, metric) {
    if (this.plot) this.plot.destroy();
    this.fields = fields;
    this.metric = metric;
    this.curves = new Map();   // key -> Map(x -> y)
    this.xs = new Set();
    this.points = 0;
    this.plot = new uPlot({
      title: `${metric} over ${fields[0] || "point"}`,
      width: width(this.container), height: 320,
      scales: { x: { time: false } },
      axes: [{ label: fields[0] || "point" }, { label: metric, size: 60 }],
      series: [{ label: fields[0] || "point" }],
      legend: { live: false },
    }, [[]], this.container);
  }

  // point: a PointResult (proto JSON).
  add(point) {
    const params = point.parameters || [];
    const x = params.length ? params[0].value : Number(point.index);
    const key = params.slice(1).map(p => `${p.field.split(".").pop()}=${p.value}`).join(", ") || "all";
    const y = point.summary ? point.summary[this.metric] : null;
    if (!this.curves.has(key)) {
      this.curves.set(key, new Map());
      this.plot.addSeries({ label: key, stroke: COLORS[(this.curves.size - 1) % COLORS.length],
                            width: 1.5, spanGaps: true, points: { show: true, size: 6 } });
    }
    this.curves.get(key).set(x, Number.isFinite(y) ? y : null);
    this.xs.add(x);
    this.points += 1;
    this.invalidate();
  }

  draw() {
    const xs = [...this.xs].sort((a, b) => a - b);
    const data = [xs];
    for (const curve of this.curves.values()) data.push(xs.map(x => (curve.has(x) ? curve.get(x) : null)));
    this.plot.setData(data);
  }

  // Points drawn (non-empty cells over every curve), for checks.
  drawnPoints() {
    if (!this.plot) return 0;
    let n = 0;
    for (let s = 1; s < this.plot.data.length; ++s) {
      for (const y of this.plot.data[s]) if (y !== null && y !== undefined) n += 1;
    }
    return n;
  }
}
