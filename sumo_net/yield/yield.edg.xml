<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.2 m lane each way on both roads. Edge ids are FROMTO of the node ids. The major road
     (WC CE / EC CW) is 50 km/h with priority 3, the minor road (SC CN / NC CS) 30 km/h with
     priority 1. Edge shapes are the road centre lines; lanes lie to their right. -->
<edges>
    <edge id="WC" from="W" to="C" priority="3" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
    <edge id="CE" from="C" to="E" priority="3" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
    <edge id="EC" from="E" to="C" priority="3" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
    <edge id="CW" from="C" to="W" priority="3" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
    <edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="8.33" width="3.2" spreadType="right"/>
    <edge id="CN" from="C" to="N" priority="1" numLanes="1" speed="8.33" width="3.2" spreadType="right"/>
    <edge id="NC" from="N" to="C" priority="1" numLanes="1" speed="8.33" width="3.2" spreadType="right"/>
    <edge id="CS" from="C" to="S" priority="1" numLanes="1" speed="8.33" width="3.2" spreadType="right"/>
</edges>
