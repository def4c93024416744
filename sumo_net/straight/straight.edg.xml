<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.2 m lane each way, 50 km/h (13.89 m/s). The edge shape is the road centre line
     (the divider); each lane lies to the right of its edge (spreadType right), so the
     eastbound lane's centre is at y = -1.6 and the westbound lane's at y = +1.6. -->
<edges>
    <edge id="s_east" from="W" to="E" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
    <edge id="s_west" from="E" to="W" numLanes="1" speed="13.89" width="3.2" spreadType="right"/>
</edges>
