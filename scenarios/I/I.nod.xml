<?xml version="1.0" encoding="UTF-8"?>
<!-- Intersection I: four-leg junction C; leg end nodes 115 m from the centre so that the
     approach lanes are 100 m long once netconvert has cut them at the junction shape. -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority" radius="4.5"/>
    <node id="N" x="0.0" y="115.0" type="dead_end"/>
    <node id="E" x="115.0" y="0.0" type="dead_end"/>
    <node id="S" x="0.0" y="-115.0" type="dead_end"/>
    <node id="W" x="-115.0" y="0.0" type="dead_end"/>
</nodes>
