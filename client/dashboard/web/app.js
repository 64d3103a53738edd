// The dashboard page: loads ModelInfo through the gateway, builds the form,
// the charts and the mechanism, and wires the three tabs. `window.swingplate`
// exposes the page's state (charts, runs, timings) to the browser tests and
// the benchmark.
import { getJson, sessionToken, setSessionToken } from "./api.js";
import { SweepChart, TimeCharts } from "./charts.js";
import { ScenarioForm } from "./form.js";
import { JobsPanel } from "./jobs.js";
import { Mechanism } from "./mechanism.js";
import { RunPanel } from "./run.js";
import { SweepPanel } from "./sweep.js";

const $ = id => document.getElementById(id);

function showError(element, text) {
  element.hidden = !text;
  element.textContent = text || "";
}

function wireTabs(onShow) {
  for (const tab of document.querySelectorAll(".tab")) {
    tab.addEventListener("click", () => {
      for (const t of document.querySelectorAll(".tab")) t.classList.toggle("active", t === tab);
      for (const panel of document.querySelectorAll(".tab-panel")) panel.hidden = panel.id !== "tab-" + tab.dataset.tab;
      onShow(tab.dataset.tab);
    });
  }
}

function wireToken() {
  $("token").value = sessionToken();
  $("token-save").addEventListener("click", () => { setSessionToken($("token").value.trim()); location.reload(); });
  $("token-clear").addEventListener("click", () => { setSessionToken(""); $("token").value = ""; location.reload(); });
}

// Frames per second over the last second (requestAnimationFrame), for the benchmark.
function frameMeter(timings) {
  let frames = 0, since = performance.now();
  const tick = now => {
    frames += 1;
    if (now - since >= 1000) { timings.fps = frames * 1000 / (now - since); frames = 0; since = now; }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

async function main() {
  wireToken();
  const timings = { runClicked: null, firstSampleDrawn: null, fps: null, playFrames: 0 };
  window.swingplate = { ready: false, timings };
  frameMeter(timings);
  let info;
  try {
    [info] = await Promise.all([getJson("/api/model-info")]);
  } catch (e) {
    showError($("global-error"), `cannot load the model from the server: ${e.code}: ${e.message}` +
      (e.code === "UNAUTHENTICATED" ? " (enter a token)" : ""));
    $("server-info").textContent = "not connected";
    return;
  }
  getJson("/api/gateway").then(g => {
    $("server-info").textContent = `${info.version} at ${g.target}`;
  }).catch(() => { $("server-info").textContent = info.version; });
  const form = new ScenarioForm(info, {
    presets: $("preset"), variantBox: $("variant-fields"), groups: $("parameter-groups"),
    stopKind: $("stop-kind"), integrator: $("integrator"),
  });
  const charts = new TimeCharts($("charts"));
  const mechanism = new Mechanism($("mechanism"), $("mech-note"));
  const run = new RunPanel({
    info, form, charts, mechanism, showError, timings,
    el: {
      run: $("run"), cancel: $("run-cancel"), clear: $("runs-clear"), overlay: $("overlay"),
      state: $("run-state"), error: $("run-error"), channels: $("channels"), points: $("points"),
      summaries: document.querySelector("#summaries tbody"), statusNote: $("status-note"),
      play: $("play"), scrub: $("scrub"), time: $("mech-time"),
    },
  });
  const sweepChart = new SweepChart($("sweep-chart"));
  const sweep = new SweepPanel({
    info, form, chart: sweepChart, showError,
    el: {
      axes: document.querySelector("#axes tbody"), add: $("axis-add"), zip: $("zip"), metric: $("sweep-metric"),
      run: $("sweep-run"), cancel: $("sweep-cancel"), job: $("sweep-job"), error: $("sweep-error"),
      progress: $("sweep-progress"), status: $("sweep-status"),
    },
  });
  const jobChart = new SweepChart($("job-chart"));
  const jobs = new JobsPanel({
    chart: jobChart, showError,
    el: {
      refresh: $("jobs-refresh"), table: document.querySelector("#jobs tbody"), status: $("jobs-status"),
      error: $("jobs-error"), watch: $("job-watch"), title: $("job-watch-title"),
      progress: $("job-progress"), jobStatus: $("job-status"),
    },
  });
  wireTabs(tab => {
    if (tab === "jobs") jobs.refresh();
    if (tab === "run") charts.resize();
  });
  window.addEventListener("resize", () => charts.resize());
  // A page put away (closed, or frozen in the back-forward cache) ends its
  // streams, so the server's calls are cancelled (the gateway sees the close).
  window.addEventListener("pagehide", () => {
    for (const c of [run.controller, sweep.controller, jobs.controller]) if (c) c.abort();
  });
  Object.assign(window.swingplate, { info, form, charts, mechanism, run, sweep, sweepChart, jobs, jobChart, ready: true });
}

main();
