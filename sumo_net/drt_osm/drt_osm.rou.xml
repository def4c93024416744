<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic for scenarios/drt_osm.yaml on SUMO's own OSM import of Berlin-Adlershof,
     $SUMO_HOME/tools/game/DRT/osm.net.xml (shipped with SUMO, not copied here; sumo_net/drt_osm/README.md).
     Hand-written, deterministic: fixed-period flows, SUMO routes each from/to pair itself. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.89" accel="2.6" decel="4.5" sigma="0"/>
    <!-- Ahead of the ego, on its route (lane 1 and 2 of the four-lane approach). -->
    <flow id="ahead" type="car" begin="0" end="3600" period="12" from="670062912#1" to="143308532#2" departLane="best" departSpeed="max"/>
    <!-- The opposite carriageway, towards the ego. -->
    <flow id="oncoming" type="car" begin="0" end="3600" period="10" from="46039050#4" to="143308549#1" departLane="best" departSpeed="max"/>
</routes>
