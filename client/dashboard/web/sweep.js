// The Sweep tab: axes (a field path or alias, a list or a linear/log
// spacing), run as a stream whose points fill the chart as they finish, with
// progress and the server's estimate of the time left; Cancel aborts the
// stream (the server's call is cancelled), or the sweep is submitted as a job.
import { postJson, stream } from "./api.js";

const DEFAULT_AXES = [
  { field: "stiffness", spacing: "linear", values: "5e7, 6.5e8, 25" },
  { field: "dl", spacing: "list", values: "-1e-4, 0, 1e-4" },
  { field: "db", spacing: "list", values: "0, 0.5" },
];

export class SweepPanel {
  constructor({ info, form, chart, el, showError }) {
    Object.assign(this, { info, form, chart, el, showError });
    this.controller = null;
    this.fieldNames = [...info.aliases.map(a => a.alias), ...info.parameters.map(p => p.field)];
    for (const a of DEFAULT_AXES) this.addAxis(a);
    el.add.addEventListener("click", () => this.addAxis({ field: "damping", spacing: "list", values: "0.1" }));
    el.run.addEventListener("click", () => this.start());
    el.cancel.addEventListener("click", () => { if (this.controller) this.controller.abort(); });
    el.job.addEventListener("click", () => this.submitJob());
  }

  addAxis({ field, spacing, values }) {
    const row = document.createElement("tr");
    row.innerHTML = `<td><input class="field" list="axis-fields"></td>
      <td><select class="spacing"><option value="list">list</option><option value="linear">linear</option>
      <option value="log">log</option></select></td>
      <td><input class="values" title="list: v1, v2, ...; linear/log: start, stop, count"></td>
      <td><button class="remove">remove</button></td>`;
    row.querySelector(".field").value = field;
    row.querySelector(".spacing").value = spacing;
    row.querySelector(".values").value = values;
    row.querySelector(".remove").addEventListener("click", () => row.remove());
    if (!document.getElementById("axis-fields")) {
      const list = document.createElement("datalist");
      list.id = "axis-fields";
      for (const name of this.fieldNames) list.append(new Option(name));
      document.body.append(list);
    }
    this.el.axes.append(row);
  }

  // The SweepSpec (proto JSON) of the axes table and the form.
  spec() {
    const axes = [];
    for (const row of this.el.axes.querySelectorAll("tr")) {
      const field = row.querySelector(".field").value.trim();
      const spacing = row.querySelector(".spacing").value;
      const numbers = row.querySelector(".values").value.split(/[\s,]+/).filter(Boolean).map(Number);
      if (!field) continue;
      if (numbers.some(v => !Number.isFinite(v))) throw { message: `axis ${field}: the values must be numbers` };
      if (spacing === "list") axes.push({ field, list: { values: numbers } });
      else {
        if (numbers.length !== 3) throw { message: `axis ${field}: ${spacing} needs start, stop, count` };
        axes.push({ field, [spacing]: { start: numbers[0], stop: numbers[1], count: numbers[2] } });
      }
    }
    const spec = { base: this.form.scenario(), axes };
    if (this.el.zip.checked) spec.combination = "COMBINATION_ZIP";
    return spec;
  }

  async start() {
    if (this.controller) return;
    this.form.clearErrors();
    this.showError(this.el.error, null);
    let spec;
    try { spec = this.spec(); } catch (e) { this.fail(e); return; }
    this.controller = new AbortController();
    this.setBusy(true);
    this.chart.reset([], this.el.metric.value);
    try {
      await stream("/api/sweep", {
        body: { sweep: spec },
        signal: this.controller.signal,
        onEvent: (name, data) => {
          if (name === "header") this.chart.reset(data.header.fields || [], this.el.metric.value);
          if (name === "point") this.chart.add(data.point);
          if (data.progress) this.showProgress(data.progress);
        },
      });
      this.chart.draw();  // every point drawn before the sweep is reported done
      this.el.status.textContent += " - done";
    } catch (e) {
      if (e.name === "AbortError") this.el.status.textContent += " - cancelled";
      else this.fail(e);
    } finally {
      this.controller = null;
      this.setBusy(false);
    }
  }

  showProgress(p) { showProgress(this.el.progress, this.el.status, p); }

  async submitJob() {
    this.showError(this.el.error, null);
    try {
      const spec = this.spec();
      const id = (crypto.randomUUID ? crypto.randomUUID() : String(Date.now()) + Math.random()).slice(0, 64);
      const job = await postJson("/api/jobs", { request_id: "dashboard-" + id, label: "dashboard sweep", sweep: spec });
      this.el.status.textContent = `submitted ${job.job_id} (see Jobs)`;
    } catch (e) { this.fail(e); }
  }

  setBusy(busy) {
    this.el.run.disabled = busy;
    this.el.cancel.disabled = !busy;
  }

  fail(e) {
    const unplaced = this.form.showViolations(e.fieldViolations || []);
    const lines = [e.code ? `${e.code}: ${e.message}` : e.message,
      ...unplaced.map(v => `${v.field}: ${v.description}`),
      ...(e.quotaViolations || []).map(v => `limit ${v.subject}: ${v.description}`)];
    this.showError(this.el.error, lines.join("\n"));
  }
}

export function showProgress(bar, text, p) {
  const done = Number(p.done || 0), total = Number(p.total || 0);
  bar.max = Math.max(total, 1);
  bar.value = done;
  const eta = Number(p.estimated_remaining_s || 0);
  text.textContent = `${done} / ${total} points, ${Number(p.elapsed_s || 0).toFixed(2)} s elapsed` +
    (done < total ? `, about ${eta.toFixed(1)} s left` : "");
}
