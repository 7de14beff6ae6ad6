<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-115.00,-115.00,115.00,115.00" origBoundary="-115.00,-115.00,115.00,115.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-8.75,15.00 -9.14,12.27 -10.31,10.31 -12.27,9.14 -15.00,8.75"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-5.25,15.00 -5.25,-15.00"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-1.75,15.00 -0.70,7.67 2.44,2.44 7.67,-0.70 15.00,-1.75"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="15.00,8.75 12.27,9.14 10.31,10.31 9.14,12.27 8.75,15.00"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="15.00,5.25 -15.00,5.25"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="10.88" length="13.39" width="3.50" shape="15.00,1.75 7.67,0.70 2.54,-2.38"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="10.88" length="13.62" width="3.50" shape="2.54,-2.38 2.44,-2.44 -0.70,-7.67 -1.75,-15.00"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="8.75,-15.00 9.14,-12.27 10.31,-10.31 12.27,-9.14 15.00,-8.75"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="5.25,-15.00 5.25,15.00"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="1.75,-15.00 0.70,-7.67 -2.44,-2.44 -7.67,0.70 -15.00,1.75"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-15.00,-8.75 -12.27,-9.14 -10.31,-10.31 -9.14,-12.27 -8.75,-15.00"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-15.00,-5.25 15.00,-5.25"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="10.88" length="13.39" width="3.50" shape="-15.00,-1.75 -7.67,-0.70 -2.54,2.38"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="10.88" length="13.62" width="3.50" shape="-2.54,2.38 -2.44,2.44 0.70,7.67 1.75,15.00"/>
    </edge>

    <edge id="E_in" from="E" to="C" priority="2">
        <lane id="E_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="115.00,8.75 15.00,8.75"/>
        <lane id="E_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="115.00,5.25 15.00,5.25"/>
        <lane id="E_in_2" index="2" speed="13.89" length="100.00" width="3.50" shape="115.00,1.75 15.00,1.75"/>
    </edge>
    <edge id="E_out" from="C" to="E" priority="2">
        <lane id="E_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="15.00,-8.75 115.00,-8.75"/>
        <lane id="E_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="15.00,-5.25 115.00,-5.25"/>
        <lane id="E_out_2" index="2" speed="13.89" length="100.00" width="3.50" shape="15.00,-1.75 115.00,-1.75"/>
    </edge>
    <edge id="N_in" from="N" to="C" priority="1">
        <lane id="N_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-8.75,115.00 -8.75,15.00"/>
        <lane id="N_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-5.25,115.00 -5.25,15.00"/>
        <lane id="N_in_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-1.75,115.00 -1.75,15.00"/>
    </edge>
    <edge id="N_out" from="C" to="N" priority="1">
        <lane id="N_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,15.00 8.75,115.00"/>
        <lane id="N_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,15.00 5.25,115.00"/>
        <lane id="N_out_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,15.00 1.75,115.00"/>
    </edge>
    <edge id="S_in" from="S" to="C" priority="1">
        <lane id="S_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,-115.00 8.75,-15.00"/>
        <lane id="S_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,-115.00 5.25,-15.00"/>
        <lane id="S_in_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,-115.00 1.75,-15.00"/>
    </edge>
    <edge id="S_out" from="C" to="S" priority="1">
        <lane id="S_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-8.75,-15.00 -8.75,-115.00"/>
        <lane id="S_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-5.25,-15.00 -5.25,-115.00"/>
        <lane id="S_out_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-1.75,-15.00 -1.75,-115.00"/>
    </edge>
    <edge id="W_in" from="W" to="C" priority="2">
        <lane id="W_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-8.75 -15.00,-8.75"/>
        <lane id="W_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-5.25 -15.00,-5.25"/>
        <lane id="W_in_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-115.00,-1.75 -15.00,-1.75"/>
    </edge>
    <edge id="W_out" from="C" to="W" priority="2">
        <lane id="W_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,8.75 -115.00,8.75"/>
        <lane id="W_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,5.25 -115.00,5.25"/>
        <lane id="W_out_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-15.00,1.75 -115.00,1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="N_in_0 N_in_1 N_in_2 E_in_0 E_in_1 E_in_2 S_in_0 S_in_1 S_in_2 W_in_0 W_in_1 W_in_2" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_12_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0" shape="-10.50,15.00 10.50,15.00 11.00,12.50 11.62,11.62 12.50,11.00 13.62,10.62 15.00,10.50 15.00,-10.50 12.50,-11.00 11.62,-11.62 11.00,-12.50 10.62,-13.62 10.50,-15.00 -10.50,-15.00 -11.00,-12.50 -11.62,-11.62 -12.50,-11.00 -13.62,-10.62 -15.00,-10.50 -15.00,10.50 -12.50,11.00 -11.62,11.62 -11.00,12.50 -10.62,13.62" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="1"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="115.00" y="0.00" incLanes="E_out_0 E_out_1 E_out_2" intLanes="" shape="115.00,0.00 115.00,-10.50 115.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="115.00" incLanes="N_out_0 N_out_1 N_out_2" intLanes="" shape="0.00,115.00 10.50,115.00 0.00,115.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-115.00" incLanes="S_out_0 S_out_1 S_out_2" intLanes="" shape="0.00,-115.00 -10.50,-115.00 0.00,-115.00"/>
    <junction id="W" type="dead_end" x="-115.00" y="0.00" incLanes="W_out_0 W_out_1 W_out_2" intLanes="" shape="-115.00,0.00 -115.00,10.50 -115.00,0.00"/>

    <junction id=":C_12_0" type="internal" x="2.54" y="-2.38" incLanes=":C_5_0 W_in_1" intLanes=":C_2_0 :C_7_0 :C_8_0 :C_10_0"/>
    <junction id=":C_13_0" type="internal" x="-2.54" y="2.38" incLanes=":C_11_0 E_in_1" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_8_0"/>

    <connection from="E_in" to="N_out" fromLane="0" toLane="0" via=":C_3_0" dir="r" state="M"/>
    <connection from="E_in" to="W_out" fromLane="1" toLane="1" via=":C_4_0" dir="s" state="M"/>
    <connection from="E_in" to="S_out" fromLane="2" toLane="2" via=":C_5_0" dir="l" state="m"/>
    <connection from="N_in" to="W_out" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="M"/>
    <connection from="N_in" to="S_out" fromLane="1" toLane="1" via=":C_1_0" dir="s" state="m"/>
    <connection from="N_in" to="E_out" fromLane="2" toLane="2" via=":C_2_0" dir="l" state="m"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0" via=":C_6_0" dir="r" state="M"/>
    <connection from="S_in" to="N_out" fromLane="1" toLane="1" via=":C_7_0" dir="s" state="m"/>
    <connection from="S_in" to="W_out" fromLane="2" toLane="2" via=":C_8_0" dir="l" state="m"/>
    <connection from="W_in" to="S_out" fromLane="0" toLane="0" via=":C_9_0" dir="r" state="M"/>
    <connection from="W_in" to="E_out" fromLane="1" toLane="1" via=":C_10_0" dir="s" state="M"/>
    <connection from="W_in" to="N_out" fromLane="2" toLane="2" via=":C_11_0" dir="l" state="m"/>

    <connection from=":C_0" to="W_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="S_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="E_out" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C_3" to="N_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="W_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_5" to="S_out" fromLane="0" toLane="2" via=":C_12_0" dir="l" state="m"/>
    <connection from=":C_12" to="S_out" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C_6" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="N_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_8" to="W_out" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C_9" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="E_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="N_out" fromLane="0" toLane="2" via=":C_13_0" dir="l" state="m"/>
    <connection from=":C_13" to="N_out" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
