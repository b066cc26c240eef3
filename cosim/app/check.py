"""Scenario expectations as headless checks: ``cosim check [PATH ...]``.

A scenario file's ``[expect]`` table states bounds on the metrics of its run
summary, and optionally that its planner beats other planners on one metric:

    [expect]
    worst_seen_fraction = ">= 0.8"     # OPERATOR NUMBER, OPERATOR one of >= <= > <
    min_separation = ">= 10"
    beats = ["voronoi", "standoff"]    # the scenario's planner scores higher than each ...
    beats_metric = "objective"         # ... on this metric (default: objective)

``cosim check`` runs every scenario given (files, or directories searched for
``*.toml`` scenario files), each planner of a scenario in its own process
(``--jobs N`` at once), headless and without recordings unless ``--record``; it
prints one row per expectation, writes ``--junit FILE`` (JUnit XML) and ``--json
FILE``, and exits 0 when all pass, 1 when any fails (a crashed run fails its
expectations with the error, the others still run), 2 on bad input.
"""

from __future__ import annotations

import json
import math
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

from ..config.scenario import load_scenario
from ..errors import InputError
from .run import BatchRun, run_batch


# ------------------------------------------------------------------------ running
def discover(paths: list[Path]) -> list[Path]:
    found = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            found += sorted(q for q in p.rglob("*.toml"))
        elif p.is_file():
            found.append(p)
        else:
            raise InputError(p, None, "no such file or directory")
    if not found:
        raise InputError(", ".join(map(str, paths)), None, "no scenario files found")
    return found


@dataclass
class Row:
    scenario: str
    file: str
    expectation: str
    measured: str
    passed: bool
    message: str = ""


def check(paths: list[Path], jobs: int = 1, record_dir: Path | None = None) -> list[Row]:
    """Validate every scenario first (bad input: nothing runs), then run and compare."""
    files = discover(paths)
    scenarios = [(f, load_scenario(f)) for f in files]
    requests: list[tuple[int, BatchRun]] = []
    for k, (f, sc) in enumerate(scenarios):
        for planner in (None, *sc.expect.beats):
            out = record_dir / f"{sc.name}-{planner or sc.planner.name}" if record_dir else None
            requests.append((k, BatchRun(f, (("planner", planner),) if planner else (), out, record=out is not None)))
    results = run_batch([r for _, r in requests], jobs=jobs)
    rows: list[Row] = []
    for k, (f, sc) in enumerate(scenarios):
        own, *others = [res for (i, _), res in zip(requests, results) if i == k]
        rows += _rows(f, sc, own, others)
    return rows


def _rows(f: Path, sc, own: dict, others: list[dict]) -> list[Row]:
    exp = sc.expect
    out = []
    if exp.empty:
        passed = own["status"] == "ok"
        return [Row(sc.name, str(f), "runs to the end", "finished" if passed else "crashed", passed,
                    own["error"])]
    for bound in exp.bounds:
        if own["error"]:
            out.append(Row(sc.name, str(f), str(bound), "crashed", False, own["error"]))
            continue
        value = own["summary"][bound.metric]
        out.append(Row(sc.name, str(f), str(bound), _fmt(value), bound.holds(value)))
    for other in others:
        sign = ">" if exp.beats_by == "higher" else "<"
        label = f"{exp.beats_metric}: {sc.planner.name} {sign} {other['planner']}"
        if own["error"] or other["error"]:
            out.append(Row(sc.name, str(f), label, "crashed", False, own["error"] or other["error"]))
            continue
        mine, theirs = own["summary"][exp.beats_metric], other["summary"][exp.beats_metric]
        ok = mine is not None and theirs is not None and (mine > theirs if sign == ">" else mine < theirs)
        out.append(Row(sc.name, str(f), label, f"{_fmt(mine)} vs {_fmt(theirs)}", ok))
    return out


def _fmt(value) -> str:
    return "n/a" if value is None or (isinstance(value, float) and not math.isfinite(value)) else f"{value:.4g}"


# ------------------------------------------------------------------------ reports
def table(rows: list[Row]) -> str:
    head = ("scenario", "expectation", "measured", "result")
    body = [(r.scenario, r.expectation, r.measured, ("pass" if r.passed else "FAIL") +
             (f": {r.message}" if r.message else "")) for r in rows]
    widths = [max(len(x[i]) for x in [head, *body]) for i in range(3)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(head, widths)) + "  " + head[3]]
    lines += ["  ".join(c.ljust(w) for c, w in zip(row, widths)) + "  " + row[3] for row in body]
    return "\n".join(lines)


def write_junit(rows: list[Row], path: Path) -> None:
    suites = ET.Element("testsuites", name="cosim check", tests=str(len(rows)),
                        failures=str(sum(not r.passed for r in rows)))
    by_scenario: dict[str, list[Row]] = {}
    for r in rows:
        by_scenario.setdefault(r.scenario, []).append(r)
    for name, items in by_scenario.items():
        suite = ET.SubElement(suites, "testsuite", name=name, tests=str(len(items)),
                              failures=str(sum(not r.passed for r in items)), file=items[0].file)
        for r in items:
            case = ET.SubElement(suite, "testcase", classname=f"cosim.check.{name}", name=r.expectation)
            if not r.passed:
                fail = ET.SubElement(case, "failure", message=f"measured {r.measured}" +
                                     (f": {r.message}" if r.message else ""))
                fail.text = f"{r.expectation}: measured {r.measured}. {r.message}".strip()
            ET.SubElement(case, "system-out").text = f"measured {r.measured}"
    ET.ElementTree(suites).write(path, encoding="utf-8", xml_declaration=True)


def write_json(rows: list[Row], path: Path) -> None:
    data = {"passed": all(r.passed for r in rows), "rows": [asdict(r) for r in rows]}
    Path(path).write_text(json.dumps(data, indent=2) + "\n")


def run_check(paths: list[Path], jobs: int = 1, junit: Path | None = None, json_path: Path | None = None,
              record: bool = False, quiet: bool = False) -> int:
    record_dir = Path(tempfile.mkdtemp(prefix="cosim-check-")) if record else None
    rows = check(paths, jobs=jobs, record_dir=record_dir)
    if not quiet:
        print(table(rows))
        if record_dir:
            print(f"cosim check: recordings in {record_dir}")
    if junit:
        write_junit(rows, junit)
    if json_path:
        write_json(rows, json_path)
    failed = sum(not r.passed for r in rows)
    if not quiet:
        print(f"cosim check: {len(rows) - failed} passed, {failed} failed")
    return 1 if failed else 0
