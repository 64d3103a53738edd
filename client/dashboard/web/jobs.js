// The Jobs tab: the server's jobs with state and progress; Watch streams a
// job's progress and results into a chart (resuming from the last result
// index after a dropped connection), Cancel stops it, CSV downloads every
// stored result through the gateway (with the session's token).
import { getBlob, getJson, postJson, stream } from "./api.js";
import { showProgress } from "./sweep.js";

export class JobsPanel {
  constructor({ chart, el, showError }) {
    Object.assign(this, { chart, el, showError });
    this.controller = null;
    el.refresh.addEventListener("click", () => this.refresh());
  }

  async refresh() {
    this.showError(this.el.error, null);
    try {
      const list = await getJson("/api/jobs?page_size=100");
      const rows = (list.jobs || []).map(job => this.row(job));
      this.el.table.replaceChildren(...rows);
      this.el.status.textContent = `${rows.length} jobs`;
    } catch (e) { this.showError(this.el.error, `${e.code}: ${e.message}`); }
  }

  row(job) {
    const tr = document.createElement("tr");
    tr.dataset.job = job.job_id;
    const p = job.progress || {};
    const cells = [job.job_id, job.label, (job.state || "").replace("JOB_STATE_", ""),
      `${p.done || 0} / ${p.total || 0}`, new Date(Number(job.created_unix_s) * 1000).toLocaleString()];
    for (const text of cells) {
      const td = document.createElement("td");
      td.textContent = text;
      tr.append(td);
    }
    const actions = document.createElement("td");
    const button = (text, action) => {
      const b = document.createElement("button");
      b.textContent = text;
      b.addEventListener("click", action);
      actions.append(b, " ");
    };
    button("Watch", () => this.watch(job));
    button("Cancel", () => this.cancel(job.job_id));
    button("CSV", () => this.download(job.job_id));
    tr.append(actions);
    return tr;
  }

  async cancel(id) {
    try { await postJson(`/api/jobs/${encodeURIComponent(id)}/cancel`, {}); await this.refresh(); }
    catch (e) { this.showError(this.el.error, `${e.code}: ${e.message}`); }
  }

  async download(id) {
    try {
      const blob = await getBlob(`/api/jobs/${encodeURIComponent(id)}/results.csv`);
      const a = document.createElement("a");
      a.href = URL.createObjectURL(blob);
      a.download = `${id}.csv`;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    } catch (e) { this.showError(this.el.error, `${e.code}: ${e.message}`); }
  }

  async watch(job) {
    if (this.controller) this.controller.abort();
    const controller = this.controller = new AbortController();
    this.el.watch.hidden = false;
    this.el.title.textContent = `${job.job_id} ${job.label || ""}`;
    this.chart.reset([], "delta_phi1_percent");
    let from = 0, fieldsSet = false;
    for (let attempt = 0; attempt < 5 && !controller.signal.aborted; ++attempt) {
      try {
        await stream(`/api/jobs/${encodeURIComponent(job.job_id)}/watch?from=${from}`, {
          signal: controller.signal,
          onEvent: (name, update, id) => {
            if (update.job && update.job.progress) showProgress(this.el.progress, this.el.jobStatus, update.job.progress);
            if (update.result) {
              if (!fieldsSet) { this.chart.reset(update.result.parameters.map(p => p.field), "delta_phi1_percent"); fieldsSet = true; }
              this.chart.add(update.result);
              from = Number(id) + 1;
            }
            if (update.job) this.el.jobStatus.textContent += ` (${update.job.state.replace("JOB_STATE_", "")})`;
          },
        });
        break;
      } catch (e) {
        if (e.name === "AbortError") break;
        if (e.code !== "UNAVAILABLE") { this.showError(this.el.error, `${e.code}: ${e.message}`); break; }
        await new Promise(r => setTimeout(r, 500 * (attempt + 1)));
      }
    }
    if (this.controller === controller) this.controller = null;
    this.refresh();
  }
}
