<?xml version="1.0" encoding="UTF-8"?>
<!-- Intersection II: T-shaped junction C with legs W, E (major road) and S (minor road).
     Corner radius 8 m gives a box of 30 m along the major road and 22 m deep (the closed side
     of a T has no corners); leg end nodes at 115 m give 100 m approach lanes. -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority" radius="8.0"/>
    <node id="E" x="115.0" y="0.0" type="dead_end"/>
    <node id="S" x="0.0" y="-115.0" type="dead_end"/>
    <node id="W" x="-115.0" y="0.0" type="dead_end"/>
</nodes>
