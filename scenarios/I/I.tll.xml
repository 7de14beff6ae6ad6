<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed-time plan for Intersection I: four phases, each serving one approach (all its
     movements), clockwise from north. Link indices: N_in 0-2, E_in 3-5, S_in 6-8, W_in 9-11
     (right, through, left). Durations are rewritten from params.yaml (tl.green_s, tl.yellow_s). -->
<tlLogics>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
</tlLogics>
