<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-115.00,-115.00,115.00,0.00" origBoundary="-115.00,-115.00,115.00,0.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="30.00" width="3.50" shape="15.00,5.25 -15.00,5.25"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="10.88" length="27.01" width="3.50" shape="15.00,1.75 7.67,0.70 2.44,-2.44 -0.70,-7.67 -1.75,-15.00"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="8.42" length="15.72" width="3.50" shape="5.25,-15.00 5.86,-10.73 7.69,-7.69 10.73,-5.86 15.00,-5.25"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="10.88" length="27.01" width="3.50" shape="1.75,-15.00 0.70,-7.67 -2.44,-2.44 -7.67,0.70 -15.00,1.75"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="8.42" length="15.72" width="3.50" shape="-15.00,-5.25 -10.73,-5.86 -7.69,-7.69 -5.86,-10.73 -5.25,-15.00"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-15.00,-1.75 15.00,-1.75"/>
    </edge>

    <edge id="E_in" from="E" to="C" priority="2">
        <lane id="E_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="115.00,5.25 15.00,5.25"/>
        <lane id="E_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="115.00,1.75 15.00,1.75"/>
    </edge>
    <edge id="E_out" from="C" to="E" priority="2">
        <lane id="E_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="15.00,-5.25 115.00,-5.25"/>
        <lane id="E_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="15.00,-1.75 115.00,-1.75"/>
    </edge>
    <edge id="S_in" from="S" to="C" priority="1">
        <lane id="S_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="5.25,-115.00 5.25,-15.00"/>
        <lane id="S_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="1.75,-115.00 1.75,-15.00"/>
    </edge>
    <edge id="S_out" from="C" to="S" priority="1">
        <lane id="S_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-5.25,-15.00 -5.25,-115.00"/>
        <lane id="S_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-1.75,-15.00 -1.75,-115.00"/>
    </edge>
    <edge id="W_in" from="W" to="C" priority="2">
        <lane id="W_in_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-5.25 -15.00,-5.25"/>
        <lane id="W_in_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-1.75 -15.00,-1.75"/>
    </edge>
    <edge id="W_out" from="C" to="W" priority="2">
        <lane id="W_out_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,5.25 -115.00,5.25"/>
        <lane id="W_out_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,1.75 -115.00,1.75"/>
    </edge>

    <junction id="C" type="allway_stop" x="0.00" y="0.00" incLanes="E_in_0 E_in_1 S_in_0 S_in_1 W_in_0 W_in_1" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0" shape="15.00,7.00 15.00,-7.00 12.56,-7.22 10.56,-7.89 9.00,-9.00 7.89,-10.56 7.22,-12.56 7.00,-15.00 -7.00,-15.00 -7.22,-12.56 -7.89,-10.56 -9.00,-9.00 -10.56,-7.89 -12.56,-7.22 -15.00,-7.00 -15.00,7.00" radius="8.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="101000" foes="101000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="001010" foes="001010" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="115.00" y="0.00" incLanes="E_out_0 E_out_1" intLanes="" shape="115.00,0.00 115.00,-7.00 115.00,0.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-115.00" incLanes="S_out_0 S_out_1" intLanes="" shape="0.00,-115.00 -7.00,-115.00 0.00,-115.00"/>
    <junction id="W" type="dead_end" x="-115.00" y="0.00" incLanes="W_out_0 W_out_1" intLanes="" shape="-115.00,0.00 -115.00,7.00 -115.00,0.00"/>

    <connection from="E_in" to="W_out" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="w"/>
    <connection from="E_in" to="S_out" fromLane="1" toLane="1" via=":C_1_0" dir="l" state="w"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0" via=":C_2_0" dir="r" state="w"/>
    <connection from="S_in" to="W_out" fromLane="1" toLane="1" via=":C_3_0" dir="l" state="w"/>
    <connection from="W_in" to="S_out" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="w"/>
    <connection from="W_in" to="E_out" fromLane="1" toLane="1" via=":C_5_0" dir="s" state="w"/>

    <connection from=":C_0" to="W_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="S_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_2" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_3" to="W_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C_4" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="E_out" fromLane="0" toLane="1" dir="s" state="M"/>

</net>
