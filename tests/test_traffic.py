"""The SUMO session: immutable snapshots, appeared/left sets, clear errors, always closed."""

from __future__ import annotations

import dataclasses
import math

import pytest

from cosim.errors import InputError
from cosim.traffic.session import TrafficSession
from cosim.traffic.sumo_files import read_sumocfg

from .conftest import NETWORKS


def test_snapshots_are_immutable_and_track_appeared_and_left():
    files = read_sumocfg(NETWORKS / "hills" / "hills.sumocfg")
    seen_appear, seen_left, present = set(), set(), set()
    with TrafficSession(files, 0.1, seed=0) as traffic:
        first = traffic.snapshot()
        # every vehicle departs at t = 0 and is in the first snapshot
        assert first.time == 0.0 and [v.id for v in first.vehicles] == ["a0", "a1", "a2", "b0", "b1"]
        present = {v.id for v in first.vehicles}
        assert first.appeared == present
        seen_appear |= first.appeared
        for _ in range(300):
            traffic.step()
            snap = traffic.snapshot()
            ids = {v.id for v in snap.vehicles}
            assert snap.appeared == ids - present and snap.left == present - ids
            seen_appear |= snap.appeared
            seen_left |= snap.left
            present = ids
        v = snap.vehicles[0]
        with pytest.raises(dataclasses.FrozenInstanceError):
            v.x = 0.0
        assert v.route[v.route_index] == v.edge or v.edge.startswith(":")
        assert -math.pi <= v.heading <= math.pi and v.vclass == "passenger"
    assert seen_appear == {"a0", "a1", "a2", "b0", "b1"}
    # a new session can start after the previous one closed
    with TrafficSession(files, 0.1, seed=0) as traffic:
        traffic.step()
        assert abs(traffic.time - 0.1) < 1e-9 and traffic.snapshot().time == traffic.time


def test_heading_matches_motion():
    files = read_sumocfg(NETWORKS / "hills" / "hills.sumocfg")
    with TrafficSession(files, 0.1, seed=0) as traffic:
        for _ in range(60):
            traffic.step()
        a = traffic.snapshot().by_id
        traffic.step()
        b = traffic.snapshot().by_id
    for vid in set(a) & set(b):
        if a[vid].edge == b[vid].edge and not a[vid].edge.startswith(":") and a[vid].speed > 0.5:
            moved = math.atan2(b[vid].y - a[vid].y, b[vid].x - a[vid].x)
            assert abs(math.remainder(moved - a[vid].heading, 2 * math.pi)) < 0.05


BROKEN_NET = ('<net version="1.20"><location netOffset="0,0" convBoundary="0,0,1,1" origBoundary="0,0,1,1" '
              'projParameter="!"/><edge id="x" from="a" to="b"><lane id="x_0" index="0" speed="1" length="1" '
              'shape="0,0 1,1"/></edge></net>')


def write_config(tmp_path, net_text):
    (tmp_path / "bad.net.xml").write_text(net_text)
    (tmp_path / "r.rou.xml").write_text("<routes/>")
    cfg = tmp_path / "bad.sumocfg"
    cfg.write_text('<configuration><input><net-file value="bad.net.xml"/>'
                   '<route-files value="r.rou.xml"/></input></configuration>')
    return cfg


def test_broken_net_file_names_the_file_and_sumos_reason(tmp_path):
    files = read_sumocfg(write_config(tmp_path, BROKEN_NET))
    with pytest.raises(InputError) as err:
        TrafficSession(files, 0.1, seed=0)
    message = str(err.value)
    assert "bad.sumocfg" in message and "\n" not in message
    assert "Unknown from-node 'a' for edge 'x'" in message  # SUMO's own reason, from its stderr
    # the failed start left nothing running: a good session starts
    with TrafficSession(read_sumocfg(NETWORKS / "hills" / "hills.sumocfg"), 0.1, seed=0):
        pass


def test_truncated_xml_is_named_before_sumo_sees_it(tmp_path):
    """libsumo segfaults on truncated XML; it must never get that far."""
    with pytest.raises(InputError, match=r"bad\.net\.xml: not well-formed XML"):
        read_sumocfg(write_config(tmp_path, "<net><edge id='x'>"))


def test_missing_route_file_is_named(tmp_path):
    cfg = tmp_path / "x.sumocfg"
    net = (NETWORKS / "hills" / "hills.net.xml").resolve()
    cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                   '<route-files value="nope.rou.xml"/></input></configuration>')
    with pytest.raises(InputError, match="nope.rou.xml does not exist"):
        read_sumocfg(cfg)


def test_session_closed_when_the_body_fails():
    files = read_sumocfg(NETWORKS / "hills" / "hills.sumocfg")
    with pytest.raises(ZeroDivisionError):
        with TrafficSession(files, 0.1, seed=0):
            1 / 0
    with TrafficSession(files, 0.1, seed=0):  # would raise if the first were still open
        pass


def test_gzipped_network_and_a_gui_only_section_load_and_run(tmp_path):
    """SUMO files as users have them: a ``.net.xml.gz`` and a sumocfg with a ``<gui_only>``
    section (as in SUMO's shipped examples) load, run, and give the same vehicles as the plain
    files."""
    import gzip

    from .conftest import NETWORKS

    hills = NETWORKS / "hills"
    with open(hills / "hills.net.xml", "rb") as src, gzip.open(tmp_path / "hills.net.xml.gz", "wb") as dst:
        dst.write(src.read())
    (tmp_path / "hills.rou.xml").write_bytes((hills / "hills.rou.xml").read_bytes())
    config = tmp_path / "hills.sumocfg"
    config.write_text('<configuration>\n  <input>\n    <net-file value="hills.net.xml.gz"/>\n'
                      '    <route-files value="hills.rou.xml"/>\n  </input>\n'
                      '  <gui_only>\n    <gui-settings-file value="missing.settings.xml"/>\n'
                      '    <osg-view value="true"/>\n  </gui_only>\n</configuration>\n')
    files = read_sumocfg(config)
    assert files.gui_only and files.net.name == "hills.net.xml.gz"

    def positions(files):
        with TrafficSession(files, 0.1, 0) as session:
            for _ in range(20):
                session.step()
            return [(v.id, round(v.x, 6), round(v.y, 6), round(v.z, 6)) for v in session.snapshot().vehicles]

    assert positions(files) == positions(read_sumocfg(hills / "hills.sumocfg"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hills.net.xml.gz", "hills.rou.xml", "hills.sumocfg"]
    from cosim.traffic.roads import lane_shapes, network_boundary

    assert network_boundary(files.net) == network_boundary(hills / "hills.net.xml")
    assert len(lane_shapes(files.net)) == len(lane_shapes(hills / "hills.net.xml"))
