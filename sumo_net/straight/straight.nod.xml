<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight urban road for the lead-vehicle braking test (docs/networks.md, section 3):
     two dead ends 1000 m apart on the x axis. -->
<nodes>
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="E" x="1000.0" y="0.0" type="dead_end"/>
</nodes>
