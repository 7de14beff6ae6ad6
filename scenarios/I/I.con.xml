<?xml version="1.0" encoding="UTF-8"?>
<!-- One dedicated lane per movement: lane 0 turns right, lane 1 goes through, lane 2 turns left.
     Each movement feeds its own exit lane. -->
<connections>
    <connection from="N_in" to="W_out" fromLane="0" toLane="0"/>
    <connection from="N_in" to="S_out" fromLane="1" toLane="1"/>
    <connection from="N_in" to="E_out" fromLane="2" toLane="2"/>
    <connection from="E_in" to="N_out" fromLane="0" toLane="0"/>
    <connection from="E_in" to="W_out" fromLane="1" toLane="1"/>
    <connection from="E_in" to="S_out" fromLane="2" toLane="2"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0"/>
    <connection from="S_in" to="N_out" fromLane="1" toLane="1"/>
    <connection from="S_in" to="W_out" fromLane="2" toLane="2"/>
    <connection from="W_in" to="S_out" fromLane="0" toLane="0"/>
    <connection from="W_in" to="E_out" fromLane="1" toLane="1"/>
    <connection from="W_in" to="N_out" fromLane="2" toLane="2"/>
</connections>
