// The Run tab: Run streams the chosen channels into the charts as the
// samples arrive (decimated by the gateway: it announces stride doublings,
// and the page then keeps only samples whose index is a multiple of the new
// stride), drives the mechanism, and lists each run's summary so runs can be
// overlaid and compared. Cancel (or leaving the page) aborts the stream,
// which cancels the server's call.
import { ApiError, stream } from "./api.js";
import { COLORS } from "./charts.js";

const MECHANISM_CHANNELS = ["phi1", "L1", "phi7"];
const DEFAULT_CHANNELS = ["phi1", "phi1_dot", "N2"];

export const STATUS_TEXT = {
  RUN_STATUS_OK: "ok",
  RUN_STATUS_FRICTION_LOCKING:
    "friction locking: the hinge friction equations (eqs 11-14) have no or several solutions, " +
    "or the plate stopped or stuck before the bottom of its swing, so the run ends there " +
    "(docs/model.md, Friction)",
  RUN_STATUS_NON_CONVERGENCE: "non-convergence: the friction iteration, the equilibrium or the step control failed",
  RUN_STATUS_TIME_LIMIT: "time limit: the stop condition was not reached before stop.max_time_s",
  RUN_STATUS_CANCELLED: "cancelled",
  RUN_STATUS_INVALID: "invalid scenario",
};

export class RunPanel {
  constructor({ info, form, charts, mechanism, el, showError, timings }) {
    Object.assign(this, { info, form, charts, mechanism, el, showError, timings });
    this.runs = [];
    this.next = 1;
    this.controller = null;
    this.buildChannelPicker();
    el.run.addEventListener("click", () => this.start());
    el.cancel.addEventListener("click", () => this.cancel());
    el.clear.addEventListener("click", () => this.clearRuns());
    el.play.addEventListener("click", () => this.play());
    el.scrub.addEventListener("input", () => this.showAt(Number(el.scrub.value) / 1000));
  }

  buildChannelPicker() {
    this.channelBoxes = new Map();
    for (const ch of this.info.channels) {
      if (ch.name === "t") continue;
      const label = document.createElement("label");
      const box = document.createElement("input");
      box.type = "checkbox"; box.value = ch.name; box.checked = DEFAULT_CHANNELS.includes(ch.name);
      box.addEventListener("change", () => this.charts.setChannels(this.chosenChannels()));
      label.append(box, ` ${ch.name} [${ch.unit}]`);
      label.title = ch.description;
      this.el.channels.append(label, document.createElement("br"));
      this.channelBoxes.set(ch.name, box);
    }
    this.charts.setChannels(this.chosenChannels());
  }

  chosenChannels() {
    return this.info.channels.filter(c => this.channelBoxes.get(c.name)?.checked);
  }

  clearRuns() {
    this.runs = [];
    this.charts.clear();
    this.el.summaries.replaceChildren();
    this.el.statusNote.textContent = "";
  }

  async start() {
    if (this.controller) return;
    this.timings.runClicked = performance.now();
    this.timings.firstSampleDrawn = null;
    this.form.clearErrors();
    this.showError(this.el.error, null);
    let scenario;
    try { scenario = this.form.scenario(); } catch (e) { this.fail(e); return; }
    if (!this.el.overlay.checked) this.clearRuns();
    const chosen = this.chosenChannels().map(c => c.name);
    const channels = ["t", ...new Set([...MECHANISM_CHANNELS, ...chosen])];
    // 0 = every sample (full resolution); empty = the gateway's default.
    const text = this.el.points.value.trim();
    const points = text === "" || !Number.isInteger(Number(text)) || Number(text) < 0 ? 2000 : Number(text);
    const run = {
      id: this.next, label: `run ${this.next}`, color: COLORS[(this.next - 1) % COLORS.length],
      t: [], columns: Object.fromEntries(channels.filter(c => c !== "t").map(c => [c, []])), index: [],
      scenario, summary: null, done: false,
    };
    this.next += 1;
    this.runs.push(run);
    this.charts.addRun(run);
    this.addSummaryRow(run);
    this.controller = new AbortController();
    this.setBusy(true, "running...");
    try {
      await stream(`/api/simulate?points=${points}`, {
        body: { scenario, history: { channels } },
        signal: this.controller.signal,
        onEvent: (name, data) => this.onEvent(run, name, data),
      });
      run.done = true;
      // The end is drawn now, not at the next frame: what the page shows when
      // the run is reported done is its last sample.
      this.charts.draw();
      this.showLatest(run);
      this.setBusy(false, `${run.label}: ${run.t.length} samples drawn`);
    } catch (e) {
      if (e.name === "AbortError") {
        run.label += " (cancelled)";
        this.setBusy(false, "cancelled");
      } else {
        this.fail(e);
        this.setBusy(false, "failed");
      }
      if (!run.summary) { this.runs = this.runs.filter(r => r !== run); this.charts.removeRun(run.id); run.row.remove(); }
    } finally {
      this.controller = null;
    }
  }

  cancel() { if (this.controller) this.controller.abort(); }

  setBusy(busy, text) {
    this.el.run.disabled = busy;
    this.el.cancel.disabled = !busy;
    this.el.state.textContent = text;
  }

  fail(e) {
    const unplaced = this.form.showViolations(e.fieldViolations || []);
    const extra = unplaced.map(v => `${v.field}: ${v.description}`);
    const quota = (e.quotaViolations || []).map(v => `limit ${v.subject}: ${v.description}`);
    const placed = (e.fieldViolations || []).length > unplaced.length;
    if (!placed || extra.length || quota.length) {
      this.showError(this.el.error, [e.code ? `${e.code}: ${e.message}` : e.message, ...extra, ...quota].join("\n"));
    }
  }

  onEvent(run, name, data) {
    if (name === "header") {
      run.header = data.header;
      run.channelNames = data.header.channels.map(c => c.name);
      this.mechanism.setGeometry(data.header.resolved);
    } else if (name === "samples") {
      this.addSamples(run, data);
    } else if (name === "summary") {
      run.summary = data;
      this.fillSummaryRow(run);
    }
  }

  addSamples(run, data) {
    if (data.stride_changed) {
      // Keep exactly the samples the new stride selects (decimator.h).
      const keep = run.index.map(i => i % data.stride === 0);
      const filter = a => a.filter((_, n) => keep[n]);
      run.index = filter(run.index);
      run.t = filter(run.t);
      for (const c of Object.keys(run.columns)) run.columns[c] = filter(run.columns[c]);
    }
    const names = run.channelNames;
    for (let c = 0; c < names.length; ++c) {
      const target = names[c] === "t" ? run.t : run.columns[names[c]];
      if (target) for (const v of data.columns[c]) target.push(v);
    }
    for (const i of data.i) run.index.push(Number(i));
    if (this.timings.firstSampleDrawn === null && run.t.length > 0) {
      requestAnimationFrame(() => {
        if (this.timings.firstSampleDrawn === null) {
          this.timings.firstSampleDrawn = performance.now() - this.timings.runClicked;
        }
      });
    }
    this.charts.invalidate();
    this.showLatestSoon(run);
  }

  // The mechanism follows the latest sample, drawn at most once per frame.
  showLatestSoon(run) {
    this.latestRun = run;
    if (this.latestPending) return;
    this.latestPending = true;
    requestAnimationFrame(() => { this.latestPending = false; this.showLatest(this.latestRun); });
  }

  showLatest(run) {
    const n = run.t.length - 1;
    if (n < 0) return;
    this.mechanism.draw(run.t[n], run.columns.phi1[n], run.columns.L1[n], run.columns.phi7[n]);
    this.el.scrub.value = 1000;
    this.el.time.textContent = `${run.t[n].toFixed(3)} s`;
  }

  latest() { return this.runs[this.runs.length - 1]; }

  showAt(fraction) {
    const run = this.latest();
    if (!run || run.t.length === 0) return;
    const n = Math.min(run.t.length - 1, Math.round(fraction * (run.t.length - 1)));
    this.mechanism.draw(run.t[n], run.columns.phi1[n], run.columns.L1[n], run.columns.phi7[n]);
    this.el.time.textContent = `${run.t[n].toFixed(3)} s`;
  }

  // Plays the latest run in real time (frames counted for the benchmark).
  play() {
    const run = this.latest();
    if (!run || run.t.length < 2) return;
    const t0 = run.t[0], t1 = run.t[run.t.length - 1];
    const start = performance.now();
    let n = 0;
    this.timings.playFrames = 0;
    const frame = now => {
      const t = t0 + (now - start) / 1000;
      while (n < run.t.length - 1 && run.t[n + 1] <= t) n += 1;
      this.mechanism.draw(run.t[n], run.columns.phi1[n], run.columns.L1[n], run.columns.phi7[n]);
      this.el.scrub.value = Math.round(1000 * (run.t[n] - t0) / (t1 - t0 || 1));
      this.el.time.textContent = `${run.t[n].toFixed(3)} s`;
      this.timings.playFrames += 1;
      if (t < t1) requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  addSummaryRow(run) {
    const row = document.createElement("tr");
    row.dataset.run = run.id;
    row.innerHTML = `<td><span class="swatch" style="background:${run.color}"></span></td>` +
      `<td class="label"></td><td class="status">running</td><td class="num tau"></td>` +
      `<td class="num phi1-tau"></td><td class="num delta"></td><td class="num max-rate"></td><td></td>`;
    row.querySelector(".label").textContent = run.label + describe(run.scenario);
    const remove = document.createElement("button");
    remove.textContent = "remove";
    remove.addEventListener("click", () => {
      this.runs = this.runs.filter(r => r !== run); this.charts.removeRun(run.id); row.remove();
    });
    row.lastChild.append(remove);
    run.row = row;
    this.el.summaries.append(row);
  }

  fillSummaryRow(run) {
    const s = run.summary, row = run.row;
    const status = row.querySelector(".status");
    status.textContent = (s.status || "").replace("RUN_STATUS_", "");
    status.className = "status " + (s.status === "RUN_STATUS_OK" ? "status-ok" : "status-bad");
    status.title = (STATUS_TEXT[s.status] || s.status) + (s.message ? ` (${s.message})` : "");
    row.querySelector(".tau").textContent = Number(s.tau_s).toFixed(4);
    row.querySelector(".phi1-tau").textContent = Number(s.phi1_tau_deg).toFixed(5);
    row.querySelector(".phi1-tau").dataset.value = String(s.phi1_tau_deg);
    row.querySelector(".delta").textContent = Number(s.delta_phi1_percent).toFixed(4);
    row.querySelector(".max-rate").textContent = Number(s.max_phi1_dot_rad_s).toFixed(5);
    if (s.status !== "RUN_STATUS_OK") {
      this.el.statusNote.textContent = `${run.label}: ${STATUS_TEXT[s.status] || s.status}` +
        (s.message ? ` Server: ${s.message}` : "");
    }
  }
}

function describe(scenario) {
  const m = scenario.model || {};
  const parts = [];
  if (m.delta_l_m !== undefined) parts.push(`Dl=${m.delta_l_m}`);
  if (m.delta_b_m !== undefined) parts.push(`Db=${m.delta_b_m}`);
  if (m.stiffness_n_per_m !== undefined) parts.push(`c=${m.stiffness_n_per_m}`);
  return parts.length ? ` (${parts.join(", ")})` : "";
}

export { ApiError };
