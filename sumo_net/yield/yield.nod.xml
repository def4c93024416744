<?xml version="1.0" encoding="UTF-8"?>
<!-- Unsignalised crossing (docs/networks.md, section 4): a major road west-east crossing a
     minor road south-north at C = (0, 0); arms 300 m long to dead ends. C is a netconvert
     `priority` junction: the major road (edge priority 3) has right of way, the minor road
     (priority 1) yields without a mandatory stop. -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority"/>
    <node id="W" x="-300.0" y="0.0" type="dead_end"/>
    <node id="E" x="300.0" y="0.0" type="dead_end"/>
    <node id="S" x="0.0" y="-300.0" type="dead_end"/>
    <node id="N" x="0.0" y="300.0" type="dead_end"/>
</nodes>
