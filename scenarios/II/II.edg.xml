<?xml version="1.0" encoding="UTF-8"?>
<!-- Intersection II: one dedicated lane per movement on each approach; exits carry one lane
     per movement that feeds them. -->
<edges>
    <edge id="E_in" from="E" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="E_out" from="C" to="E" numLanes="2" speed="13.89" priority="2"/>
    <edge id="S_in" from="S" to="C" numLanes="2" speed="13.89" priority="1"/>
    <edge id="S_out" from="C" to="S" numLanes="2" speed="13.89" priority="1"/>
    <edge id="W_in" from="W" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="W_out" from="C" to="W" numLanes="2" speed="13.89" priority="2"/>
</edges>
