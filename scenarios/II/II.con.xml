<?xml version="1.0" encoding="UTF-8"?>
<!-- W: lane 0 right (to S), lane 1 through (to E). E: lane 0 through (to W), lane 1 left (to S).
     S: lane 0 right (to E), lane 1 left (to W). -->
<connections>
    <connection from="W_in" to="S_out" fromLane="0" toLane="0"/>
    <connection from="W_in" to="E_out" fromLane="1" toLane="1"/>
    <connection from="E_in" to="W_out" fromLane="0" toLane="0"/>
    <connection from="E_in" to="S_out" fromLane="1" toLane="1"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0"/>
    <connection from="S_in" to="W_out" fromLane="1" toLane="1"/>
</connections>
