"""swingplate reproduce: the paper's figures through the server, the same
table (and files) as the local swingplate-reproduce computes in-library."""
import json
import os
import subprocess

import pytest

REPRODUCE = os.environ.get("SWINGPLATE_REPRODUCE")


def table(text):
    """The table rows, without the timing and 'wrote' lines."""
    return [line for line in text.splitlines() if line.startswith(("item", "1 ", "2 ", "3 ", "4 ", "5 ", "6 "))]


def test_reproduce_through_the_server(cli, tmp_path):
    done = cli("reproduce", "--points", "13", "--out", tmp_path, "-q")
    rows = table(done.stdout)
    assert rows[0].split()[:2] == ["item", "quantity"] and len(rows) > 50
    assert "scenarios in" in done.stdout and "(through the server)" in done.stdout
    report = json.loads((tmp_path / "reproduction.json").read_text())
    by_quantity = {(r["item"], r["quantity"], r["condition"]): r for r in report["rows"]}
    item1 = by_quantity[("1", "phi1(tau)", "c = 5e8, Dl = 0, Db = 0, D = 0.1, r = 0.025, M0 = 0")]
    assert item1["paper"] == 23.4249 and item1["paper_reproduction"]["verdict"] == "ok"
    # Item 6 is the known discrepancy (docs/model.md reading 6): about +7.8 % instead of 16.50 %.
    shift = next(r for r in report["rows"] if r["item"] == "6")
    assert 7.0 < shift["paper_reproduction"]["computed"] < 8.5 and shift["paper_reproduction"]["verdict"] == "DIFFERS"
    assert len((tmp_path / "figure4.csv").read_text().splitlines()) == 1 + 3 * 5 * 2 * 13
    assert (tmp_path / "reproduction.md").read_text().startswith("| item | quantity |")


@pytest.mark.skipif(not REPRODUCE, reason="needs SWINGPLATE_REPRODUCE (swingplate-reproduce)")
def test_same_table_as_the_local_tool(cli, tmp_path):
    remote = cli("reproduce", "--points", "13", "--out", tmp_path / "remote", "-q").stdout
    local = subprocess.run([REPRODUCE, "--points", "13", "--out", str(tmp_path / "local"), "--no-plot"],
                           check=True, capture_output=True, text=True).stdout
    assert table(remote) == table(local)
    for name in ("figure4.csv", "reproduction.md"):
        assert (tmp_path / "remote" / name).read_text() == (tmp_path / "local" / name).read_text(), name
