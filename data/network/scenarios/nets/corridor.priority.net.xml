<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-115.00,-115.00,515.00,115.00" origBoundary="-115.00,-115.00,515.00,115.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-8.75,15.00 -9.14,12.27 -10.31,10.31 -12.27,9.14 -15.00,8.75"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-5.25,15.00 -5.25,-15.00"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-1.75,15.00 -0.70,7.67 2.44,2.44 7.67,-0.70 15.00,-1.75"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="15.00,8.75 12.27,9.14 10.31,10.31 9.14,12.27 8.75,15.00"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="15.00,5.25 -15.00,5.25"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="10.88" length="13.39" width="3.50" shape="15.00,1.75 7.67,0.70 2.54,-2.38"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="10.88" length="13.62" width="3.50" shape="2.54,-2.38 2.44,-2.44 -0.70,-7.67 -1.75,-15.00"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="8.75,-15.00 9.14,-12.27 10.31,-10.31 12.27,-9.14 15.00,-8.75"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="5.25,-15.00 5.25,15.00"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="1.75,-15.00 0.70,-7.67 -2.44,-2.44 -7.67,0.70 -15.00,1.75"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-15.00,-8.75 -12.27,-9.14 -10.31,-10.31 -9.14,-12.27 -8.75,-15.00"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-15.00,-5.25 15.00,-5.25"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="10.88" length="13.39" width="3.50" shape="-15.00,-1.75 -7.67,-0.70 -2.54,2.38"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="10.88" length="13.62" width="3.50" shape="-2.54,2.38 -2.44,2.44 0.70,7.67 1.75,15.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="191.25,15.00 190.86,12.27 189.69,10.31 187.73,9.14 185.00,8.75"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="194.75,15.00 194.75,-15.00"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="198.25,15.00 199.30,7.67 202.44,2.44 207.67,-0.70 215.00,-1.75"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="215.00,8.75 212.27,9.14 210.31,10.31 209.14,12.27 208.75,15.00"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="215.00,5.25 185.00,5.25"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="10.88" length="13.39" width="3.50" shape="215.00,1.75 207.67,0.70 202.54,-2.38"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="10.88" length="13.62" width="3.50" shape="202.54,-2.38 202.44,-2.44 199.30,-7.67 198.25,-15.00"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="208.75,-15.00 209.14,-12.27 210.31,-10.31 212.27,-9.14 215.00,-8.75"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="205.25,-15.00 205.25,15.00"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="201.75,-15.00 200.70,-7.67 197.56,-2.44 192.33,0.70 185.00,1.75"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="185.00,-8.75 187.73,-9.14 189.69,-10.31 190.86,-12.27 191.25,-15.00"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="185.00,-5.25 215.00,-5.25"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="10.88" length="13.39" width="3.50" shape="185.00,-1.75 192.33,-0.70 197.46,2.38"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="10.88" length="13.62" width="3.50" shape="197.46,2.38 197.56,2.44 200.70,7.67 201.75,15.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="391.25,15.00 390.86,12.27 389.69,10.31 387.73,9.14 385.00,8.75"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="394.75,15.00 394.75,-15.00"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="398.25,15.00 399.30,7.67 402.44,2.44 407.67,-0.70 415.00,-1.75"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="415.00,8.75 412.27,9.14 410.31,10.31 409.14,12.27 408.75,15.00"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="415.00,5.25 385.00,5.25"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="10.88" length="13.39" width="3.50" shape="415.00,1.75 407.67,0.70 402.54,-2.38"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="10.88" length="13.62" width="3.50" shape="402.54,-2.38 402.44,-2.44 399.30,-7.67 398.25,-15.00"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="408.75,-15.00 409.14,-12.27 410.31,-10.31 412.27,-9.14 415.00,-8.75"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="405.25,-15.00 405.25,15.00"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="401.75,-15.00 400.70,-7.67 397.56,-2.44 392.33,0.70 385.00,1.75"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="385.00,-8.75 387.73,-9.14 389.69,-10.31 390.86,-12.27 391.25,-15.00"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="385.00,-5.25 415.00,-5.25"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="10.88" length="13.39" width="3.50" shape="385.00,-1.75 392.33,-0.70 397.46,2.38"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="10.88" length="13.62" width="3.50" shape="397.46,2.38 397.56,2.44 400.70,7.67 401.75,15.00"/>
    </edge>

    <edge id="A0-A0N" from="A0" to="A0N" priority="1">
        <lane id="A0-A0N_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,15.00 8.75,115.00"/>
        <lane id="A0-A0N_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,15.00 5.25,115.00"/>
        <lane id="A0-A0N_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,15.00 1.75,115.00"/>
    </edge>
    <edge id="A0-A0S" from="A0" to="A0S" priority="1">
        <lane id="A0-A0S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-8.75,-15.00 -8.75,-115.00"/>
        <lane id="A0-A0S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-5.25,-15.00 -5.25,-115.00"/>
        <lane id="A0-A0S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-1.75,-15.00 -1.75,-115.00"/>
    </edge>
    <edge id="A0-A0W" from="A0" to="A0W" priority="2">
        <lane id="A0-A0W_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,8.75 -115.00,8.75"/>
        <lane id="A0-A0W_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,5.25 -115.00,5.25"/>
        <lane id="A0-A0W_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-15.00,1.75 -115.00,1.75"/>
    </edge>
    <edge id="A0-B0" from="A0" to="B0" priority="2">
        <lane id="A0-B0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="15.00,-8.75 185.00,-8.75"/>
        <lane id="A0-B0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="15.00,-5.25 185.00,-5.25"/>
        <lane id="A0-B0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="15.00,-1.75 185.00,-1.75"/>
    </edge>
    <edge id="A0N-A0" from="A0N" to="A0" priority="1">
        <lane id="A0N-A0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-8.75,115.00 -8.75,15.00"/>
        <lane id="A0N-A0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-5.25,115.00 -5.25,15.00"/>
        <lane id="A0N-A0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-1.75,115.00 -1.75,15.00"/>
    </edge>
    <edge id="A0S-A0" from="A0S" to="A0" priority="1">
        <lane id="A0S-A0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,-115.00 8.75,-15.00"/>
        <lane id="A0S-A0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,-115.00 5.25,-15.00"/>
        <lane id="A0S-A0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,-115.00 1.75,-15.00"/>
    </edge>
    <edge id="A0W-A0" from="A0W" to="A0" priority="2">
        <lane id="A0W-A0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-8.75 -15.00,-8.75"/>
        <lane id="A0W-A0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-5.25 -15.00,-5.25"/>
        <lane id="A0W-A0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-115.00,-1.75 -15.00,-1.75"/>
    </edge>
    <edge id="B0-A0" from="B0" to="A0" priority="2">
        <lane id="B0-A0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="185.00,8.75 15.00,8.75"/>
        <lane id="B0-A0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="185.00,5.25 15.00,5.25"/>
        <lane id="B0-A0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="185.00,1.75 15.00,1.75"/>
    </edge>
    <edge id="B0-B0N" from="B0" to="B0N" priority="1">
        <lane id="B0-B0N_0" index="0" speed="13.89" length="100.00" width="3.50" shape="208.75,15.00 208.75,115.00"/>
        <lane id="B0-B0N_1" index="1" speed="13.89" length="100.00" width="3.50" shape="205.25,15.00 205.25,115.00"/>
        <lane id="B0-B0N_2" index="2" speed="13.89" length="100.00" width="3.50" shape="201.75,15.00 201.75,115.00"/>
    </edge>
    <edge id="B0-B0S" from="B0" to="B0S" priority="1">
        <lane id="B0-B0S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="191.25,-15.00 191.25,-115.00"/>
        <lane id="B0-B0S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="194.75,-15.00 194.75,-115.00"/>
        <lane id="B0-B0S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="198.25,-15.00 198.25,-115.00"/>
    </edge>
    <edge id="B0-C0" from="B0" to="C0" priority="2">
        <lane id="B0-C0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="215.00,-8.75 385.00,-8.75"/>
        <lane id="B0-C0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="215.00,-5.25 385.00,-5.25"/>
        <lane id="B0-C0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="215.00,-1.75 385.00,-1.75"/>
    </edge>
    <edge id="B0N-B0" from="B0N" to="B0" priority="1">
        <lane id="B0N-B0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="191.25,115.00 191.25,15.00"/>
        <lane id="B0N-B0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="194.75,115.00 194.75,15.00"/>
        <lane id="B0N-B0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="198.25,115.00 198.25,15.00"/>
    </edge>
    <edge id="B0S-B0" from="B0S" to="B0" priority="1">
        <lane id="B0S-B0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="208.75,-115.00 208.75,-15.00"/>
        <lane id="B0S-B0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="205.25,-115.00 205.25,-15.00"/>
        <lane id="B0S-B0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="201.75,-115.00 201.75,-15.00"/>
    </edge>
    <edge id="C0-B0" from="C0" to="B0" priority="2">
        <lane id="C0-B0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="385.00,8.75 215.00,8.75"/>
        <lane id="C0-B0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="385.00,5.25 215.00,5.25"/>
        <lane id="C0-B0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="385.00,1.75 215.00,1.75"/>
    </edge>
    <edge id="C0-C0E" from="C0" to="C0E" priority="2">
        <lane id="C0-C0E_0" index="0" speed="13.89" length="100.00" width="3.50" shape="415.00,-8.75 515.00,-8.75"/>
        <lane id="C0-C0E_1" index="1" speed="13.89" length="100.00" width="3.50" shape="415.00,-5.25 515.00,-5.25"/>
        <lane id="C0-C0E_2" index="2" speed="13.89" length="100.00" width="3.50" shape="415.00,-1.75 515.00,-1.75"/>
    </edge>
    <edge id="C0-C0N" from="C0" to="C0N" priority="1">
        <lane id="C0-C0N_0" index="0" speed="13.89" length="100.00" width="3.50" shape="408.75,15.00 408.75,115.00"/>
        <lane id="C0-C0N_1" index="1" speed="13.89" length="100.00" width="3.50" shape="405.25,15.00 405.25,115.00"/>
        <lane id="C0-C0N_2" index="2" speed="13.89" length="100.00" width="3.50" shape="401.75,15.00 401.75,115.00"/>
    </edge>
    <edge id="C0-C0S" from="C0" to="C0S" priority="1">
        <lane id="C0-C0S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="391.25,-15.00 391.25,-115.00"/>
        <lane id="C0-C0S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="394.75,-15.00 394.75,-115.00"/>
        <lane id="C0-C0S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="398.25,-15.00 398.25,-115.00"/>
    </edge>
    <edge id="C0E-C0" from="C0E" to="C0" priority="2">
        <lane id="C0E-C0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="515.00,8.75 415.00,8.75"/>
        <lane id="C0E-C0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="515.00,5.25 415.00,5.25"/>
        <lane id="C0E-C0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="515.00,1.75 415.00,1.75"/>
    </edge>
    <edge id="C0N-C0" from="C0N" to="C0" priority="1">
        <lane id="C0N-C0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="391.25,115.00 391.25,15.00"/>
        <lane id="C0N-C0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="394.75,115.00 394.75,15.00"/>
        <lane id="C0N-C0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="398.25,115.00 398.25,15.00"/>
    </edge>
    <edge id="C0S-C0" from="C0S" to="C0" priority="1">
        <lane id="C0S-C0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="408.75,-115.00 408.75,-15.00"/>
        <lane id="C0S-C0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="405.25,-115.00 405.25,-15.00"/>
        <lane id="C0S-C0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="401.75,-115.00 401.75,-15.00"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A0N-A0_0 A0N-A0_1 A0N-A0_2 B0-A0_0 B0-A0_1 B0-A0_2 A0S-A0_0 A0S-A0_1 A0S-A0_2 A0W-A0_0 A0W-A0_1 A0W-A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_12_0 :A0_6_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0 :A0_13_0" shape="-10.50,15.00 10.50,15.00 11.00,12.50 11.62,11.62 12.50,11.00 13.62,10.62 15.00,10.50 15.00,-10.50 12.50,-11.00 11.62,-11.62 11.00,-12.50 10.62,-13.62 10.50,-15.00 -10.50,-15.00 -11.00,-12.50 -11.62,-11.62 -12.50,-11.00 -13.62,-10.62 -15.00,-10.50 -15.00,10.50 -12.50,11.00 -11.62,11.62 -11.00,12.50 -10.62,13.62" radius="4.50">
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
    <junction id="A0N" type="dead_end" x="0.00" y="115.00" incLanes="A0-A0N_0 A0-A0N_1 A0-A0N_2" intLanes="" shape="0.00,115.00 10.50,115.00 0.00,115.00"/>
    <junction id="A0S" type="dead_end" x="0.00" y="-115.00" incLanes="A0-A0S_0 A0-A0S_1 A0-A0S_2" intLanes="" shape="0.00,-115.00 -10.50,-115.00 0.00,-115.00"/>
    <junction id="A0W" type="dead_end" x="-115.00" y="0.00" incLanes="A0-A0W_0 A0-A0W_1 A0-A0W_2" intLanes="" shape="-115.00,0.00 -115.00,10.50 -115.00,0.00"/>
    <junction id="B0" type="priority" x="200.00" y="0.00" incLanes="B0N-B0_0 B0N-B0_1 B0N-B0_2 C0-B0_0 C0-B0_1 C0-B0_2 B0S-B0_0 B0S-B0_1 B0S-B0_2 A0-B0_0 A0-B0_1 A0-B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_12_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_13_0" shape="189.50,15.00 210.50,15.00 211.00,12.50 211.62,11.62 212.50,11.00 213.62,10.62 215.00,10.50 215.00,-10.50 212.50,-11.00 211.62,-11.62 211.00,-12.50 210.62,-13.62 210.50,-15.00 189.50,-15.00 189.00,-12.50 188.38,-11.62 187.50,-11.00 186.38,-10.62 185.00,-10.50 185.00,10.50 187.50,11.00 188.38,11.62 189.00,12.50 189.38,13.62" radius="4.50">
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
    <junction id="B0N" type="dead_end" x="200.00" y="115.00" incLanes="B0-B0N_0 B0-B0N_1 B0-B0N_2" intLanes="" shape="200.00,115.00 210.50,115.00 200.00,115.00"/>
    <junction id="B0S" type="dead_end" x="200.00" y="-115.00" incLanes="B0-B0S_0 B0-B0S_1 B0-B0S_2" intLanes="" shape="200.00,-115.00 189.50,-115.00 200.00,-115.00"/>
    <junction id="C0" type="priority" x="400.00" y="0.00" incLanes="C0N-C0_0 C0N-C0_1 C0N-C0_2 C0E-C0_0 C0E-C0_1 C0E-C0_2 C0S-C0_0 C0S-C0_1 C0S-C0_2 B0-C0_0 B0-C0_1 B0-C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_12_0 :C0_6_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0 :C0_13_0" shape="389.50,15.00 410.50,15.00 411.00,12.50 411.62,11.62 412.50,11.00 413.62,10.62 415.00,10.50 415.00,-10.50 412.50,-11.00 411.62,-11.62 411.00,-12.50 410.62,-13.62 410.50,-15.00 389.50,-15.00 389.00,-12.50 388.38,-11.62 387.50,-11.00 386.38,-10.62 385.00,-10.50 385.00,10.50 387.50,11.00 388.38,11.62 389.00,12.50 389.38,13.62" radius="4.50">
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
    <junction id="C0E" type="dead_end" x="515.00" y="0.00" incLanes="C0-C0E_0 C0-C0E_1 C0-C0E_2" intLanes="" shape="515.00,0.00 515.00,-10.50 515.00,0.00"/>
    <junction id="C0N" type="dead_end" x="400.00" y="115.00" incLanes="C0-C0N_0 C0-C0N_1 C0-C0N_2" intLanes="" shape="400.00,115.00 410.50,115.00 400.00,115.00"/>
    <junction id="C0S" type="dead_end" x="400.00" y="-115.00" incLanes="C0-C0S_0 C0-C0S_1 C0-C0S_2" intLanes="" shape="400.00,-115.00 389.50,-115.00 400.00,-115.00"/>

    <junction id=":A0_12_0" type="internal" x="2.54" y="-2.38" incLanes=":A0_5_0 A0W-A0_1" intLanes=":A0_2_0 :A0_7_0 :A0_8_0 :A0_10_0"/>
    <junction id=":A0_13_0" type="internal" x="-2.54" y="2.38" incLanes=":A0_11_0 B0-A0_1" intLanes=":A0_1_0 :A0_2_0 :A0_4_0 :A0_8_0"/>
    <junction id=":B0_12_0" type="internal" x="202.54" y="-2.38" incLanes=":B0_5_0 A0-B0_1" intLanes=":B0_2_0 :B0_7_0 :B0_8_0 :B0_10_0"/>
    <junction id=":B0_13_0" type="internal" x="197.46" y="2.38" incLanes=":B0_11_0 C0-B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_4_0 :B0_8_0"/>
    <junction id=":C0_12_0" type="internal" x="402.54" y="-2.38" incLanes=":C0_5_0 B0-C0_1" intLanes=":C0_2_0 :C0_7_0 :C0_8_0 :C0_10_0"/>
    <junction id=":C0_13_0" type="internal" x="397.46" y="2.38" incLanes=":C0_11_0 C0E-C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_4_0 :C0_8_0"/>

    <connection from="A0-B0" to="B0-B0S" fromLane="0" toLane="0" via=":B0_9_0" dir="r" state="M"/>
    <connection from="A0-B0" to="B0-C0" fromLane="1" toLane="1" via=":B0_10_0" dir="s" state="M"/>
    <connection from="A0-B0" to="B0-B0N" fromLane="2" toLane="2" via=":B0_11_0" dir="l" state="m"/>
    <connection from="A0N-A0" to="A0-A0W" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="A0N-A0" to="A0-A0S" fromLane="1" toLane="1" via=":A0_1_0" dir="s" state="m"/>
    <connection from="A0N-A0" to="A0-B0" fromLane="2" toLane="2" via=":A0_2_0" dir="l" state="m"/>
    <connection from="A0S-A0" to="A0-B0" fromLane="0" toLane="0" via=":A0_6_0" dir="r" state="M"/>
    <connection from="A0S-A0" to="A0-A0N" fromLane="1" toLane="1" via=":A0_7_0" dir="s" state="m"/>
    <connection from="A0S-A0" to="A0-A0W" fromLane="2" toLane="2" via=":A0_8_0" dir="l" state="m"/>
    <connection from="A0W-A0" to="A0-A0S" fromLane="0" toLane="0" via=":A0_9_0" dir="r" state="M"/>
    <connection from="A0W-A0" to="A0-B0" fromLane="1" toLane="1" via=":A0_10_0" dir="s" state="M"/>
    <connection from="A0W-A0" to="A0-A0N" fromLane="2" toLane="2" via=":A0_11_0" dir="l" state="m"/>
    <connection from="B0-A0" to="A0-A0N" fromLane="0" toLane="0" via=":A0_3_0" dir="r" state="M"/>
    <connection from="B0-A0" to="A0-A0W" fromLane="1" toLane="1" via=":A0_4_0" dir="s" state="M"/>
    <connection from="B0-A0" to="A0-A0S" fromLane="2" toLane="2" via=":A0_5_0" dir="l" state="m"/>
    <connection from="B0-C0" to="C0-C0S" fromLane="0" toLane="0" via=":C0_9_0" dir="r" state="M"/>
    <connection from="B0-C0" to="C0-C0E" fromLane="1" toLane="1" via=":C0_10_0" dir="s" state="M"/>
    <connection from="B0-C0" to="C0-C0N" fromLane="2" toLane="2" via=":C0_11_0" dir="l" state="m"/>
    <connection from="B0N-B0" to="B0-A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B0N-B0" to="B0-B0S" fromLane="1" toLane="1" via=":B0_1_0" dir="s" state="m"/>
    <connection from="B0N-B0" to="B0-C0" fromLane="2" toLane="2" via=":B0_2_0" dir="l" state="m"/>
    <connection from="B0S-B0" to="B0-C0" fromLane="0" toLane="0" via=":B0_6_0" dir="r" state="M"/>
    <connection from="B0S-B0" to="B0-B0N" fromLane="1" toLane="1" via=":B0_7_0" dir="s" state="m"/>
    <connection from="B0S-B0" to="B0-A0" fromLane="2" toLane="2" via=":B0_8_0" dir="l" state="m"/>
    <connection from="C0-B0" to="B0-B0N" fromLane="0" toLane="0" via=":B0_3_0" dir="r" state="M"/>
    <connection from="C0-B0" to="B0-A0" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="C0-B0" to="B0-B0S" fromLane="2" toLane="2" via=":B0_5_0" dir="l" state="m"/>
    <connection from="C0E-C0" to="C0-C0N" fromLane="0" toLane="0" via=":C0_3_0" dir="r" state="M"/>
    <connection from="C0E-C0" to="C0-B0" fromLane="1" toLane="1" via=":C0_4_0" dir="s" state="M"/>
    <connection from="C0E-C0" to="C0-C0S" fromLane="2" toLane="2" via=":C0_5_0" dir="l" state="m"/>
    <connection from="C0N-C0" to="C0-B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C0N-C0" to="C0-C0S" fromLane="1" toLane="1" via=":C0_1_0" dir="s" state="m"/>
    <connection from="C0N-C0" to="C0-C0E" fromLane="2" toLane="2" via=":C0_2_0" dir="l" state="m"/>
    <connection from="C0S-C0" to="C0-C0E" fromLane="0" toLane="0" via=":C0_6_0" dir="r" state="M"/>
    <connection from="C0S-C0" to="C0-C0N" fromLane="1" toLane="1" via=":C0_7_0" dir="s" state="m"/>
    <connection from="C0S-C0" to="C0-B0" fromLane="2" toLane="2" via=":C0_8_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0-A0W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0-A0S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_2" to="A0-B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_3" to="A0-A0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0-A0W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0-A0S" fromLane="0" toLane="2" via=":A0_12_0" dir="l" state="m"/>
    <connection from=":A0_12" to="A0-A0S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_6" to="A0-B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0-A0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_8" to="A0-A0W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_9" to="A0-A0S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0-B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0-A0N" fromLane="0" toLane="2" via=":A0_13_0" dir="l" state="m"/>
    <connection from=":A0_13" to="A0-A0N" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_0" to="B0-A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0-B0S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_2" to="B0-C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_3" to="B0-B0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0-A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0-B0S" fromLane="0" toLane="2" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0-B0S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_6" to="B0-C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0-B0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0-A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_9" to="B0-B0S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0-C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0-B0N" fromLane="0" toLane="2" via=":B0_13_0" dir="l" state="m"/>
    <connection from=":B0_13" to="B0-B0N" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_0" to="C0-B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0-C0S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_2" to="C0-C0E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_3" to="C0-C0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0-B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0-C0S" fromLane="0" toLane="2" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0-C0S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_6" to="C0-C0E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0-C0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0-B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_9" to="C0-C0S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0-C0E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0-C0N" fromLane="0" toLane="2" via=":C0_13_0" dir="l" state="m"/>
    <connection from=":C0_13" to="C0-C0N" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
