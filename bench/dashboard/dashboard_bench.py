"""Dashboard speed (a benchmark, not a test; docs/dashboard.md "Speed"):
  1. time to first sample on the page after Run, paper semicycle (target < 100 ms):
     from the Run click to the first animation frame after the first samples
     arrived (window.swingplate.timings.firstSampleDrawn), median of --runs;
  2. frames per second while a 100 s frictionless run streams at full server
     resolution (100001 samples; the gateway sends the page 2000 points, or
     every sample with --points 0), and while the mechanism plays it back;
  3. the gateway's CPU per stream (utime + stime from /proc), raw HTTP client.
Usage (after a build): /usr/bin/python3 bench/dashboard/dashboard_bench.py [--build build]
Starts its own server and gateway on free loopback ports."""
import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def cpu_seconds(pid):
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=str(REPO / "build"))
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args()
    build = Path(args.build)
    sys.path[:0] = [str(build / "client/python/package/src"), str(REPO / "tests/dashboard")]
    os.environ["SWINGPLATE_DASHBOARD"] = str(build / "client/dashboard/swingplate-dashboard")
    import swingplate
    from dashboard_support import GatewayProcess, RawResponse
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    semicycle = {"preset": "paper_reproduction", "model": {"delta_l_m": 1e-4}}
    long_run = {"preset": "as_printed", "model": {"friction_radius_m": 0},
                "stop": {"kind": "STOP_FINAL_TIME", "final_time_s": 100}}
    with swingplate.LocalServer(str(build / "server/tools/server/swingplate-server")) as server:
        gateway = GatewayProcess(server.target)
        profile = tempfile.mkdtemp()
        options = webdriver.ChromeOptions()
        options.binary_location = "/usr/bin/chromium"
        for a in ["--no-sandbox", "--headless=new", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1500,1000",
                  f"--user-data-dir={profile}"]:
            options.add_argument(a)
        driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
        try:
            driver.get(gateway.url + "/")
            while not driver.execute_script("return !!(window.swingplate && window.swingplate.ready)"):
                time.sleep(0.05)
            js = driver.execute_script

            def run(fields, stop_kind, points):
                js("""for (const i of document.querySelectorAll('#form-panel input[data-field]')) i.value = '';
                      for (const [f, v] of Object.entries(arguments[0]))
                        document.querySelector(`input[data-field="${f}"]`).value = v;
                      document.getElementById('stop-kind').value = arguments[1];
                      document.getElementById('points').value = arguments[2];
                      document.getElementById('preset').value = arguments[3];""",
                   fields, stop_kind, points, "paper_reproduction" if stop_kind == "STOP_FIRST_SEMICYCLE" else "as_printed")
                next_id = js("return window.swingplate.run.next")
                js("document.getElementById('run').click(); window.swingplate.t0 = performance.now();"
                   "window.swingplate.frames = 0; (function f(){ window.swingplate.frames++; "
                   "if (window.swingplate.run.controller) requestAnimationFrame(f); })();")
                while not js("const r = window.swingplate.run.latest(); return !!(r && r.id >= arguments[0] && r.summary && !window.swingplate.run.controller && window.swingplate.timings.firstSampleDrawn !== null)", next_id):
                    time.sleep(0.01)
                return js("return {first: window.swingplate.timings.firstSampleDrawn, "
                          "elapsed: performance.now() - window.swingplate.t0, frames: window.swingplate.frames, "
                          "samples: window.swingplate.run.latest().t.length}")

            firsts = [run({"model.delta_l_m": 1e-4}, "STOP_FIRST_SEMICYCLE", 2000)["first"] for _ in range(args.runs)]
            print(f"1. time to first sample drawn, paper semicycle, {args.runs} runs: median {statistics.median(firsts):.1f} ms, "
                  f"min {min(firsts):.1f}, max {max(firsts):.1f}")
            for points in (2000, 0):
                r = run({"model.friction_radius_m": 0, "stop.final_time_s": 100}, "STOP_FINAL_TIME", points)
                fps = r["frames"] / (r["elapsed"] / 1000)
                print(f"2. 100 s frictionless stream, points={points}: {r['samples']} samples on the page, "
                      f"stream {r['elapsed']:.0f} ms, {fps:.1f} frames/s while it streamed "
                      f"(first sample after {r['first']:.1f} ms)")
                js("window.swingplate.timings.playFrames = 0; document.getElementById('play').click()")
                time.sleep(5)
                frames = js("return window.swingplate.timings.playFrames")
                print(f"   mechanism playback (real time), points={points}: {frames / 5:.1f} frames/s over 5 s")
                js("document.getElementById('runs-clear').click()")
        finally:
            driver.quit()
            shutil.rmtree(profile, ignore_errors=True)

        def stream_cpu(scenario, path, history, repeats):
            before, t0, size = cpu_seconds(gateway.process.pid), time.perf_counter(), 0
            for _ in range(repeats):
                r = RawResponse(gateway.port, "POST", path, {"scenario": scenario, "history": history})
                size += sum(len(c) for c in r.chunks())
                r.close()
            cpu = (cpu_seconds(gateway.process.pid) - before) / repeats
            wall = (time.perf_counter() - t0) / repeats
            return cpu, wall, size / repeats

        for label, scenario, path, history, repeats in [
                ("semicycle, t/phi1/L1/phi7/phi1_dot/N2, 2000 points", semicycle, "/api/simulate",
                 {"channels": ["t", "phi1", "L1", "phi7", "phi1_dot", "N2"]}, 50),
                ("100 s frictionless, 6 channels, 2000 points", long_run, "/api/simulate",
                 {"channels": ["t", "phi1", "L1", "phi7", "phi1_dot", "N2"]}, 5),
                ("100 s frictionless, 6 channels, every sample", long_run, "/api/simulate?points=0",
                 {"channels": ["t", "phi1", "L1", "phi7", "phi1_dot", "N2"]}, 3),
                ("100 s frictionless, all 39 channels, 2000 points", long_run, "/api/simulate", {}, 3)]:
            cpu, wall, size = stream_cpu(scenario, path, history, repeats)
            print(f"3. gateway CPU per stream, {label}: {cpu * 1e3:.1f} ms CPU, {wall * 1e3:.0f} ms wall, "
                  f"{size / 1e6:.2f} MB of events")
        gateway.stop()


if __name__ == "__main__":
    main()
