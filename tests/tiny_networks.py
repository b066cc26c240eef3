"""Tiny SUMO networks built in code (plain XML + netconvert), flat, for the predictor tests."""

from __future__ import annotations

from pathlib import Path

from cosim.traffic import roads


def build(tmp: Path, name: str, nodes, edges, turnarounds: bool = False) -> Path:
    """nodes: (id, x, y); edges: (id, from, to) one lane each, 10 m/s."""
    prefix = tmp / name
    with open(f"{prefix}.nod.xml", "w") as f:
        f.write("<nodes>\n")
        for nid, x, y in nodes:
            f.write(f'  <node id="{nid}" x="{x}" y="{y}" type="priority"/>\n')
        f.write("</nodes>\n")
    with open(f"{prefix}.edg.xml", "w") as f:
        f.write("<edges>\n")
        for eid, a, b in edges:
            f.write(f'  <edge id="{eid}" from="{a}" to="{b}" numLanes="1" speed="10"/>\n')
        f.write("</edges>\n")
    out = tmp / f"{name}.net.xml"
    roads.build_from_plain(prefix, out, ("--no-turnarounds", "false" if turnarounds else "true"))
    return out


def straight(tmp):
    """A -> B -> C, 100 m each, one way; C is a dead end."""
    return build(tmp, "straight", [("A", 0, 0), ("B", 100, 0), ("C", 200, 0)],
                 [("AB", "A", "B"), ("BC", "B", "C")])


def t_junction(tmp):
    """W -> C, then C -> E or C -> S."""
    return build(tmp, "t", [("W", 0, 100), ("C", 100, 100), ("E", 200, 100), ("S", 100, 0)],
                 [("WC", "W", "C"), ("CE", "C", "E"), ("CS", "C", "S")])


def diamond(tmp):
    """S -> A, A -> B -> D and A -> C -> D, D -> E."""
    return build(tmp, "diamond", [("S", -100, 0), ("A", 0, 0), ("B", 100, 80), ("C", 100, -80), ("D", 200, 0),
                                  ("E", 300, 0)],
                 [("SA", "S", "A"), ("AB", "A", "B"), ("AC", "A", "C"), ("BD", "B", "D"), ("CD", "C", "D"),
                  ("DE", "D", "E")])


def loop(tmp):
    """A one-way ring of four 50 m edges."""
    return build(tmp, "loop", [("N1", 0, 0), ("N2", 50, 0), ("N3", 50, 50), ("N4", 0, 50)],
                 [("e12", "N1", "N2"), ("e23", "N2", "N3"), ("e34", "N3", "N4"), ("e41", "N4", "N1")])


def two_way(tmp, turnarounds: bool):
    """A <-> B <-> C, 100 m each, both directions."""
    return build(tmp, "twoway_t" if turnarounds else "twoway", [("A", 0, 0), ("B", 100, 0), ("C", 200, 0)],
                 [("AB", "A", "B"), ("BA", "B", "A"), ("BC", "B", "C"), ("CB", "C", "B")], turnarounds)
