"""The dashboard page in a real browser (Debian's headless Chromium through
selenium) against a real swingplate-dashboard and swingplate-server: it loads
without console errors; the form shows every ModelInfo parameter with its
unit; a run's chart ends at the server's phi1(tau) and the mechanism's angles
at the end match it; a 25-point sweep draws 25 points; Cancel and closing the
page cancel the server's call (its call log says CANCELLED); an invalid value
shows the server's message next to its field. One browser for the module
(the CI budget: well under a minute). $SWINGPLATE_SCREENSHOT, if set, is
where the overlay run's screenshot goes (docs/dashboard.png)."""
import math
import os
import shutil
import tempfile
import time

import pytest

from dashboard_support import call_lines, wait_for

webdriver = pytest.importorskip("selenium.webdriver")
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
SEMICYCLE = {"preset": "paper_reproduction"}
LONG_RUN_FIELDS = {"model.friction_radius_m": 0, "solver.step_s": 1e-4, "stop.final_time_s": 100}


@pytest.fixture(scope="module")
def browser(gateway):
    if not (os.path.exists(CHROMIUM) and os.path.exists(CHROMEDRIVER)):
        pytest.skip("chromium and chromium-driver are not installed (scripts/setup.sh)")
    profile = tempfile.mkdtemp(prefix="swingplate-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ["--no-sandbox", "--headless=new", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1500,1000",
                "--disable-extensions", "--disable-default-apps", "--no-default-browser-check", "--mute-audio",
                "--disable-features=Translate,OptimizationHints,MediaRouter", f"--user-data-dir={profile}"]:
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_script_timeout(30)
    try:
        load(driver, gateway)
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def load(driver, gateway):
    driver.get(gateway.url + "/")
    wait_for(lambda: driver.execute_script("return !!(window.swingplate && window.swingplate.ready)"), 20,
             "the page to load ModelInfo")


def js(driver, script, *args):
    return driver.execute_script(script, *args)


def set_field(driver, field, value):
    """Types into a field (also inside a collapsed group) as a person would: value + input event."""
    js(driver, """const i = document.querySelector(`input[data-field="${arguments[0]}"]`);
                  i.value = arguments[1]; i.dispatchEvent(new Event("input"));""", field, str(value))


def reset_form(driver):
    js(driver, "for (const i of document.querySelectorAll('#form-panel input[data-field]')) i.value = '';"
               "document.getElementById('stop-kind').value = 'STOP_FIRST_SEMICYCLE';"
               "document.getElementById('preset').value = 'paper_reproduction';")


def click(driver, element_id):
    driver.find_element(By.ID, element_id).click()


def show_tab(driver, name):
    driver.find_element(By.CSS_SELECTOR, f'.tab[data-tab="{name}"]').click()


def run_and_wait(driver, timeout=20):
    runs_before = js(driver, "return window.swingplate.run.next")
    click(driver, "run")
    return wait_for(lambda: js(driver, """
        const r = window.swingplate.run.latest();
        return r && r.id >= arguments[0] && r.summary && !window.swingplate.run.controller ? r.id : null""",
                               runs_before), timeout, "the run's summary")


def console_problems(driver):
    return [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]


def test_the_page_loads_without_console_errors(browser):
    assert console_problems(browser) == []
    assert browser.title == "swingplate dashboard"


def test_the_form_shows_every_parameter_with_its_unit(browser, client):
    info = client.info()
    assert len(info.parameters) > 50
    rows = js(browser, """return [...document.querySelectorAll('.param')].map(r => ({
        field: r.dataset.field, unit: r.querySelector('.unit').textContent,
        placeholder: r.querySelector('input').placeholder, label: r.querySelector('label').textContent}))""")
    by_field = {r["field"]: r for r in rows}
    assert len(by_field) == len(rows) == len(info.parameters)
    for p in info.parameters:
        row = by_field[p.field]
        assert row["unit"] == p.unit, p.field
        assert float(row["placeholder"]) == p.default_value, p.field
        assert row["label"], p.field
    # The design variants come first.
    first = [e.get_attribute("data-field") for e in browser.find_elements(By.CSS_SELECTOR, "#variant-fields .param")]
    assert first[:2] == ["model.delta_l_m", "model.delta_b_m"]
    presets = [o.get_attribute("value") for o in browser.find_elements(By.CSS_SELECTOR, "#preset option")]
    assert set(presets) == {p.name for p in info.presets}


def drawn_angles(driver):
    """(phi1, phi7) in degrees as drawn: from the SVG's link 1 line and the plate's edge."""
    link = driver.find_element(By.ID, "m-link1")
    x1, y1, x2, y2 = (float(link.get_attribute(a)) for a in ("x1", "y1", "x2", "y2"))
    plate = [tuple(map(float, p.split(","))) for p in driver.find_element(By.ID, "m-plate").get_attribute("points").split()]
    (ax, ay), (bx, by) = plate[0], plate[1]
    # SVG x = model y, SVG y = model x (down): phi1 = atan2(y, x); the plate's e = (-sin phi7, cos phi7).
    return math.degrees(math.atan2(x2 - x1, y2 - y1)), math.degrees(math.atan2(-(by - ay), bx - ax))


def test_a_run_ends_at_the_servers_phi1_tau_on_chart_and_mechanism(browser, client):
    show_tab(browser, "run")
    reset_form(browser)
    set_field(browser, "model.delta_l_m", 1e-4)
    run_id = run_and_wait(browser)
    server = client.simulate({**SEMICYCLE, "model": {"delta_l_m": 1e-4}}, channels=["t", "phi1", "phi7"])
    phi1_tau = server.summary.phi1_tau_deg
    # The summary the page shows is the server's.
    shown = float(browser.find_element(By.CSS_SELECTOR, f'#summaries tr[data-run="{run_id}"] .phi1-tau')
                  .get_attribute("data-value"))
    assert shown == phi1_tau
    # The chart ends at the run's last sample (one step past tau, where phi1dot ~ 0).
    last = js(browser, "return window.swingplate.charts.lastValue('phi1', arguments[0])", run_id)
    assert last == math.degrees(float(server.history["phi1"][-1]))
    assert abs(last - phi1_tau) < 1e-3, (last, phi1_tau)
    # The mechanism at the end: link 1 at phi1(tau), the plate at phi7 of the last sample.
    phi1_drawn, phi7_drawn = drawn_angles(browser)
    assert abs(phi1_drawn - phi1_tau) < 1e-3, (phi1_drawn, phi1_tau)
    assert abs(phi7_drawn - math.degrees(float(server.history["phi7"][-1]))) < 1e-3
    assert js(browser, "return window.swingplate.timings.firstSampleDrawn") is not None
    assert console_problems(browser) == []


def test_overlaid_runs_compare_design_variants(browser):
    reset_form(browser)
    js(browser, "document.getElementById('overlay').checked = false")
    for dl in (-1e-4, 0, 1e-4):
        set_field(browser, "model.delta_l_m", dl)
        run_and_wait(browser)
        js(browser, "document.getElementById('overlay').checked = true")
    rows = browser.find_elements(By.CSS_SELECTOR, "#summaries tbody tr")
    assert len(rows) == 3
    assert js(browser, "return window.swingplate.charts.runs.length") == 3
    deltas = [float(r.find_element(By.CSS_SELECTOR, ".delta").text) for r in rows]
    assert len(set(deltas)) == 3  # three different results, side by side
    shot = os.environ.get("SWINGPLATE_SCREENSHOT")
    if shot:
        browser.save_screenshot(shot)
    js(browser, "document.getElementById('overlay').checked = false")


def test_an_invalid_value_shows_the_servers_message_at_its_field(browser):
    reset_form(browser)
    set_field(browser, "model.stiffness_n_per_m", -5)
    click(browser, "run")
    message = wait_for(lambda: browser.find_element(
        By.CSS_SELECTOR, '.field-error[data-for="model.stiffness_n_per_m"]').text, 10, "the field's error")
    assert message == "must be > 0"  # the server's google.rpc.BadRequest description
    assert "invalid" in browser.find_element(By.CSS_SELECTOR, 'input[data-field="model.stiffness_n_per_m"]') \
        .get_attribute("class")
    wait_for(lambda: not js(browser, "return !!window.swingplate.run.controller"), 5, "the run to end")
    set_field(browser, "model.stiffness_n_per_m", "")


def start_long_run(driver):
    reset_form(driver)
    for field, value in LONG_RUN_FIELDS.items():
        set_field(driver, field, value)
    js(driver, "document.getElementById('stop-kind').value = 'STOP_FINAL_TIME'")
    click(driver, "run")
    wait_for(lambda: js(driver, "const r = window.swingplate.run.latest(); return r && r.t.length > 0"), 10,
             "the first samples")


def test_cancel_stops_the_server_call(browser, server):
    before = len(call_lines(server, "Simulate"))
    start_long_run(browser)
    click(browser, "run-cancel")
    record = wait_for(lambda: call_lines(server, "Simulate")[before:], 5, "the server's call record")[0]
    assert record["status"] == "CANCELLED", record
    assert "cancelled" in browser.find_element(By.ID, "run-state").text
    reset_form(browser)


def test_a_25_point_sweep_draws_25_points_and_cancel_stops_a_sweep(browser, client, server):
    show_tab(browser, "sweep")
    reset_form(browser)
    js(browser, "document.querySelector('#axes tbody').replaceChildren()")
    click(browser, "axis-add")
    row = browser.find_element(By.CSS_SELECTOR, "#axes tbody tr")
    js(browser, "arguments[0].querySelector('.field').value = 'stiffness';"
                "arguments[0].querySelector('.spacing').value = 'linear';"
                "arguments[0].querySelector('.values').value = '5e7, 6.5e8, 25';", row)
    click(browser, "sweep-run")
    wait_for(lambda: "done" in browser.find_element(By.ID, "sweep-status").text, 30, "the sweep")
    assert js(browser, "return window.swingplate.sweepChart.drawnPoints()") == 25
    assert browser.find_element(By.ID, "sweep-progress").get_attribute("value") == "25"
    expected = client.sweep(base=SEMICYCLE, axes={"stiffness": [5e7 + i * (6.5e8 - 5e7) / 24 for i in range(25)]})
    drawn = js(browser, "return window.swingplate.sweepChart.plot.data")
    assert len(drawn[0]) == 25
    for x, y, point in zip(drawn[0], drawn[1], expected):
        assert math.isclose(x, point.parameters["model.stiffness_n_per_m"], rel_tol=1e-12)
        assert y == point.summary.delta_phi1_percent
    # A large sweep, cancelled: the server's RunSweep call ends CANCELLED.
    before = len(call_lines(server, "RunSweep"))
    js(browser, "arguments[0].querySelector('.values').value = '5e7, 6.5e8, 5000';", row)
    click(browser, "sweep-run")
    wait_for(lambda: js(browser, "return window.swingplate.sweepChart.points > 0"), 10, "the first points")
    click(browser, "sweep-cancel")
    record = wait_for(lambda: call_lines(server, "RunSweep")[before:], 5, "the server's call record")[0]
    assert record["status"] == "CANCELLED", record
    assert js(browser, "return window.swingplate.sweepChart.points") < 5000
    show_tab(browser, "run")


def test_a_sweep_submitted_as_a_job_is_listed_and_watched(browser, client):
    show_tab(browser, "sweep")
    reset_form(browser)
    js(browser, "document.querySelector('#axes tbody').replaceChildren()")
    click(browser, "axis-add")
    row = browser.find_element(By.CSS_SELECTOR, "#axes tbody tr")
    js(browser, "arguments[0].querySelector('.field').value = 'stiffness';"
                "arguments[0].querySelector('.values').value = '2e8, 4e8, 6e8';", row)
    click(browser, "sweep-job")
    text = wait_for(lambda: "submitted" in browser.find_element(By.ID, "sweep-status").text
                    and browser.find_element(By.ID, "sweep-status").text, 10, "the job's submission")
    job_id = text.split()[1]
    show_tab(browser, "jobs")
    job_row = wait_for(lambda: browser.find_elements(By.CSS_SELECTOR, f'#jobs tr[data-job="{job_id}"]'), 10,
                       "the job in the list")[0]
    job_row.find_element(By.XPATH, ".//button[text()='Watch']").click()
    wait_for(lambda: js(browser, "return window.swingplate.jobChart.points") == 3
             and "SUCCEEDED" in browser.find_element(By.ID, "job-status").text, 20, "the watched job")
    assert browser.find_element(By.ID, "job-progress").get_attribute("value") == "3"
    assert js(browser, "return window.swingplate.jobChart.drawnPoints()") == 3
    assert client.jobs.status(job_id).state == 3  # JOB_STATE_SUCCEEDED on the server too
    assert len(client.jobs.results(job_id)) == 3
    show_tab(browser, "run")


def test_closing_the_page_mid_stream_cancels_the_call(browser, server):
    before = len(call_lines(server, "Simulate"))
    start_long_run(browser)
    dashboard = browser.current_window_handle
    browser.switch_to.new_window("tab")
    other = browser.current_window_handle
    browser.switch_to.window(dashboard)
    left = time.monotonic()
    browser.close()  # the dashboard's tab and its connections go away
    browser.switch_to.window(other)
    record = wait_for(lambda: call_lines(server, "Simulate")[before:], 5, "the server's call record")[0]
    assert record["status"] == "CANCELLED", record
    assert time.monotonic() - left < 2.0
    # (the last test: the browser is left on an empty tab)
