"""``cosim check``: expectations in scenario files as headless CI checks."""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET

import pytest

from .conftest import NETWORKS, run_cli
from .helpers import variant


def quick(tmp_path, name, expect: str, extra=()):
    """A 5 s Voronoi variant of hills (fast) with the given [expect] table."""
    path = variant(tmp_path, (r'^name = "hills"', f'name = "{name}"'), (r"^duration = 30.0", "duration = 5.0"),
                   (r'^name = "mpc"', 'name = "voronoi"'), (r"^\[expect\][\s\S]*\Z", expect), *extra,
                   name=f"{name}.toml")
    return path


def test_committed_scenarios_pass(capsys):
    assert run_cli("check", str(NETWORKS), "--jobs", "2") == 0
    out = capsys.readouterr().out
    assert "hills" in out and "case3" in out and "FAIL" not in out
    assert re.search(r"cosim check: \d+ passed, 0 failed", out)


def test_failing_expectation_exits_1_with_a_readable_row(tmp_path, capsys):
    good = quick(tmp_path, "good", '[expect]\nmin_separation = ">= 10.0"\n')
    bad = quick(tmp_path, "bad", '[expect]\nworst_seen_fraction = ">= 1.5"\nmin_clearance = "> 2.0"\n')
    junit, report = tmp_path / "junit.xml", tmp_path / "report.json"
    assert run_cli("check", str(good), str(bad), "--junit", str(junit), "--json", str(report)) == 1
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if "worst_seen_fraction >= 1.5" in line)
    assert row.startswith("bad") and "FAIL" in row
    assert re.search(r"cosim check: 2 passed, 1 failed", out)
    # JUnit XML, parsed back
    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites" and root.get("tests") == "3" and root.get("failures") == "1"
    suites = {s.get("name"): s for s in root.iter("testsuite")}
    assert set(suites) == {"good", "bad"} and suites["bad"].get("failures") == "1"
    failed = [c for c in root.iter("testcase") if c.find("failure") is not None]
    assert [c.get("name") for c in failed] == ["worst_seen_fraction >= 1.5"]
    assert "measured" in failed[0].find("failure").get("message")
    data = json.loads(report.read_text())
    assert data["passed"] is False and len(data["rows"]) == 3


@pytest.mark.parametrize("expect,message", [
    ('[expect]\nworst_seen = ">= 0.8"\n', "expect.worst_seen: unknown metric"),
    ('[expect]\nobjective = "at least 3"\n', 'expect.objective: must be a bound like ">= 0.8"'),
    ('[expect]\nobjective = 3\n', 'expect.objective: must be a bound like ">= 0.8"'),
    ('[expect]\nbeats = ["magic"]\n', "expect.beats: planner 'magic': not a built-in name"),
    ('[expect]\nbeats = ["voronoi"]\nbeats_by = "smaller"\n', 'expect.beats_by: must be "higher" or "lower"'),
])
def test_malformed_expectations_exit_2(tmp_path, capsys, expect, message):
    path = quick(tmp_path, "broken", expect)
    assert run_cli("check", str(path)) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err and str(path) in err


def test_crashing_scenario_fails_and_the_others_still_run(tmp_path, capsys):
    good = quick(tmp_path, "good", '[expect]\nmin_separation = ">= 10.0"\n')
    routes = tmp_path / "broken.rou.xml"
    routes.write_text('<routes><vehicle id="x" depart="0"><route edges="NOPE"/></vehicle></routes>')
    cfg = tmp_path / "broken.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NETWORKS / "hills" / "hills.net.xml"}"/>'
                   f'<route-files value="{routes}"/></input></configuration>')
    crash = quick(tmp_path, "crash", '[expect]\nmin_separation = ">= 10.0"\n',
                  extra=[(r"^sumocfg = .*$", f'sumocfg = "{cfg}"')])
    assert run_cli("check", str(crash), str(good), "--jobs", "2") == 1
    out = capsys.readouterr().out
    crash_row = next(line for line in out.splitlines() if line.startswith("crash"))
    assert "crashed" in crash_row and "FAIL" in crash_row and "NOPE" in crash_row
    good_row = next(line for line in out.splitlines() if line.startswith("good"))
    assert "pass" in good_row


def test_beats_runs_the_other_planner_on_the_same_scenario(tmp_path, capsys):
    path = quick(tmp_path, "duel", '[expect]\nbeats = ["standoff"]\nbeats_metric = "worst_seen_fraction"\n')
    code = run_cli("check", str(path))
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if "worst_seen_fraction: voronoi > standoff" in line)
    assert " vs " in row and code in (0, 1) and (("pass" in row) == (code == 0))


def test_beats_by_lower_compares_the_other_way(tmp_path, capsys):
    """On the same pair of runs, ``beats_by = "lower"`` passes exactly when "higher" fails
    (their values differ)."""
    results = {}
    for by in ("higher", "lower"):
        path = quick(tmp_path, f"duel-{by}", '[expect]\nbeats = ["standoff"]\nbeats_metric = "mean_distance_seen"\n'
                     f'beats_by = "{by}"\n')
        results[by] = run_cli("check", str(path))
        out = capsys.readouterr().out
        sign = ">" if by == "higher" else "<"
        assert f"mean_distance_seen: voronoi {sign} standoff" in out
    assert sorted(results.values()) == [0, 1]
