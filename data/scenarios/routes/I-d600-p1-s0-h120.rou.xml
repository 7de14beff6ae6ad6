<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="N-R" edges="N_in W_out" />
  <route id="N-S" edges="N_in S_out" />
  <route id="N-L" edges="N_in E_out" />
  <route id="E-R" edges="E_in N_out" />
  <route id="E-S" edges="E_in W_out" />
  <route id="E-L" edges="E_in S_out" />
  <route id="S-R" edges="S_in E_out" />
  <route id="S-S" edges="S_in N_out" />
  <route id="S-L" edges="S_in W_out" />
  <route id="W-R" edges="W_in S_out" />
  <route id="W-S" edges="W_in E_out" />
  <route id="W-L" edges="W_in N_out" />
  <vehicle id="S-R.0" type="cav" route="S-R" depart="0.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-S.0" type="cav" route="N-S" depart="1.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-R.0" type="cav" route="W-R" depart="2.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-R.0" type="cav" route="E-R" depart="4.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-S.0" type="cav" route="S-S" depart="4.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-R.1" type="cav" route="W-R" depart="6.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="W-R.2" type="cav" route="W-R" depart="9.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="W-R.3" type="cav" route="W-R" depart="11.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-L.0" type="cav" route="E-L" depart="12.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-L.0" type="cav" route="N-L" depart="14.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-S.1" type="cav" route="S-S" depart="14.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="N-S.1" type="cav" route="N-S" depart="17.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-L.0" type="cav" route="W-L" depart="18.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-L.0" type="cav" route="S-L" depart="19.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-S.2" type="cav" route="S-S" depart="19.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="N-L.1" type="cav" route="N-L" depart="20.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-L.1" type="cav" route="E-L" depart="20.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-S.2" type="cav" route="N-S" depart="22.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-L.1" type="cav" route="W-L" depart="23.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-L.1" type="cav" route="S-L" depart="24.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-R.4" type="cav" route="W-R" depart="28.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-S.0" type="cav" route="E-S" depart="35.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-S.0" type="cav" route="W-S" depart="36.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="E-L.2" type="cav" route="E-L" depart="42.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-L.3" type="cav" route="E-L" depart="44.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-L.2" type="cav" route="S-L" depart="47.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-R.5" type="cav" route="W-R" depart="48.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-R.1" type="cav" route="E-R" depart="49.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-L.4" type="cav" route="E-L" depart="50.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-S.3" type="cav" route="S-S" depart="53.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="E-R.2" type="cav" route="E-R" depart="55.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="W-S.1" type="cav" route="W-S" depart="55.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="S-R.1" type="cav" route="S-R" depart="55.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-L.2" type="cav" route="N-L" depart="56.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-S.2" type="cav" route="W-S" depart="57.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-R.6" type="cav" route="W-R" depart="58.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-R.0" type="cav" route="N-R" depart="59.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-R.2" type="cav" route="S-R" depart="59.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-L.3" type="cav" route="S-L" depart="60.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-R.3" type="cav" route="S-R" depart="60.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-S.4" type="cav" route="S-S" depart="61.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="N-S.3" type="cav" route="N-S" depart="64.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-S.3" type="cav" route="W-S" depart="65.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="S-S.5" type="cav" route="S-S" depart="67.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="E-L.5" type="cav" route="E-L" depart="68.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-L.3" type="cav" route="N-L" depart="69.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-L.4" type="cav" route="N-L" depart="69.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-L.2" type="cav" route="W-L" depart="71.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-L.6" type="cav" route="E-L" depart="72.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-R.1" type="cav" route="N-R" depart="73.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-L.4" type="cav" route="S-L" depart="75.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-S.6" type="cav" route="S-S" depart="75.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="S-R.4" type="cav" route="S-R" depart="77.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-S.1" type="cav" route="E-S" depart="77.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-S.4" type="cav" route="W-S" depart="79.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="E-R.3" type="cav" route="E-R" depart="83.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-L.5" type="cav" route="N-L" depart="84.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-R.7" type="cav" route="W-R" depart="84.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-L.5" type="cav" route="S-L" depart="89.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-S.2" type="cav" route="E-S" depart="92.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="E-L.7" type="cav" route="E-L" depart="94.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="W-R.8" type="cav" route="W-R" depart="94.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-R.2" type="cav" route="N-R" depart="95.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-L.6" type="cav" route="N-L" depart="95.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-L.6" type="cav" route="S-L" depart="96.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="N-S.4" type="cav" route="N-S" depart="97.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="N-S.5" type="cav" route="N-S" depart="97.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="S-S.7" type="cav" route="S-S" depart="98.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="N-R.3" type="cav" route="N-R" depart="99.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="E-R.4" type="cav" route="E-R" depart="102.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-R.4" type="cav" route="N-R" depart="103.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="N-L.7" type="cav" route="N-L" depart="106.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-L.8" type="cav" route="E-L" depart="106.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="E-R.5" type="cav" route="E-R" depart="109.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="W-L.3" type="cav" route="W-L" depart="112.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="S-R.5" type="cav" route="S-R" depart="114.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="S-S.8" type="cav" route="S-S" depart="114.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="S-S.9" type="cav" route="S-S" depart="116.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="W-L.4" type="cav" route="W-L" depart="117.51" departLane="2" departPos="base" departSpeed="max" />
</routes>