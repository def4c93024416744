#!/usr/bin/env python3
"""Writes paper_track.nod.xml and paper_track.edg.xml (SUMO plain XML) for the paper track.

The track is described once, here, as a turtle path of the ROAD CENTRE LINE (the divider of
the two-way road): straights and circular arcs. Each direction has two 3.5 m lanes placed to
the right of the centre line (netconvert's default spreadType "right"), so the centre of the
ego's lane 0 (right lane) lies 1.5 * 3.5 = 5.25 m right of the centre line. Arc radii below
are chosen so that the LANE 0 radius is the design radius:
    left turn:  R_centre = R_lane0 - 5.25      right turn: R_centre = R_lane0 + 5.25
Sections (docs/networks.md has the sketch and the arc-length table measured on the net):
    A  left  90 deg, R_lane0 = 25 m      B  right 90 deg, R_lane0 = 18 m
    C  straight for the double lane change around the parked obstacle (scenario offset)
    D  right 90 deg, R_lane0 = 30 m (low-adhesion patch in the scenario)
    E  left  90 deg, R_lane0 = 25 m (diagonal wind zone in the scenario)
    F  straight for the slalom (scenario offset)
Junctions J1..J4 with side roads crossing at right angles (type priority_stop: the side
roads stop and yield to the track).
Run by build.sh; deterministic (no randomness).
"""
import math
import os

LANE_WIDTH = 3.5
LANES = 2
LANE0_OFFSET = (LANES - 0.5) * LANE_WIDTH  # 5.25 m right of the centre line
ARC_STEP_DEG = 3.0  # shape point spacing on arcs (chord error R(1-cos 1.5deg) < 1.3 cm)
SIDE_ARM = 60.0  # side-road arm length from the junction [m]

# Turtle program: ("node", name) | ("straight", length) | ("arc", "left"/"right", deg, R_lane0)
PROGRAM = [
    ("node", "N0"),
    ("straight", 60.0),
    ("node", "J1"),
    ("straight", 25.0),
    ("arc", "left", 90.0, 25.0),   # A
    ("straight", 40.0),
    ("arc", "right", 90.0, 18.0),  # B
    ("straight", 30.0),
    ("node", "J2"),
    ("straight", 140.0),           # C (double lane change on this straight)
    ("node", "J3"),
    ("straight", 30.0),
    ("arc", "right", 90.0, 30.0),  # D
    ("straight", 40.0),
    ("arc", "left", 90.0, 25.0),   # E
    ("straight", 30.0),
    ("node", "J4"),
    ("straight", 180.0),           # F (slalom on this straight)
    ("node", "N5"),
]
# Track edges between consecutive nodes (ego direction); the reverse edge is "-" + id.
EDGE_IDS = ["t_start", "t_AB", "t_C", "t_DE", "t_F"]
JUNCTIONS = ["J1", "J2", "J3", "J4"]


def run_turtle():
    x, y, h = 0.0, 0.0, 0.0  # heading CCW from east [rad]
    nodes = {}
    marks = []  # (label, x, y, heading) of every node and arc end, on the road centre line
    edges = []  # list of point lists between nodes
    pts = []
    for op in PROGRAM:
        if op[0] == "node":
            nodes[op[1]] = (x, y, h)
            marks.append((op[1], x, y, h))
            if pts:
                pts.append((x, y))
                edges.append(pts)
            pts = [(x, y)]
        elif op[0] == "straight":
            x += op[1] * math.cos(h)
            y += op[1] * math.sin(h)
            pts.append((x, y))
        else:
            _, side, deg, r_lane0 = op
            sign = 1.0 if side == "left" else -1.0
            r = r_lane0 - LANE0_OFFSET if side == "left" else r_lane0 + LANE0_OFFSET
            cx = x - sign * r * math.sin(h)
            cy = y + sign * r * math.cos(h)
            n = int(round(deg / ARC_STEP_DEG))
            h0 = h
            marks.append(("arc %s %g R%g start" % (side, deg, r_lane0), x, y, h))
            for i in range(1, n + 1):
                hh = h0 + sign * math.radians(deg) * i / n
                px = cx + sign * r * math.sin(hh)
                py = cy - sign * r * math.cos(hh)
                pts.append((px, py))
            h = h0 + sign * math.radians(deg)
            x, y = pts[-1]
            marks.append(("arc %s %g R%g end" % (side, deg, r_lane0), x, y, h))
    # remove the duplicate point appended after a straight right before a node
    clean = []
    for e in edges:
        c = [e[0]]
        for p in e[1:]:
            if math.hypot(p[0] - c[-1][0], p[1] - c[-1][1]) > 1e-6:
                c.append(p)
        clean.append(c)
    return nodes, clean, marks


def fmt(pts):
    return " ".join("%.3f,%.3f" % p for p in pts)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    nodes, edges, _ = run_turtle()
    node_lines = []
    edge_lines = []
    for name, (x, y, h) in nodes.items():
        kind = "priority_stop" if name in JUNCTIONS else "dead_end"
        node_lines.append('    <node id="%s" x="%.3f" y="%.3f" type="%s"/>' % (name, x, y, kind))
    node_names = [op[1] for op in PROGRAM if op[0] == "node"]
    for i, eid in enumerate(EDGE_IDS):
        a, b = node_names[i], node_names[i + 1]
        pts = edges[i]
        common = 'numLanes="%d" speed="13.89" priority="3" width="%.2f"' % (LANES, LANE_WIDTH)
        edge_lines.append('    <edge id="%s" from="%s" to="%s" %s shape="%s"/>' % (eid, a, b, common, fmt(pts)))
        edge_lines.append('    <edge id="-%s" from="%s" to="%s" %s shape="%s"/>'
                          % (eid, b, a, common, fmt(list(reversed(pts)))))
    # Side roads: perpendicular to the track at each junction, one lane per direction.
    for j in JUNCTIONS:
        x, y, h = nodes[j]
        lx, ly = -math.sin(h), math.cos(h)  # left of the track direction
        for arm, sgn in (("L", 1.0), ("R", -1.0)):
            nid = "%s%s" % (j, arm)
            node_lines.append('    <node id="%s" x="%.3f" y="%.3f" type="dead_end"/>'
                              % (nid, x + sgn * SIDE_ARM * lx, y + sgn * SIDE_ARM * ly))
            common = 'numLanes="1" speed="8.33" priority="1" width="3.20"'
            edge_lines.append('    <edge id="%s_in%s" from="%s" to="%s" %s/>' % (j, arm, nid, j, common))
            edge_lines.append('    <edge id="%s_out%s" from="%s" to="%s" %s/>' % (j, arm, j, nid, common))
    with open(os.path.join(here, "paper_track.nod.xml"), "w") as f:
        f.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
        f.write("<!-- generated by make_plain_xml.py; edit that script, not this file -->\n")
        f.write("<nodes>\n" + "\n".join(node_lines) + "\n</nodes>\n")
    with open(os.path.join(here, "paper_track.edg.xml"), "w") as f:
        f.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
        f.write("<!-- generated by make_plain_xml.py; edit that script, not this file -->\n")
        f.write("<edges>\n" + "\n".join(edge_lines) + "\n</edges>\n")


if __name__ == "__main__":
    main()
