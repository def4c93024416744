#!/bin/sh
# Regenerates the paper track network from its plain-XML sources (docs/networks.md).
# 1. make_plain_xml.py writes paper_track.nod.xml / paper_track.edg.xml from the turtle
#    description of the road centre line (radii, lengths, junctions).
# 2. netconvert builds paper_track.net.xml. No turnarounds (dead ends are the track ends and
#    the side-road ends); junction radius 8 m; offsets zeroed so net coordinates equal the
#    plain-XML coordinates (the docs' sketch and table are in those coordinates).
set -e
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
python3 make_plain_xml.py
netconvert --node-files paper_track.nod.xml --edge-files paper_track.edg.xml \
  --output-file paper_track.net.xml \
  --no-turnarounds true --offset.disable-normalization true \
  --default.junctions.radius 8 --junctions.corner-detail 5 \
  --no-warnings false
