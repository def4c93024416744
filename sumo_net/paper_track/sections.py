#!/usr/bin/env python3
"""Prints the ego route centre line length and the arc length of every design mark (nodes,
arc starts/ends) along the ego route's lane 0, measured on the generated paper_track.net.xml
(lane shapes plus the junction internal lanes between consecutive edges, as the C++ bridge
builds it). The section table in docs/networks.md is taken from this output."""
import math
import os
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the source tree

sys.path.insert(0, os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402

import make_plain_xml as track  # noqa: E402

ROUTE = track.EDGE_IDS
LANE = 0


def centre_line(net):
    pts = []
    for i, eid in enumerate(ROUTE):
        lane = net.getEdge(eid).getLane(LANE)
        pts += lane.getShape()
        if i + 1 < len(ROUTE):
            conns = [c for c in lane.getOutgoing() if c.getToLane().getEdge().getID() == ROUTE[i + 1]]
            via = conns[0].getViaLaneID()
            while via:
                vl = net.getLane(via)
                pts += vl.getShape()
                nxt = vl.getOutgoing()
                via = nxt[0].getViaLaneID() if nxt and nxt[0].getViaLaneID() else ""
    clean = [pts[0]]
    for p in pts[1:]:
        if math.hypot(p[0] - clean[-1][0], p[1] - clean[-1][1]) > 1e-6:
            clean.append(p)
    return clean


def project(pts, q):
    best = (1e18, 0.0)
    s = 0.0
    for a, b in zip(pts, pts[1:]):
        dx, dy = b[0] - a[0], b[1] - a[1]
        L = math.hypot(dx, dy)
        t = max(0.0, min(1.0, ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (L * L)))
        px, py = a[0] + t * dx, a[1] + t * dy
        d = math.hypot(q[0] - px, q[1] - py)
        if d < best[0]:
            best = (d, s + t * L)
        s += L
    return best


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    net = sumolib.net.readNet(os.path.join(here, "paper_track.net.xml"), withInternal=True)
    pts = centre_line(net)
    total = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))
    print("route %s lane %d: centre line length %.2f m, %d points" % (" ".join(ROUTE), LANE, total, len(pts)))
    _, _, marks = track.run_turtle()
    for label, x, y, h in marks:
        q = (x + track.LANE0_OFFSET * math.sin(h), y - track.LANE0_OFFSET * math.cos(h))
        d, s = project(pts, q)
        print("  %-24s s = %7.2f m  (lane-0 point %.2f, %.2f; off line %.3f m)" % (label, s, q[0], q[1], d))
    s = 0.0
    for i, eid in enumerate(ROUTE):
        lane = net.getEdge(eid).getLane(LANE)
        p0 = lane.getShape()[0]
        print("  edge %-8s lane 0 starts at s = %7.2f, length %.2f" % (eid, project(pts, p0)[1], lane.getLength()))


if __name__ == "__main__":
    main()
