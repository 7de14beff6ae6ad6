<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-115.00,-515.00,515.00,115.00" origBoundary="-115.00,-515.00,515.00,115.00" projParameter="!"/>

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
        <lane id=":A0_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="15.00,1.75 7.67,0.70 2.44,-2.44 -0.70,-7.67 -1.75,-15.00"/>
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
        <lane id=":A0_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-15.00,-1.75 -7.67,-0.70 -2.44,2.44 0.70,7.67 1.75,15.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-8.75,-185.00 -9.14,-187.73 -10.31,-189.69 -12.27,-190.86 -15.00,-191.25"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-5.25,-185.00 -5.25,-215.00"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-1.75,-185.00 -0.70,-192.33 2.44,-197.56 7.67,-200.70 15.00,-201.75"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="15.00,-191.25 12.27,-190.86 10.31,-189.69 9.14,-187.73 8.75,-185.00"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="15.00,-194.75 -15.00,-194.75"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="15.00,-198.25 7.67,-199.30 2.44,-202.44 -0.70,-207.67 -1.75,-215.00"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="8.75,-215.00 9.14,-212.27 10.31,-210.31 12.27,-209.14 15.00,-208.75"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="5.25,-215.00 5.25,-185.00"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="1.75,-215.00 0.70,-207.67 -2.44,-202.44 -7.67,-199.30 -15.00,-198.25"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-15.00,-208.75 -12.27,-209.14 -10.31,-210.31 -9.14,-212.27 -8.75,-215.00"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-15.00,-205.25 15.00,-205.25"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-15.00,-201.75 -7.67,-200.70 -2.44,-197.56 0.70,-192.33 1.75,-185.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-8.75,-385.00 -9.14,-387.73 -10.31,-389.69 -12.27,-390.86 -15.00,-391.25"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-5.25,-385.00 -5.25,-415.00"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-1.75,-385.00 -0.70,-392.33 2.44,-397.56 7.67,-400.70 15.00,-401.75"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="15.00,-391.25 12.27,-390.86 10.31,-389.69 9.14,-387.73 8.75,-385.00"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="15.00,-394.75 -15.00,-394.75"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="15.00,-398.25 7.67,-399.30 2.44,-402.44 -0.70,-407.67 -1.75,-415.00"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="8.75,-415.00 9.14,-412.27 10.31,-410.31 12.27,-409.14 15.00,-408.75"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="5.25,-415.00 5.25,-385.00"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="1.75,-415.00 0.70,-407.67 -2.44,-402.44 -7.67,-399.30 -15.00,-398.25"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="-15.00,-408.75 -12.27,-409.14 -10.31,-410.31 -9.14,-412.27 -8.75,-415.00"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="-15.00,-405.25 15.00,-405.25"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="-15.00,-401.75 -7.67,-400.70 -2.44,-397.56 0.70,-392.33 1.75,-385.00"/>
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
        <lane id=":B0_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="215.00,1.75 207.67,0.70 202.44,-2.44 199.30,-7.67 198.25,-15.00"/>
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
        <lane id=":B0_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="185.00,-1.75 192.33,-0.70 197.56,2.44 200.70,7.67 201.75,15.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="191.25,-185.00 190.86,-187.73 189.69,-189.69 187.73,-190.86 185.00,-191.25"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="194.75,-185.00 194.75,-215.00"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="198.25,-185.00 199.30,-192.33 202.44,-197.56 207.67,-200.70 215.00,-201.75"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="215.00,-191.25 212.27,-190.86 210.31,-189.69 209.14,-187.73 208.75,-185.00"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="215.00,-194.75 185.00,-194.75"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="215.00,-198.25 207.67,-199.30 202.44,-202.44 199.30,-207.67 198.25,-215.00"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="208.75,-215.00 209.14,-212.27 210.31,-210.31 212.27,-209.14 215.00,-208.75"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="205.25,-215.00 205.25,-185.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="201.75,-215.00 200.70,-207.67 197.56,-202.44 192.33,-199.30 185.00,-198.25"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="185.00,-208.75 187.73,-209.14 189.69,-210.31 190.86,-212.27 191.25,-215.00"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="185.00,-205.25 215.00,-205.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="185.00,-201.75 192.33,-200.70 197.56,-197.56 200.70,-192.33 201.75,-185.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="191.25,-385.00 190.86,-387.73 189.69,-389.69 187.73,-390.86 185.00,-391.25"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="194.75,-385.00 194.75,-415.00"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="198.25,-385.00 199.30,-392.33 202.44,-397.56 207.67,-400.70 215.00,-401.75"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="215.00,-391.25 212.27,-390.86 210.31,-389.69 209.14,-387.73 208.75,-385.00"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="215.00,-394.75 185.00,-394.75"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="215.00,-398.25 207.67,-399.30 202.44,-402.44 199.30,-407.67 198.25,-415.00"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="208.75,-415.00 209.14,-412.27 210.31,-410.31 212.27,-409.14 215.00,-408.75"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="205.25,-415.00 205.25,-385.00"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="201.75,-415.00 200.70,-407.67 197.56,-402.44 192.33,-399.30 185.00,-398.25"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="185.00,-408.75 187.73,-409.14 189.69,-410.31 190.86,-412.27 191.25,-415.00"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="185.00,-405.25 215.00,-405.25"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="185.00,-401.75 192.33,-400.70 197.56,-397.56 200.70,-392.33 201.75,-385.00"/>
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
        <lane id=":C0_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="415.00,1.75 407.67,0.70 402.44,-2.44 399.30,-7.67 398.25,-15.00"/>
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
        <lane id=":C0_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="385.00,-1.75 392.33,-0.70 397.56,2.44 400.70,7.67 401.75,15.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="391.25,-185.00 390.86,-187.73 389.69,-189.69 387.73,-190.86 385.00,-191.25"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="394.75,-185.00 394.75,-215.00"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="398.25,-185.00 399.30,-192.33 402.44,-197.56 407.67,-200.70 415.00,-201.75"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="415.00,-191.25 412.27,-190.86 410.31,-189.69 409.14,-187.73 408.75,-185.00"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="415.00,-194.75 385.00,-194.75"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="415.00,-198.25 407.67,-199.30 402.44,-202.44 399.30,-207.67 398.25,-215.00"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="408.75,-215.00 409.14,-212.27 410.31,-210.31 412.27,-209.14 415.00,-208.75"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="405.25,-215.00 405.25,-185.00"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="401.75,-215.00 400.70,-207.67 397.56,-202.44 392.33,-199.30 385.00,-198.25"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="385.00,-208.75 387.73,-209.14 389.69,-210.31 390.86,-212.27 391.25,-215.00"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="385.00,-205.25 415.00,-205.25"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="385.00,-201.75 392.33,-200.70 397.56,-197.56 400.70,-192.33 401.75,-185.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.87" length="10.08" width="3.50" shape="391.25,-385.00 390.86,-387.73 389.69,-389.69 387.73,-390.86 385.00,-391.25"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="30.00" width="3.50" shape="394.75,-385.00 394.75,-415.00"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="10.88" length="27.01" width="3.50" shape="398.25,-385.00 399.30,-392.33 402.44,-397.56 407.67,-400.70 415.00,-401.75"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.87" length="10.08" width="3.50" shape="415.00,-391.25 412.27,-390.86 410.31,-389.69 409.14,-387.73 408.75,-385.00"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="30.00" width="3.50" shape="415.00,-394.75 385.00,-394.75"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="10.88" length="27.01" width="3.50" shape="415.00,-398.25 407.67,-399.30 402.44,-402.44 399.30,-407.67 398.25,-415.00"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="6.87" length="10.08" width="3.50" shape="408.75,-415.00 409.14,-412.27 410.31,-410.31 412.27,-409.14 415.00,-408.75"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="30.00" width="3.50" shape="405.25,-415.00 405.25,-385.00"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="10.88" length="27.01" width="3.50" shape="401.75,-415.00 400.70,-407.67 397.56,-402.44 392.33,-399.30 385.00,-398.25"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.87" length="10.08" width="3.50" shape="385.00,-408.75 387.73,-409.14 389.69,-410.31 390.86,-412.27 391.25,-415.00"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="13.89" length="30.00" width="3.50" shape="385.00,-405.25 415.00,-405.25"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="10.88" length="27.01" width="3.50" shape="385.00,-401.75 392.33,-400.70 397.56,-397.56 400.70,-392.33 401.75,-385.00"/>
    </edge>

    <edge id="A0-A0N" from="A0" to="A0N" priority="1">
        <lane id="A0-A0N_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,15.00 8.75,115.00"/>
        <lane id="A0-A0N_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,15.00 5.25,115.00"/>
        <lane id="A0-A0N_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,15.00 1.75,115.00"/>
    </edge>
    <edge id="A0-A0W" from="A0" to="A0W" priority="2">
        <lane id="A0-A0W_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,8.75 -115.00,8.75"/>
        <lane id="A0-A0W_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,5.25 -115.00,5.25"/>
        <lane id="A0-A0W_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-15.00,1.75 -115.00,1.75"/>
    </edge>
    <edge id="A0-A1" from="A0" to="A1" priority="1">
        <lane id="A0-A1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="-8.75,-15.00 -8.75,-185.00"/>
        <lane id="A0-A1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="-5.25,-15.00 -5.25,-185.00"/>
        <lane id="A0-A1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="-1.75,-15.00 -1.75,-185.00"/>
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
    <edge id="A0W-A0" from="A0W" to="A0" priority="2">
        <lane id="A0W-A0_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-8.75 -15.00,-8.75"/>
        <lane id="A0W-A0_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-5.25 -15.00,-5.25"/>
        <lane id="A0W-A0_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-115.00,-1.75 -15.00,-1.75"/>
    </edge>
    <edge id="A1-A0" from="A1" to="A0" priority="1">
        <lane id="A1-A0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="8.75,-185.00 8.75,-15.00"/>
        <lane id="A1-A0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="5.25,-185.00 5.25,-15.00"/>
        <lane id="A1-A0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="1.75,-185.00 1.75,-15.00"/>
    </edge>
    <edge id="A1-A1W" from="A1" to="A1W" priority="2">
        <lane id="A1-A1W_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,-191.25 -115.00,-191.25"/>
        <lane id="A1-A1W_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,-194.75 -115.00,-194.75"/>
        <lane id="A1-A1W_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-15.00,-198.25 -115.00,-198.25"/>
    </edge>
    <edge id="A1-A2" from="A1" to="A2" priority="1">
        <lane id="A1-A2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="-8.75,-215.00 -8.75,-385.00"/>
        <lane id="A1-A2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="-5.25,-215.00 -5.25,-385.00"/>
        <lane id="A1-A2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="-1.75,-215.00 -1.75,-385.00"/>
    </edge>
    <edge id="A1-B1" from="A1" to="B1" priority="2">
        <lane id="A1-B1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="15.00,-208.75 185.00,-208.75"/>
        <lane id="A1-B1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="15.00,-205.25 185.00,-205.25"/>
        <lane id="A1-B1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="15.00,-201.75 185.00,-201.75"/>
    </edge>
    <edge id="A1W-A1" from="A1W" to="A1" priority="2">
        <lane id="A1W-A1_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-208.75 -15.00,-208.75"/>
        <lane id="A1W-A1_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-205.25 -15.00,-205.25"/>
        <lane id="A1W-A1_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-115.00,-201.75 -15.00,-201.75"/>
    </edge>
    <edge id="A2-A1" from="A2" to="A1" priority="1">
        <lane id="A2-A1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="8.75,-385.00 8.75,-215.00"/>
        <lane id="A2-A1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="5.25,-385.00 5.25,-215.00"/>
        <lane id="A2-A1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="1.75,-385.00 1.75,-215.00"/>
    </edge>
    <edge id="A2-A2S" from="A2" to="A2S" priority="1">
        <lane id="A2-A2S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-8.75,-415.00 -8.75,-515.00"/>
        <lane id="A2-A2S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-5.25,-415.00 -5.25,-515.00"/>
        <lane id="A2-A2S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-1.75,-415.00 -1.75,-515.00"/>
    </edge>
    <edge id="A2-A2W" from="A2" to="A2W" priority="2">
        <lane id="A2-A2W_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-15.00,-391.25 -115.00,-391.25"/>
        <lane id="A2-A2W_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-15.00,-394.75 -115.00,-394.75"/>
        <lane id="A2-A2W_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-15.00,-398.25 -115.00,-398.25"/>
    </edge>
    <edge id="A2-B2" from="A2" to="B2" priority="2">
        <lane id="A2-B2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="15.00,-408.75 185.00,-408.75"/>
        <lane id="A2-B2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="15.00,-405.25 185.00,-405.25"/>
        <lane id="A2-B2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="15.00,-401.75 185.00,-401.75"/>
    </edge>
    <edge id="A2S-A2" from="A2S" to="A2" priority="1">
        <lane id="A2S-A2_0" index="0" speed="13.89" length="100.00" width="3.50" shape="8.75,-515.00 8.75,-415.00"/>
        <lane id="A2S-A2_1" index="1" speed="13.89" length="100.00" width="3.50" shape="5.25,-515.00 5.25,-415.00"/>
        <lane id="A2S-A2_2" index="2" speed="13.89" length="100.00" width="3.50" shape="1.75,-515.00 1.75,-415.00"/>
    </edge>
    <edge id="A2W-A2" from="A2W" to="A2" priority="2">
        <lane id="A2W-A2_0" index="0" speed="13.89" length="100.00" width="3.50" shape="-115.00,-408.75 -15.00,-408.75"/>
        <lane id="A2W-A2_1" index="1" speed="13.89" length="100.00" width="3.50" shape="-115.00,-405.25 -15.00,-405.25"/>
        <lane id="A2W-A2_2" index="2" speed="13.89" length="100.00" width="3.50" shape="-115.00,-401.75 -15.00,-401.75"/>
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
    <edge id="B0-B1" from="B0" to="B1" priority="1">
        <lane id="B0-B1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="191.25,-15.00 191.25,-185.00"/>
        <lane id="B0-B1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="194.75,-15.00 194.75,-185.00"/>
        <lane id="B0-B1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="198.25,-15.00 198.25,-185.00"/>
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
    <edge id="B1-A1" from="B1" to="A1" priority="2">
        <lane id="B1-A1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="185.00,-191.25 15.00,-191.25"/>
        <lane id="B1-A1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="185.00,-194.75 15.00,-194.75"/>
        <lane id="B1-A1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="185.00,-198.25 15.00,-198.25"/>
    </edge>
    <edge id="B1-B0" from="B1" to="B0" priority="1">
        <lane id="B1-B0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="208.75,-185.00 208.75,-15.00"/>
        <lane id="B1-B0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="205.25,-185.00 205.25,-15.00"/>
        <lane id="B1-B0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="201.75,-185.00 201.75,-15.00"/>
    </edge>
    <edge id="B1-B2" from="B1" to="B2" priority="1">
        <lane id="B1-B2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="191.25,-215.00 191.25,-385.00"/>
        <lane id="B1-B2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="194.75,-215.00 194.75,-385.00"/>
        <lane id="B1-B2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="198.25,-215.00 198.25,-385.00"/>
    </edge>
    <edge id="B1-C1" from="B1" to="C1" priority="2">
        <lane id="B1-C1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="215.00,-208.75 385.00,-208.75"/>
        <lane id="B1-C1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="215.00,-205.25 385.00,-205.25"/>
        <lane id="B1-C1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="215.00,-201.75 385.00,-201.75"/>
    </edge>
    <edge id="B2-A2" from="B2" to="A2" priority="2">
        <lane id="B2-A2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="185.00,-391.25 15.00,-391.25"/>
        <lane id="B2-A2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="185.00,-394.75 15.00,-394.75"/>
        <lane id="B2-A2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="185.00,-398.25 15.00,-398.25"/>
    </edge>
    <edge id="B2-B1" from="B2" to="B1" priority="1">
        <lane id="B2-B1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="208.75,-385.00 208.75,-215.00"/>
        <lane id="B2-B1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="205.25,-385.00 205.25,-215.00"/>
        <lane id="B2-B1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="201.75,-385.00 201.75,-215.00"/>
    </edge>
    <edge id="B2-B2S" from="B2" to="B2S" priority="1">
        <lane id="B2-B2S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="191.25,-415.00 191.25,-515.00"/>
        <lane id="B2-B2S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="194.75,-415.00 194.75,-515.00"/>
        <lane id="B2-B2S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="198.25,-415.00 198.25,-515.00"/>
    </edge>
    <edge id="B2-C2" from="B2" to="C2" priority="2">
        <lane id="B2-C2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="215.00,-408.75 385.00,-408.75"/>
        <lane id="B2-C2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="215.00,-405.25 385.00,-405.25"/>
        <lane id="B2-C2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="215.00,-401.75 385.00,-401.75"/>
    </edge>
    <edge id="B2S-B2" from="B2S" to="B2" priority="1">
        <lane id="B2S-B2_0" index="0" speed="13.89" length="100.00" width="3.50" shape="208.75,-515.00 208.75,-415.00"/>
        <lane id="B2S-B2_1" index="1" speed="13.89" length="100.00" width="3.50" shape="205.25,-515.00 205.25,-415.00"/>
        <lane id="B2S-B2_2" index="2" speed="13.89" length="100.00" width="3.50" shape="201.75,-515.00 201.75,-415.00"/>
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
    <edge id="C0-C1" from="C0" to="C1" priority="1">
        <lane id="C0-C1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="391.25,-15.00 391.25,-185.00"/>
        <lane id="C0-C1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="394.75,-15.00 394.75,-185.00"/>
        <lane id="C0-C1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="398.25,-15.00 398.25,-185.00"/>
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
    <edge id="C1-B1" from="C1" to="B1" priority="2">
        <lane id="C1-B1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="385.00,-191.25 215.00,-191.25"/>
        <lane id="C1-B1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="385.00,-194.75 215.00,-194.75"/>
        <lane id="C1-B1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="385.00,-198.25 215.00,-198.25"/>
    </edge>
    <edge id="C1-C0" from="C1" to="C0" priority="1">
        <lane id="C1-C0_0" index="0" speed="13.89" length="170.00" width="3.50" shape="408.75,-185.00 408.75,-15.00"/>
        <lane id="C1-C0_1" index="1" speed="13.89" length="170.00" width="3.50" shape="405.25,-185.00 405.25,-15.00"/>
        <lane id="C1-C0_2" index="2" speed="13.89" length="170.00" width="3.50" shape="401.75,-185.00 401.75,-15.00"/>
    </edge>
    <edge id="C1-C1E" from="C1" to="C1E" priority="2">
        <lane id="C1-C1E_0" index="0" speed="13.89" length="100.00" width="3.50" shape="415.00,-208.75 515.00,-208.75"/>
        <lane id="C1-C1E_1" index="1" speed="13.89" length="100.00" width="3.50" shape="415.00,-205.25 515.00,-205.25"/>
        <lane id="C1-C1E_2" index="2" speed="13.89" length="100.00" width="3.50" shape="415.00,-201.75 515.00,-201.75"/>
    </edge>
    <edge id="C1-C2" from="C1" to="C2" priority="1">
        <lane id="C1-C2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="391.25,-215.00 391.25,-385.00"/>
        <lane id="C1-C2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="394.75,-215.00 394.75,-385.00"/>
        <lane id="C1-C2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="398.25,-215.00 398.25,-385.00"/>
    </edge>
    <edge id="C1E-C1" from="C1E" to="C1" priority="2">
        <lane id="C1E-C1_0" index="0" speed="13.89" length="100.00" width="3.50" shape="515.00,-191.25 415.00,-191.25"/>
        <lane id="C1E-C1_1" index="1" speed="13.89" length="100.00" width="3.50" shape="515.00,-194.75 415.00,-194.75"/>
        <lane id="C1E-C1_2" index="2" speed="13.89" length="100.00" width="3.50" shape="515.00,-198.25 415.00,-198.25"/>
    </edge>
    <edge id="C2-B2" from="C2" to="B2" priority="2">
        <lane id="C2-B2_0" index="0" speed="13.89" length="170.00" width="3.50" shape="385.00,-391.25 215.00,-391.25"/>
        <lane id="C2-B2_1" index="1" speed="13.89" length="170.00" width="3.50" shape="385.00,-394.75 215.00,-394.75"/>
        <lane id="C2-B2_2" index="2" speed="13.89" length="170.00" width="3.50" shape="385.00,-398.25 215.00,-398.25"/>
    </edge>
    <edge id="C2-C1" from="C2" to="C1" priority="1">
        <lane id="C2-C1_0" index="0" speed="13.89" length="170.00" width="3.50" shape="408.75,-385.00 408.75,-215.00"/>
        <lane id="C2-C1_1" index="1" speed="13.89" length="170.00" width="3.50" shape="405.25,-385.00 405.25,-215.00"/>
        <lane id="C2-C1_2" index="2" speed="13.89" length="170.00" width="3.50" shape="401.75,-385.00 401.75,-215.00"/>
    </edge>
    <edge id="C2-C2E" from="C2" to="C2E" priority="2">
        <lane id="C2-C2E_0" index="0" speed="13.89" length="100.00" width="3.50" shape="415.00,-408.75 515.00,-408.75"/>
        <lane id="C2-C2E_1" index="1" speed="13.89" length="100.00" width="3.50" shape="415.00,-405.25 515.00,-405.25"/>
        <lane id="C2-C2E_2" index="2" speed="13.89" length="100.00" width="3.50" shape="415.00,-401.75 515.00,-401.75"/>
    </edge>
    <edge id="C2-C2S" from="C2" to="C2S" priority="1">
        <lane id="C2-C2S_0" index="0" speed="13.89" length="100.00" width="3.50" shape="391.25,-415.00 391.25,-515.00"/>
        <lane id="C2-C2S_1" index="1" speed="13.89" length="100.00" width="3.50" shape="394.75,-415.00 394.75,-515.00"/>
        <lane id="C2-C2S_2" index="2" speed="13.89" length="100.00" width="3.50" shape="398.25,-415.00 398.25,-515.00"/>
    </edge>
    <edge id="C2E-C2" from="C2E" to="C2" priority="2">
        <lane id="C2E-C2_0" index="0" speed="13.89" length="100.00" width="3.50" shape="515.00,-391.25 415.00,-391.25"/>
        <lane id="C2E-C2_1" index="1" speed="13.89" length="100.00" width="3.50" shape="515.00,-394.75 415.00,-394.75"/>
        <lane id="C2E-C2_2" index="2" speed="13.89" length="100.00" width="3.50" shape="515.00,-398.25 415.00,-398.25"/>
    </edge>
    <edge id="C2S-C2" from="C2S" to="C2" priority="1">
        <lane id="C2S-C2_0" index="0" speed="13.89" length="100.00" width="3.50" shape="408.75,-515.00 408.75,-415.00"/>
        <lane id="C2S-C2_1" index="1" speed="13.89" length="100.00" width="3.50" shape="405.25,-515.00 405.25,-415.00"/>
        <lane id="C2S-C2_2" index="2" speed="13.89" length="100.00" width="3.50" shape="401.75,-515.00 401.75,-415.00"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="14.40">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="14.40">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="14.40">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="28.80">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="28.80">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="28.80">
        <phase duration="30" state="GGGrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrr"/>
        <phase duration="30" state="rrrGGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="30" state="rrrrrrGGGrrr"/>
        <phase duration="3"  state="rrrrrryyyrrr"/>
        <phase duration="30" state="rrrrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrrrryyy"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A0N-A0_0 A0N-A0_1 A0N-A0_2 B0-A0_0 B0-A0_1 B0-A0_2 A1-A0_0 A1-A0_1 A1-A0_2 A0W-A0_0 A0W-A0_1 A0W-A0_2" intLanes=":A0_0_0 :A0_1_0 :A0_2_0 :A0_3_0 :A0_4_0 :A0_5_0 :A0_6_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0 :A0_11_0" shape="-10.50,15.00 10.50,15.00 11.00,12.50 11.62,11.62 12.50,11.00 13.62,10.62 15.00,10.50 15.00,-10.50 12.50,-11.00 11.62,-11.62 11.00,-12.50 10.62,-13.62 10.50,-15.00 -10.50,-15.00 -11.00,-12.50 -11.62,-11.62 -12.50,-11.00 -13.62,-10.62 -15.00,-10.50 -15.00,10.50 -12.50,11.00 -11.62,11.62 -11.00,12.50 -10.62,13.62" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="A0N" type="dead_end" x="0.00" y="115.00" incLanes="A0-A0N_0 A0-A0N_1 A0-A0N_2" intLanes="" shape="0.00,115.00 10.50,115.00 0.00,115.00"/>
    <junction id="A0W" type="dead_end" x="-115.00" y="0.00" incLanes="A0-A0W_0 A0-A0W_1 A0-A0W_2" intLanes="" shape="-115.00,0.00 -115.00,10.50 -115.00,0.00"/>
    <junction id="A1" type="traffic_light" x="0.00" y="-200.00" incLanes="A0-A1_0 A0-A1_1 A0-A1_2 B1-A1_0 B1-A1_1 B1-A1_2 A2-A1_0 A2-A1_1 A2-A1_2 A1W-A1_0 A1W-A1_1 A1W-A1_2" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0" shape="-10.50,-185.00 10.50,-185.00 11.00,-187.50 11.62,-188.38 12.50,-189.00 13.62,-189.38 15.00,-189.50 15.00,-210.50 12.50,-211.00 11.62,-211.62 11.00,-212.50 10.62,-213.62 10.50,-215.00 -10.50,-215.00 -11.00,-212.50 -11.62,-211.62 -12.50,-211.00 -13.62,-210.62 -15.00,-210.50 -15.00,-189.50 -12.50,-189.00 -11.62,-188.38 -11.00,-187.50 -10.62,-186.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="A1W" type="dead_end" x="-115.00" y="-200.00" incLanes="A1-A1W_0 A1-A1W_1 A1-A1W_2" intLanes="" shape="-115.00,-200.00 -115.00,-189.50 -115.00,-200.00"/>
    <junction id="A2" type="traffic_light" x="0.00" y="-400.00" incLanes="A1-A2_0 A1-A2_1 A1-A2_2 B2-A2_0 B2-A2_1 B2-A2_2 A2S-A2_0 A2S-A2_1 A2S-A2_2 A2W-A2_0 A2W-A2_1 A2W-A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_2_0 :A2_3_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0" shape="-10.50,-385.00 10.50,-385.00 11.00,-387.50 11.62,-388.38 12.50,-389.00 13.62,-389.38 15.00,-389.50 15.00,-410.50 12.50,-411.00 11.62,-411.62 11.00,-412.50 10.62,-413.62 10.50,-415.00 -10.50,-415.00 -11.00,-412.50 -11.62,-411.62 -12.50,-411.00 -13.62,-410.62 -15.00,-410.50 -15.00,-389.50 -12.50,-389.00 -11.62,-388.38 -11.00,-387.50 -10.62,-386.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="A2S" type="dead_end" x="0.00" y="-515.00" incLanes="A2-A2S_0 A2-A2S_1 A2-A2S_2" intLanes="" shape="0.00,-515.00 -10.50,-515.00 0.00,-515.00"/>
    <junction id="A2W" type="dead_end" x="-115.00" y="-400.00" incLanes="A2-A2W_0 A2-A2W_1 A2-A2W_2" intLanes="" shape="-115.00,-400.00 -115.00,-389.50 -115.00,-400.00"/>
    <junction id="B0" type="traffic_light" x="200.00" y="0.00" incLanes="B0N-B0_0 B0N-B0_1 B0N-B0_2 C0-B0_0 C0-B0_1 C0-B0_2 B1-B0_0 B1-B0_1 B1-B0_2 A0-B0_0 A0-B0_1 A0-B0_2" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0" shape="189.50,15.00 210.50,15.00 211.00,12.50 211.62,11.62 212.50,11.00 213.62,10.62 215.00,10.50 215.00,-10.50 212.50,-11.00 211.62,-11.62 211.00,-12.50 210.62,-13.62 210.50,-15.00 189.50,-15.00 189.00,-12.50 188.38,-11.62 187.50,-11.00 186.38,-10.62 185.00,-10.50 185.00,10.50 187.50,11.00 188.38,11.62 189.00,12.50 189.38,13.62" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="B0N" type="dead_end" x="200.00" y="115.00" incLanes="B0-B0N_0 B0-B0N_1 B0-B0N_2" intLanes="" shape="200.00,115.00 210.50,115.00 200.00,115.00"/>
    <junction id="B1" type="traffic_light" x="200.00" y="-200.00" incLanes="B0-B1_0 B0-B1_1 B0-B1_2 C1-B1_0 C1-B1_1 C1-B1_2 B2-B1_0 B2-B1_1 B2-B1_2 A1-B1_0 A1-B1_1 A1-B1_2" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="189.50,-185.00 210.50,-185.00 211.00,-187.50 211.62,-188.38 212.50,-189.00 213.62,-189.38 215.00,-189.50 215.00,-210.50 212.50,-211.00 211.62,-211.62 211.00,-212.50 210.62,-213.62 210.50,-215.00 189.50,-215.00 189.00,-212.50 188.38,-211.62 187.50,-211.00 186.38,-210.62 185.00,-210.50 185.00,-189.50 187.50,-189.00 188.38,-188.38 189.00,-187.50 189.38,-186.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="200.00" y="-400.00" incLanes="B1-B2_0 B1-B2_1 B1-B2_2 C2-B2_0 C2-B2_1 C2-B2_2 B2S-B2_0 B2S-B2_1 B2S-B2_2 A2-B2_0 A2-B2_1 A2-B2_2" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="189.50,-385.00 210.50,-385.00 211.00,-387.50 211.62,-388.38 212.50,-389.00 213.62,-389.38 215.00,-389.50 215.00,-410.50 212.50,-411.00 211.62,-411.62 211.00,-412.50 210.62,-413.62 210.50,-415.00 189.50,-415.00 189.00,-412.50 188.38,-411.62 187.50,-411.00 186.38,-410.62 185.00,-410.50 185.00,-389.50 187.50,-389.00 188.38,-388.38 189.00,-387.50 189.38,-386.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="B2S" type="dead_end" x="200.00" y="-515.00" incLanes="B2-B2S_0 B2-B2S_1 B2-B2S_2" intLanes="" shape="200.00,-515.00 189.50,-515.00 200.00,-515.00"/>
    <junction id="C0" type="traffic_light" x="400.00" y="0.00" incLanes="C0N-C0_0 C0N-C0_1 C0N-C0_2 C0E-C0_0 C0E-C0_1 C0E-C0_2 C1-C0_0 C1-C0_1 C1-C0_2 B0-C0_0 B0-C0_1 B0-C0_2" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_6_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0 :C0_11_0" shape="389.50,15.00 410.50,15.00 411.00,12.50 411.62,11.62 412.50,11.00 413.62,10.62 415.00,10.50 415.00,-10.50 412.50,-11.00 411.62,-11.62 411.00,-12.50 410.62,-13.62 410.50,-15.00 389.50,-15.00 389.00,-12.50 388.38,-11.62 387.50,-11.00 386.38,-10.62 385.00,-10.50 385.00,10.50 387.50,11.00 388.38,11.62 389.00,12.50 389.38,13.62" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="C0E" type="dead_end" x="515.00" y="0.00" incLanes="C0-C0E_0 C0-C0E_1 C0-C0E_2" intLanes="" shape="515.00,0.00 515.00,-10.50 515.00,0.00"/>
    <junction id="C0N" type="dead_end" x="400.00" y="115.00" incLanes="C0-C0N_0 C0-C0N_1 C0-C0N_2" intLanes="" shape="400.00,115.00 410.50,115.00 400.00,115.00"/>
    <junction id="C1" type="traffic_light" x="400.00" y="-200.00" incLanes="C0-C1_0 C0-C1_1 C0-C1_2 C1E-C1_0 C1E-C1_1 C1E-C1_2 C2-C1_0 C2-C1_1 C2-C1_2 B1-C1_0 B1-C1_1 B1-C1_2" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="389.50,-185.00 410.50,-185.00 411.00,-187.50 411.62,-188.38 412.50,-189.00 413.62,-189.38 415.00,-189.50 415.00,-210.50 412.50,-211.00 411.62,-211.62 411.00,-212.50 410.62,-213.62 410.50,-215.00 389.50,-215.00 389.00,-212.50 388.38,-211.62 387.50,-211.00 386.38,-210.62 385.00,-210.50 385.00,-189.50 387.50,-189.00 388.38,-188.38 389.00,-187.50 389.38,-186.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="C1E" type="dead_end" x="515.00" y="-200.00" incLanes="C1-C1E_0 C1-C1E_1 C1-C1E_2" intLanes="" shape="515.00,-200.00 515.00,-210.50 515.00,-200.00"/>
    <junction id="C2" type="traffic_light" x="400.00" y="-400.00" incLanes="C1-C2_0 C1-C2_1 C1-C2_2 C2E-C2_0 C2E-C2_1 C2E-C2_2 C2S-C2_0 C2S-C2_1 C2S-C2_2 B2-C2_0 B2-C2_1 B2-C2_2" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0" shape="389.50,-385.00 410.50,-385.00 411.00,-387.50 411.62,-388.38 412.50,-389.00 413.62,-389.38 415.00,-389.50 415.00,-410.50 412.50,-411.00 411.62,-411.62 411.00,-412.50 410.62,-413.62 410.50,-415.00 389.50,-415.00 389.00,-412.50 388.38,-411.62 387.50,-411.00 386.38,-410.62 385.00,-410.50 385.00,-389.50 387.50,-389.00 388.38,-388.38 389.00,-387.50 389.38,-386.38" radius="4.50">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="110000010000" foes="110100010000" cont="0"/>
        <request index="2"  response="100010110000" foes="100010110000" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100010000110" cont="0"/>
        <request index="5"  response="010000000000" foes="010110000100" cont="0"/>
        <request index="6"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="7"  response="010000110000" foes="010000110100" cont="0"/>
        <request index="8"  response="110000100010" foes="110000100010" cont="0"/>
        <request index="9"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="10" response="000000000000" foes="000110100010" cont="0"/>
        <request index="11" response="000000010000" foes="000100010110" cont="0"/>
    </junction>
    <junction id="C2E" type="dead_end" x="515.00" y="-400.00" incLanes="C2-C2E_0 C2-C2E_1 C2-C2E_2" intLanes="" shape="515.00,-400.00 515.00,-410.50 515.00,-400.00"/>
    <junction id="C2S" type="dead_end" x="400.00" y="-515.00" incLanes="C2-C2S_0 C2-C2S_1 C2-C2S_2" intLanes="" shape="400.00,-515.00 389.50,-515.00 400.00,-515.00"/>

    <connection from="A0-A1" to="A1-A1W" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A0-A1" to="A1-A2" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="A0-A1" to="A1-B1" fromLane="2" toLane="2" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A0-B0" to="B0-B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="O"/>
    <connection from="A0-B0" to="B0-C0" fromLane="1" toLane="1" via=":B0_10_0" tl="B0" linkIndex="10" dir="s" state="O"/>
    <connection from="A0-B0" to="B0-B0N" fromLane="2" toLane="2" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="A0N-A0" to="A0-A0W" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A0N-A0" to="A0-A1" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="o"/>
    <connection from="A0N-A0" to="A0-B0" fromLane="2" toLane="2" via=":A0_2_0" tl="A0" linkIndex="2" dir="l" state="o"/>
    <connection from="A0W-A0" to="A0-A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="O"/>
    <connection from="A0W-A0" to="A0-B0" fromLane="1" toLane="1" via=":A0_10_0" tl="A0" linkIndex="10" dir="s" state="O"/>
    <connection from="A0W-A0" to="A0-A0N" fromLane="2" toLane="2" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="A1-A0" to="A0-B0" fromLane="0" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="r" state="O"/>
    <connection from="A1-A0" to="A0-A0N" fromLane="1" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="s" state="o"/>
    <connection from="A1-A0" to="A0-A0W" fromLane="2" toLane="2" via=":A0_8_0" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1-A2" to="A2-A2W" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A1-A2" to="A2-A2S" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A1-A2" to="A2-B2" fromLane="2" toLane="2" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A1-B1" to="B1-B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1-B1" to="B1-C1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1-B1" to="B1-B0" fromLane="2" toLane="2" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A1W-A1" to="A1-A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="O"/>
    <connection from="A1W-A1" to="A1-B1" fromLane="1" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A1W-A1" to="A1-A0" fromLane="2" toLane="2" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2-A1" to="A1-B1" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="O"/>
    <connection from="A2-A1" to="A1-A0" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="A2-A1" to="A1-A1W" fromLane="2" toLane="2" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A2-B2" to="B2-B2S" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="O"/>
    <connection from="A2-B2" to="B2-C2" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="A2-B2" to="B2-B1" fromLane="2" toLane="2" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A2S-A2" to="A2-B2" fromLane="0" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="r" state="O"/>
    <connection from="A2S-A2" to="A2-A1" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="s" state="o"/>
    <connection from="A2S-A2" to="A2-A2W" fromLane="2" toLane="2" via=":A2_8_0" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="A2W-A2" to="A2-A2S" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="r" state="O"/>
    <connection from="A2W-A2" to="A2-B2" fromLane="1" toLane="1" via=":A2_10_0" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A2W-A2" to="A2-A1" fromLane="2" toLane="2" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="B0-A0" to="A0-A0N" fromLane="0" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0-A0" to="A0-A0W" fromLane="1" toLane="1" via=":A0_4_0" tl="A0" linkIndex="4" dir="s" state="O"/>
    <connection from="B0-A0" to="A0-A1" fromLane="2" toLane="2" via=":A0_5_0" tl="A0" linkIndex="5" dir="l" state="o"/>
    <connection from="B0-B1" to="B1-A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B0-B1" to="B1-B2" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B0-B1" to="B1-C1" fromLane="2" toLane="2" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B0-C0" to="C0-C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="O"/>
    <connection from="B0-C0" to="C0-C0E" fromLane="1" toLane="1" via=":C0_10_0" tl="C0" linkIndex="10" dir="s" state="O"/>
    <connection from="B0-C0" to="C0-C0N" fromLane="2" toLane="2" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="B0N-B0" to="B0-A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B0N-B0" to="B0-B1" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="o"/>
    <connection from="B0N-B0" to="B0-C0" fromLane="2" toLane="2" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1-A1" to="A1-A0" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="O"/>
    <connection from="B1-A1" to="A1-A1W" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="O"/>
    <connection from="B1-A1" to="A1-A2" fromLane="2" toLane="2" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1-B0" to="B0-C0" fromLane="0" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="r" state="O"/>
    <connection from="B1-B0" to="B0-B0N" fromLane="1" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="s" state="o"/>
    <connection from="B1-B0" to="B0-A0" fromLane="2" toLane="2" via=":B0_8_0" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1-B2" to="B2-A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B1-B2" to="B2-B2S" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B1-B2" to="B2-C2" fromLane="2" toLane="2" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B1-C1" to="C1-C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="O"/>
    <connection from="B1-C1" to="C1-C1E" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="B1-C1" to="C1-C0" fromLane="2" toLane="2" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2-A2" to="A2-A1" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="O"/>
    <connection from="B2-A2" to="A2-A2W" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="O"/>
    <connection from="B2-A2" to="A2-A2S" fromLane="2" toLane="2" via=":A2_5_0" tl="A2" linkIndex="5" dir="l" state="o"/>
    <connection from="B2-B1" to="B1-C1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B2-B1" to="B1-B0" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B2-B1" to="B1-A1" fromLane="2" toLane="2" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2-C2" to="C2-C2S" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="O"/>
    <connection from="B2-C2" to="C2-C2E" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="B2-C2" to="C2-C1" fromLane="2" toLane="2" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B2S-B2" to="B2-C2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="O"/>
    <connection from="B2S-B2" to="B2-B1" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="B2S-B2" to="B2-A2" fromLane="2" toLane="2" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="C0-B0" to="B0-B0N" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0-B0" to="B0-A0" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0-B0" to="B0-B1" fromLane="2" toLane="2" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0-C1" to="C1-B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C0-C1" to="C1-C2" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C0-C1" to="C1-C1E" fromLane="2" toLane="2" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C0E-C0" to="C0-C0N" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="r" state="O"/>
    <connection from="C0E-C0" to="C0-B0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0E-C0" to="C0-C1" fromLane="2" toLane="2" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="C0N-C0" to="C0-B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C0N-C0" to="C0-C1" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="o"/>
    <connection from="C0N-C0" to="C0-C0E" fromLane="2" toLane="2" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1-B1" to="B1-B0" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="O"/>
    <connection from="C1-B1" to="B1-A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="O"/>
    <connection from="C1-B1" to="B1-B2" fromLane="2" toLane="2" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1-C0" to="C0-C0E" fromLane="0" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="r" state="O"/>
    <connection from="C1-C0" to="C0-C0N" fromLane="1" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="s" state="o"/>
    <connection from="C1-C0" to="C0-B0" fromLane="2" toLane="2" via=":C0_8_0" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1-C2" to="C2-B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C1-C2" to="C2-C2S" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C1-C2" to="C2-C2E" fromLane="2" toLane="2" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C1E-C1" to="C1-C0" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="O"/>
    <connection from="C1E-C1" to="C1-B1" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="O"/>
    <connection from="C1E-C1" to="C1-C2" fromLane="2" toLane="2" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="C2-B2" to="B2-B1" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="O"/>
    <connection from="C2-B2" to="B2-A2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="O"/>
    <connection from="C2-B2" to="B2-B2S" fromLane="2" toLane="2" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2-C1" to="C1-C1E" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="O"/>
    <connection from="C2-C1" to="C1-C0" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="C2-C1" to="C1-B1" fromLane="2" toLane="2" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C2E-C2" to="C2-C1" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="O"/>
    <connection from="C2E-C2" to="C2-B2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="O"/>
    <connection from="C2E-C2" to="C2-C2S" fromLane="2" toLane="2" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2S-C2" to="C2-C2E" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="O"/>
    <connection from="C2S-C2" to="C2-C1" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="C2S-C2" to="C2-B2" fromLane="2" toLane="2" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>

    <connection from=":A0_0" to="A0-A0W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0-A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_2" to="A0-B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_3" to="A0-A0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_4" to="A0-A0W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0-A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_6" to="A0-B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0-A0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_8" to="A0-A0W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_9" to="A0-A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_10" to="A0-B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0-A0N" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_0" to="A1-A1W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1-A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1-B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_3" to="A1-A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1-A1W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1-A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_6" to="A1-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1-A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1-A1W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_9" to="A1-A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_10" to="A1-B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1-A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_0" to="A2-A2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2-A2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2-B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_3" to="A2-A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2-A2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2-A2S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_6" to="A2-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2-A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_8" to="A2-A2W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_9" to="A2-A2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_10" to="A2-B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2-A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_0" to="B0-A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0-B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_2" to="B0-C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_3" to="B0-B0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0-A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0-B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_6" to="B0-C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0-B0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_8" to="B0-A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_9" to="B0-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_10" to="B0-C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0-B0N" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1-A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1-B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1-C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_3" to="B1-B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1-A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1-B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_6" to="B1-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1-B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1-A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_9" to="B1-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1-C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1-B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2-A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2-B2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2-C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_3" to="B2-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2-A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2-B2S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_6" to="B2-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2-B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2-A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_9" to="B2-B2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2-C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2-B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_0" to="C0-B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0-C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_2" to="C0-C0E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_3" to="C0-C0N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0-B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0-C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_6" to="C0-C0E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0-C0N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_8" to="C0-B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_9" to="C0-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_10" to="C0-C0E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0-C0N" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1-B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1-C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1-C1E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_3" to="C1-C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1-B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1-C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_6" to="C1-C1E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1-C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1-B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_9" to="C1-C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1-C1E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1-C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_0" to="C2-B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2-C2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2-C2E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_3" to="C2-C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2-B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2-C2S" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_6" to="C2-C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2-C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2-B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_9" to="C2-C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2-C2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2-C1" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
