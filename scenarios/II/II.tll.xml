<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed-time plan for Intersection II: three phases, each serving one approach.
     Link indices: E_in 0-1 (through, left), S_in 2-3 (right, left), W_in 4-5 (right, through).
     Durations are rewritten from params.yaml (tl.green_s, tl.yellow_s). -->
<tlLogics>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="30" state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
        <phase duration="30" state="rrrrGG"/>
        <phase duration="3"  state="rrrryy"/>
    </tlLogic>
</tlLogics>
