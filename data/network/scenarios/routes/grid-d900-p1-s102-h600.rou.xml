<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRRS" edges="A0N-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0N-A0:LRSLS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:LRSRL" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0N-A0:LRSRRL" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="A0N-A0:LRSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0N-A0:LSRRLS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSRSL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:LSRSRRLS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A0N-A0:LSRSS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:SLRRL" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0N-A0:SLRRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:SLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:SLSLR" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A0N-A0:SLSLS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SLSRL" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:SLSRRSL" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="A0N-A0:SLSRS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SLSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLRLLSS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:RLRS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:RLSLS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:RLSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLLSRL" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:RSLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLLR" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A0W-A0:SRLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSLLSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:SRSRL" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0W-A0:SRSRRL" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRSL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRRLRS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:LRRSRS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:LRRSS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:LRSL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:LRSRRLLS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:LRSRSRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:LRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLLSRS" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:RLSLLRS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:RLSLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:RLSR" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLR" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRRSL" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SLRRSRSL" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:SRRS" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SRS" edges="A1W-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:SSLLSS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SSLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A1W-A1:SSLS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SSRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SSRRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A1W-A1:SSRRSS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SSRS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:SSS" edges="A1W-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:L" edges="A2S-A2 A2-A2W" />
  <route id="A2S-A2:RLLS" edges="A2S-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2S-A2:RLRS" edges="A2S-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSLLSS" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A2S-A2:RSLR" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2S-A2:SRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSLS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:SRSRRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SRSRS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRRLS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SSRSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:LRLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:LRSLS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:LRSRS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSRL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A2W-A2:LSRRSLLSS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLRRSS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRRL" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A2W-A2:SLSRRSL" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSLSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRL" edges="B0N-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="B0N-B0:LRSL" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:LRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLLSLR" edges="B0N-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="B0N-B0:RLR" edges="B0N-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="B0N-B0:RLSLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLRRL" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="B0N-B0:SLRRSRSS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SLRRSS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SLRS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRL" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLLSS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRRSS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRRLLS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:LRSRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:LRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLSS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:RLR" edges="B2S-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B2S-B2:RLSR" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="B2S-B2:RLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLR" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRRSL" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SLRRSS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="B2S-B2:SSLLSR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SSLLSS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SSLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SSRRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="B2S-B2:SSRRSL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B2S-B2:SSRRSS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRSLS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:LRSRS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSRRSS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LSRSL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0E-C0:LSRSS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRLS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SLRRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:SLSLLR" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="C0E-C0:SLSLR" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C0E-C0:SLSLS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0E-C0:SLSRRSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLSRS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SSLLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSLLRRL" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:SSLSLLRRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLRS" edges="C0N-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:RLSLLR" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="C0N-C0:RLSS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSLR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0N-C0:RSLSR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="C0N-C0:RSLSS" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRRLLSS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SRRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SRRS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SRSLS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0N-C0:SSRRLS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSRRSLR" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:SSRRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRL" edges="C1E-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C1E-C1:LRSL" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C1E-C1:LRSS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLLRS" edges="C1E-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C1E-C1:RLLSS" edges="C1E-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:RLR" edges="C1E-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C1E-C1:RLSLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLLR" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C1E-C1:SLLS" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SLRL" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="C1E-C1:SLRRL" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C1E-C1:SLRS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRS" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLLSR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="C1E-C1:SSLLSS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SSLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:SSRRSL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLLS" edges="C2E-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2E-C2:RLSLR" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C2E-C2:RLSS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSLR" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2E-C2:RSLSLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:RSLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLLS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:SRLRS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SRLS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:SRRLS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SRRS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SRSLLSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:SRSLS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:SRSRL" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C2E-C2:SRSRRL" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="C2E-C2:SRSRS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2E-C2:SSRSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRRLS" edges="C2S-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2S-C2:LRRS" edges="C2S-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LRSRL" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C2S-C2:LRSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSL" edges="C2S-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2S-C2:LSRL" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2S-C2:LSRRSLLSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:LSRRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LSRSL" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2S-C2:LSRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SLRLS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SLRRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2S-C2:SLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:SLSLS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SLSRRSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLLRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SSLLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSLSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SSLSR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C2S-C2:SSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:LL" depart="0.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:SSL" depart="0.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:SSS" depart="0.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:RR" depart="0.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:SSS" depart="1.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:SSR" depart="2.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:SSL" depart="2.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:SSS" depart="3.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:SSLSS" depart="3.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:LL" depart="3.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:LS" depart="3.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:SLS" depart="3.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:SSS" depart="3.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:SSS" depart="4.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:LRSRS" depart="4.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:SSS" depart="5.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:LRSLS" depart="6.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:SSR" depart="6.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SSS" depart="6.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:SR" depart="6.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:SSS" depart="7.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:SSS" depart="7.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SSS" depart="7.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:RS" depart="7.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:RR" depart="7.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:SR" depart="7.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:SSRSS" depart="7.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:RS" depart="8.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:SSS" depart="8.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:RR" depart="8.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:SLRS" depart="8.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:SSS" depart="9.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:SRRS" depart="9.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:SSL" depart="9.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:SL" depart="12.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:SLS" depart="12.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:LS" depart="13.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:SRRS" depart="13.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:LS" depart="13.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:SSS" depart="14.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:RR" depart="14.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:SSRSS" depart="14.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:SR" depart="14.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:SLS" depart="14.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:SSS" depart="15.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SSRRSS" depart="15.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:SLRRS" depart="15.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:LL" depart="15.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:SRSS" depart="15.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SRLLS" depart="16.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:LSRRSLLSS" depart="16.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:SL" depart="16.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:LSRL" depart="16.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:SSS" depart="17.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:SSL" depart="18.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:SSLLSR" depart="18.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:SSR" depart="18.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:SSRL" depart="18.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:SSS" depart="19.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:SSLSS" depart="19.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:SSLS" depart="19.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:RS" depart="20.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:R" depart="20.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:RR" depart="21.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:LSL" depart="21.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:L" depart="21.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SRSS" depart="22.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:SLS" depart="22.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:SLS" depart="23.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:SRS" depart="23.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:LSL" depart="23.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:SLS" depart="24.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:SSS" depart="24.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:RSS" depart="25.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:RS" depart="25.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:R" depart="25.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:L" depart="25.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:RR" depart="25.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:SSLS" depart="25.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:LL" depart="25.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:LSS" depart="26.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:SSS" depart="26.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:SLS" depart="26.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:SSS" depart="27.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:LS" depart="27.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:SSS" depart="27.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:L" depart="27.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:SSS" depart="28.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:SSS" depart="28.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:SRS" depart="29.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:SSLLSS" depart="29.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:SSLSR" depart="29.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:SSRSS" depart="30.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:R" depart="30.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:LSS" depart="30.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:R" depart="30.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:SL" depart="30.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:RS" depart="30.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:L" depart="31.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:RR" depart="31.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:SRS" depart="31.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SSS" depart="31.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:SSRSS" depart="32.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:SSR" depart="32.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:LL" depart="32.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:L" depart="32.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:SSRSRSS" depart="33.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:RSS" depart="33.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:RLSR" depart="33.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:SRS" depart="33.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:SSS" depart="34.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:SSR" depart="34.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:SSS" depart="34.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:RSS" depart="34.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:SSS" depart="35.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:R" depart="36.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:SLRRSS" depart="36.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:SSS" depart="36.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:LSL" depart="37.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:SSRRLS" depart="37.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:RSS" depart="37.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:SSRS" depart="38.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:SLLS" depart="38.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:SL" depart="39.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:LL" depart="39.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:RR" depart="39.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:SSS" depart="39.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:LSRSS" depart="40.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:RS" depart="41.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:SSL" depart="41.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:LSS" depart="41.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:SRSLS" depart="42.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:SSS" depart="42.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:SSLLRS" depart="42.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:RSR" depart="43.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:RR" depart="43.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:SRSS" depart="43.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:LL" depart="44.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:R" depart="44.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:R" depart="44.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:SSS" depart="45.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:SSRRSS" depart="45.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:SSL" depart="46.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:SSS" depart="46.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:LL" depart="46.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:LL" depart="47.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:SSS" depart="47.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:RSS" depart="48.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:LSS" depart="48.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:SSS" depart="48.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:SSLS" depart="48.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:SSS" depart="48.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:SSS" depart="48.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:L" depart="48.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:SSS" depart="49.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:SLSRRSS" depart="49.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:LSS" depart="50.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:SSS" depart="50.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:SSS" depart="51.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:L" depart="51.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:SSS" depart="51.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:SR" depart="51.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:SSLR" depart="52.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:SL" depart="52.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:SSS" depart="52.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:SL" depart="53.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:L" depart="54.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:SSS" depart="54.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:SR" depart="55.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:RS" depart="55.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:RLSS" depart="56.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:SRLRS" depart="57.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:RSS" depart="57.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:LS" depart="58.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:SSRS" depart="58.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:SSL" depart="58.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:SSL" depart="58.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:RS" depart="59.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:LSS" depart="59.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:SR" depart="59.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:RSLLSRL" depart="60.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:RSLSR" depart="60.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:SSLS" depart="61.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:SSR" depart="61.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:SSR" depart="61.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:SSS" depart="61.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:SSS" depart="61.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:RS" depart="62.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:LS" depart="62.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:SSLR" depart="63.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:SSL" depart="63.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:SSS" depart="63.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:SL" depart="63.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:SL" depart="64.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:RSR" depart="64.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:SSS" depart="65.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:SRSRS" depart="65.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:SSS" depart="66.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:LL" depart="66.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:SR" depart="67.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SLS" depart="67.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SLS" depart="67.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:SRS" depart="67.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:SR" depart="67.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:SSR" depart="68.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:SSRSL" depart="68.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:SRSS" depart="68.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:SSLR" depart="68.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:LSS" depart="68.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:SSS" depart="68.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:SSS" depart="68.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:SSS" depart="69.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:SR" depart="69.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:SSRSS" depart="70.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:RSR" depart="70.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:RS" depart="70.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:LL" depart="70.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:SLRRSS" depart="70.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:LSS" depart="70.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:SSRSS" depart="71.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:SLRS" depart="71.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:LSS" depart="72.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:SSS" depart="72.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:SSS" depart="72.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:R" depart="73.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:LRSLS" depart="73.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:L" depart="73.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:SLSRRL" depart="74.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:SLLS" depart="74.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:RSS" depart="74.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:SLRLS" depart="75.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:SSS" depart="76.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:LL" depart="76.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:SLS" depart="76.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:SSLLR" depart="76.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:SSS" depart="76.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:RS" depart="76.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:SSR" depart="76.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:LSRL" depart="77.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:SR" depart="77.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:SLSS" depart="77.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:SR" depart="78.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:SSS" depart="78.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:SSLS" depart="79.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:SSS" depart="79.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:RLSS" depart="80.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:RSR" depart="80.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:RS" depart="80.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:SSR" depart="80.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:SRS" depart="81.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:SSS" depart="83.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:LS" depart="83.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:RS" depart="83.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:SSL" depart="84.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:LRSRSRSS" depart="84.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:LS" depart="84.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:LS" depart="86.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:SLRRSL" depart="86.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:SSS" depart="86.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:R" depart="87.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:LSL" depart="87.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:SSS" depart="87.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:SSLSS" depart="88.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:R" depart="88.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:LSL" depart="89.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:R" depart="89.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:SL" depart="89.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:RS" depart="89.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:SSS" depart="90.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:SRLS" depart="90.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:LRRS" depart="90.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:SSS" depart="90.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:RLSS" depart="90.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:SSR" depart="90.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:SSR" depart="90.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:SSS" depart="91.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:LS" depart="91.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:L" depart="91.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:RR" depart="92.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:SSLS" depart="92.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:LSRL" depart="92.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:SRSRRL" depart="92.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:SSLR" depart="92.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:SR" depart="92.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:L" depart="94.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:SLSLR" depart="94.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:SLSLS" depart="94.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:L" depart="94.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:RR" depart="95.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:LRSLS" depart="95.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:L" depart="95.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:R" depart="95.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:SR" depart="96.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:LSL" depart="96.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:RS" depart="97.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:SSS" depart="97.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:SSS" depart="97.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:LL" depart="97.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:SRS" depart="97.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:SSS" depart="98.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:SSS" depart="98.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:LSS" depart="98.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:R" depart="99.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SSLSLSS" depart="99.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:R" depart="100.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:LS" depart="100.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:SSS" depart="101.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:RR" depart="101.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:RLR" depart="101.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:SSRSS" depart="101.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:SSRRSS" depart="101.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:RR" depart="101.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:SSRRSL" depart="102.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:SSL" depart="102.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:R" depart="103.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:RSS" depart="103.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:SSRSS" depart="103.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:RSR" depart="103.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:SRSS" depart="104.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:LL" depart="104.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:R" depart="104.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:SSS" depart="104.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:SL" depart="104.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:SSS" depart="104.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:SSLS" depart="105.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:R" depart="105.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:SSS" depart="105.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:SSRS" depart="105.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:RLSS" depart="106.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:SLRS" depart="106.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:R" depart="106.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:LS" depart="106.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:SSS" depart="106.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:L" depart="106.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:SSRL" depart="106.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:L" depart="107.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:SSS" depart="108.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:SSR" depart="108.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:SRS" depart="109.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:SSRS" depart="109.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:SSS" depart="109.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:SR" depart="109.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:SSS" depart="109.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:SR" depart="110.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:RSS" depart="110.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:SR" depart="110.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:RS" depart="110.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:R" depart="110.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:SRS" depart="110.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:SRSS" depart="110.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:SLLS" depart="112.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:SSL" depart="112.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:SSS" depart="112.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:SSRSRSS" depart="113.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:RS" depart="113.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:SRRS" depart="114.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:LSS" depart="114.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:SSS" depart="114.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:SSLS" depart="114.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:SSL" depart="114.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:L" depart="114.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:SR" depart="114.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:SSS" depart="114.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:RSS" depart="115.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:RLRLLSS" depart="115.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:SLRRL" depart="116.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:LS" depart="117.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:SSRS" depart="117.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:SSS" depart="117.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:SSS" depart="117.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:SSS" depart="117.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:SLRS" depart="118.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:LS" depart="118.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:RS" depart="118.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:R" depart="118.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:RS" depart="119.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:SSRSS" depart="120.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:SRLS" depart="121.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:R" depart="121.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:LRRS" depart="122.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SSL" depart="122.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:LRSRL" depart="122.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:SR" depart="123.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:SSR" depart="124.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:SRS" depart="124.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:RR" depart="124.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:SSS" depart="124.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:SRLR" depart="124.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:SSR" depart="125.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:SLS" depart="125.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:SSS" depart="126.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:SSS" depart="126.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:R" depart="126.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:SSL" depart="127.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:RS" depart="127.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:SRRS" depart="128.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:LRSRRLLS" depart="128.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:RR" depart="129.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:SSRS" depart="129.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:SSL" depart="129.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:SLLS" depart="129.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SRSRL" depart="129.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:SRS" depart="130.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:SSS" depart="130.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:SLS" depart="130.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:SLS" depart="130.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:SLLS" depart="131.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:LRSS" depart="131.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:LRSLS" depart="132.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:RS" depart="132.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SRRS" depart="133.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:SSR" depart="133.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:RSS" depart="134.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:RSS" depart="134.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:SSS" depart="135.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:RS" depart="136.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:LS" depart="137.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:SSL" depart="137.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:L" depart="137.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:SL" depart="137.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:L" depart="138.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:LSS" depart="138.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:SSS" depart="138.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:SL" depart="139.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:LL" depart="139.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:SSS" depart="139.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:SSRSS" depart="140.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:SRSS" depart="140.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:SSS" depart="140.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:L" depart="140.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:SSS" depart="141.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:SLSS" depart="142.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:SSL" depart="142.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:SSS" depart="142.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:SRSLLSS" depart="142.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SSS" depart="143.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:SSS" depart="143.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:SSRS" depart="143.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:LS" depart="144.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:R" depart="144.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:SLRRSRSS" depart="145.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:SSS" depart="146.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:SSRL" depart="146.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:LRLS" depart="146.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:SR" depart="146.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:SRS" depart="146.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:SL" depart="146.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:LRRSS" depart="147.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:SRS" depart="148.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:R" depart="148.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:SR" depart="148.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:LL" depart="148.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:SSR" depart="148.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:LSRL" depart="148.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:SSS" depart="148.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:SRSRL" depart="149.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:LS" depart="150.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:LS" depart="151.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:SRRS" depart="151.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:LRSRS" depart="152.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:LL" depart="152.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:SSS" depart="152.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:L" depart="152.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:L" depart="153.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:SLS" depart="153.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:RLLS" depart="153.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:L" depart="153.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:RS" depart="154.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:SR" depart="154.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:LL" depart="154.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:SSR" depart="155.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:LSRSL" depart="155.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:SRS" depart="156.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:SSS" depart="157.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:LS" depart="157.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:SSL" depart="157.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:SRSRS" depart="158.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:LRRSRS" depart="158.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SSS" depart="158.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:RSS" depart="158.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:SSL" depart="158.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:L" depart="159.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:R" depart="160.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:SSLS" depart="160.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:RSS" depart="161.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:RLSS" depart="161.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:SSL" depart="162.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:SSL" depart="162.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:R" depart="163.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:SLS" depart="163.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:RR" depart="163.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:LSRL" depart="164.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SSS" depart="164.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:RSR" depart="164.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:SRRS" depart="164.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:SSRS" depart="164.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:SRSRS" depart="164.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:SRS" depart="164.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:R" depart="164.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:LRSRL" depart="165.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:SSS" depart="165.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:L" depart="165.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:L" depart="165.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:SLRRL" depart="166.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:SSS" depart="166.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:SRS" depart="166.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:LSS" depart="166.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:SRS" depart="167.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:L" depart="167.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:LSL" depart="167.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:LS" depart="168.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:SSS" depart="168.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:SLLS" depart="168.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:LSS" depart="169.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:R" depart="169.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:SSS" depart="170.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:R" depart="170.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:SLLS" depart="170.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:RS" depart="170.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SRSS" depart="170.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:LSS" depart="171.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:LRLLS" depart="171.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:L" depart="171.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:SL" depart="171.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:SSS" depart="171.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:SLLR" depart="171.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:SL" depart="172.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:R" depart="172.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:R" depart="172.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:SSS" depart="173.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:LS" depart="173.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:L" depart="173.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:SSRSS" depart="173.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:SSS" depart="174.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:SL" depart="175.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:SSR" depart="175.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:SR" depart="175.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:R" depart="175.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:RLLSS" depart="176.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SL" depart="176.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:SRRS" depart="176.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:SSS" depart="177.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:SSL" depart="177.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:SSS" depart="177.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:SSL" depart="177.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:RSS" depart="178.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:SRLS" depart="178.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:SR" depart="178.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:RS" depart="178.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:R" depart="179.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:SSR" depart="179.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:R" depart="181.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:LL" depart="181.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:SLSS" depart="181.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:SSS" depart="181.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:RSLR" depart="181.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:SSLSS" depart="182.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:SSRSS" depart="182.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:LSL" depart="182.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:RLSLSS" depart="182.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:SLSS" depart="182.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:SRSS" depart="183.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:SSRRLS" depart="183.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:SSS" depart="183.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:SSR" depart="183.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:SSS" depart="183.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SSR" depart="184.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:SSR" depart="184.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:L" depart="185.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:SSL" depart="186.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:SL" depart="186.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:SSRRSS" depart="187.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:RSLSLSS" depart="187.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:SSS" depart="187.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:SSRSS" depart="188.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:SSS" depart="188.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:SSLS" depart="188.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:SSL" depart="188.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:SSRS" depart="189.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:SSS" depart="190.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:R" depart="190.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:SRS" depart="191.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:SSL" depart="191.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:SLS" depart="191.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:L" depart="191.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:SSS" depart="192.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:SRS" depart="193.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:R" depart="194.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:SRRS" depart="194.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:SSRRSLR" depart="194.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:LRSL" depart="194.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:R" depart="194.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:SLSS" depart="195.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:SSS" depart="195.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:SSS" depart="196.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:SSLSLLRRL" depart="196.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:R" depart="196.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:L" depart="196.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:SSS" depart="196.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:SLSS" depart="197.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:RSS" depart="197.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:RS" depart="197.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:SLS" depart="197.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:SSS" depart="198.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:SL" depart="198.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:SLS" depart="198.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:RS" depart="198.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:LL" depart="198.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:SSS" depart="199.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:SL" depart="199.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:SSRS" depart="199.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:R" depart="199.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:SSS" depart="200.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:RS" depart="200.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:SSS" depart="200.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:SR" depart="201.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:SR" depart="201.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:SLS" depart="202.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:SSL" depart="202.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:SRS" depart="202.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:LS" depart="202.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:SSS" depart="202.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:SSRS" depart="203.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:RS" depart="203.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:LSS" depart="203.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:L" depart="204.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:SRS" depart="205.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:SL" depart="205.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:LL" depart="205.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:SSS" depart="206.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:SRRS" depart="206.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SLSLR" depart="208.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:SSS" depart="208.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:R" depart="208.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:RR" depart="208.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:LSS" depart="208.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:SL" depart="209.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:SSR" depart="209.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:L" depart="209.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:LSL" depart="209.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:RS" depart="210.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SRSS" depart="210.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:SSS" depart="210.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:L" depart="211.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:SRLS" depart="211.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SLRLS" depart="211.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:SLLRRSS" depart="211.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:LRSL" depart="212.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:LRSS" depart="213.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:SSLR" depart="213.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:R" depart="214.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:LSS" depart="215.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:SSRRSL" depart="215.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SSS" depart="216.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SLLRS" depart="216.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:SSLSLSLR" depart="216.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:SSS" depart="216.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:L" depart="216.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SSRSS" depart="217.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:SSS" depart="218.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:SSS" depart="218.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:LL" depart="218.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:SSS" depart="218.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:SSS" depart="218.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:LSRL" depart="219.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:SRRS" depart="219.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:SRRS" depart="219.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:SSL" depart="219.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:SR" depart="219.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SLSRS" depart="219.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:SSLS" depart="220.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:L" depart="220.12" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:R" depart="220.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:SRRS" depart="220.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:SSS" depart="220.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:SSS" depart="220.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:LL" depart="221.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SSLLR" depart="221.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:L" depart="221.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:SSS" depart="221.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:SSS" depart="221.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:R" depart="221.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:SSLSS" depart="221.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:R" depart="222.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:SSRSS" depart="222.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:LS" depart="223.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:SSS" depart="223.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:RR" depart="223.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:SSR" depart="223.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:LSS" depart="224.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:RLSS" depart="224.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:RR" depart="225.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:SRSRS" depart="225.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:SRSS" depart="225.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:SR" depart="225.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:L" depart="226.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:SSS" depart="227.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:SRRS" depart="227.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:SSRL" depart="227.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:SSRSS" depart="227.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:SRSLS" depart="228.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:SSS" depart="228.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:L" depart="229.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:SLS" depart="229.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:SSS" depart="229.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:SSS" depart="230.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:SSS" depart="231.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:LRL" depart="231.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:SLS" depart="231.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:SSL" depart="231.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:SSS" depart="232.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:LS" depart="232.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:RS" depart="232.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:LL" depart="232.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:SSRS" depart="233.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:LL" depart="233.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SSR" depart="233.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:RS" depart="233.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:SSL" depart="234.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:SSLLSS" depart="235.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:SSS" depart="235.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:SSS" depart="235.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:RS" depart="235.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:RLSLLRS" depart="236.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:SSS" depart="237.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:SSS" depart="237.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:LSS" depart="237.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:L" depart="238.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:SLLRS" depart="238.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:SSL" depart="239.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:LSS" depart="239.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:SSL" depart="239.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:SSS" depart="240.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:SSLLSS" depart="240.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:SR" depart="240.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:SSS" depart="240.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:SSR" depart="241.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:SRSS" depart="241.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:SSS" depart="241.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:SSS" depart="242.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:SSS" depart="242.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:LS" depart="242.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:SLRRS" depart="243.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:SRLS" depart="243.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:R" depart="243.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:LS" depart="243.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:SRSRL" depart="244.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:SSR" depart="244.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:SSS" depart="244.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:SLSS" depart="244.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:SLS" depart="245.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSRSS" depart="245.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:LL" depart="246.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:SL" depart="246.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:LSS" depart="246.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:SSS" depart="246.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:LRRLRS" depart="246.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:SL" depart="246.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:SSS" depart="247.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:SRS" depart="247.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:SSS" depart="248.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:SL" depart="248.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:RLLS" depart="248.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:SSS" depart="249.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:SSRL" depart="249.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:SSS" depart="249.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:LSS" depart="250.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:SSS" depart="250.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:SSRL" depart="250.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:SSS" depart="250.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:LS" depart="251.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:RLSS" depart="251.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:SSS" depart="252.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:R" depart="252.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:SSS" depart="252.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:SSS" depart="253.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:SLS" depart="253.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:SSL" depart="253.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:SSL" depart="253.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSS" depart="253.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:LS" depart="254.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:SSS" depart="254.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:SSLR" depart="254.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:SSRRLS" depart="255.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:SSS" depart="256.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:RLSLSR" depart="256.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:SSS" depart="257.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:SSLS" depart="258.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:SRSS" depart="258.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:RLLS" depart="258.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:SR" depart="258.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:SSL" depart="258.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:L" depart="258.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:SSLS" depart="259.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:SR" depart="259.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:SSLS" depart="260.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:R" depart="260.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:RR" depart="260.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:SSS" depart="260.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:SSS" depart="261.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:SLSRRSL" depart="261.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:SLS" depart="261.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:SSS" depart="261.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:SSS" depart="261.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:LS" depart="262.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:SSRSS" depart="262.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:SSRS" depart="263.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:SSLS" depart="263.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SSRSS" depart="263.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:SRLS" depart="263.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:LSS" depart="264.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:SSR" depart="264.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:L" depart="264.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:SSRSRSS" depart="264.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:SLRRSS" depart="265.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:SRSS" depart="266.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:SRSS" depart="266.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:R" depart="266.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:SL" depart="266.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:SSRRSS" depart="266.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:SSS" depart="266.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:SR" depart="267.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:R" depart="267.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:SSS" depart="268.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:LRRSS" depart="268.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:SSS" depart="268.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:LSRSL" depart="268.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:L" depart="269.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:LL" depart="269.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:SSS" depart="269.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:SSLR" depart="269.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:SSS" depart="269.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:SSRSS" depart="270.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:SL" depart="270.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:LRSS" depart="271.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:SSS" depart="271.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:SSL" depart="272.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:RS" depart="272.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:RR" depart="273.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSL" depart="274.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:LL" depart="274.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:R" depart="275.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:SSS" depart="275.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:SRRL" depart="275.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:SLS" depart="276.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:SSS" depart="276.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:LS" depart="276.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:SSS" depart="277.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:SR" depart="277.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:SRRS" depart="277.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:SSRS" depart="277.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:SRSRS" depart="277.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:LL" depart="277.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:SSS" depart="277.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:R" depart="277.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:SRSRRL" depart="277.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:SR" depart="278.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:SSS" depart="278.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:SRSLLSS" depart="279.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:R" depart="279.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:SLLS" depart="279.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:SLS" depart="280.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:SRS" depart="281.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:RLLS" depart="281.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:RR" depart="282.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:SR" depart="282.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:L" depart="282.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:SSS" depart="283.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SSS" depart="283.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:SLS" depart="283.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:LSRL" depart="284.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:LS" depart="284.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:SSS" depart="285.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:SSS" depart="285.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:SSLSS" depart="285.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:SSS" depart="285.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:SLSS" depart="286.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:RS" depart="287.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:RSR" depart="287.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:SL" depart="287.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:RR" depart="287.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:L" depart="287.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:L" depart="288.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:LL" depart="289.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:LS" depart="289.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:SLRS" depart="289.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:L" depart="289.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:SL" depart="290.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:R" depart="290.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:SSLLRS" depart="290.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:SLLS" depart="291.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:R" depart="291.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:SSS" depart="291.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:RLLSLR" depart="291.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:SSRL" depart="292.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:SSS" depart="292.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:SSS" depart="293.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:SLSRS" depart="293.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:SSS" depart="293.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:LL" depart="293.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:SSLR" depart="294.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:LL" depart="294.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:SSS" depart="295.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:SL" depart="295.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:SSS" depart="295.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:SSS" depart="295.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:SSLLSS" depart="295.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:SRSS" depart="295.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:LSL" depart="296.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:RR" depart="296.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:SSS" depart="296.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:R" depart="297.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:SSS" depart="297.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:SRSS" depart="298.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:RSS" depart="298.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:SSS" depart="299.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:R" depart="299.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:SLSS" depart="300.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:SL" depart="300.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:SRLLS" depart="301.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:LSS" depart="301.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:SRRLLSS" depart="301.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:R" depart="301.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:SLLS" depart="302.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:SSL" depart="302.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:SSL" depart="303.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SL" depart="303.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.84" type="cav" route="B2S-B2:SLS" depart="303.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:R" depart="303.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.85" type="cav" route="B2S-B2:SRS" depart="303.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:RR" depart="303.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:LS" depart="303.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:SLRRS" depart="304.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:SSS" depart="304.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:RS" depart="304.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:RSS" depart="305.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:RSR" depart="305.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:RR" depart="306.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:SR" depart="307.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SSS" depart="308.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:SSS" depart="308.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:R" depart="308.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:SSS" depart="308.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:LRSS" depart="309.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:SSS" depart="309.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.86" type="cav" route="B2S-B2:LS" depart="310.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.90" type="cav" route="A1W-A1:SRS" depart="310.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:SR" depart="310.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:SSL" depart="310.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:L" depart="311.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.91" type="cav" route="A1W-A1:LRSL" depart="311.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:SSS" depart="312.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:SSLS" depart="312.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:SSS" depart="313.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:SRRLS" depart="313.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:RR" depart="313.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:RSLSS" depart="314.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:L" depart="314.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:SSS" depart="315.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:SL" depart="316.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:SRS" depart="316.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.92" type="cav" route="A1W-A1:LS" depart="316.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:R" depart="316.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:R" depart="317.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.87" type="cav" route="B2S-B2:SRS" depart="317.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:R" depart="318.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:SR" depart="318.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:SRSLS" depart="318.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:SSS" depart="319.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:R" depart="319.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:RS" depart="319.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:SSLS" depart="320.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:SSS" depart="321.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:SSL" depart="321.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:SSS" depart="321.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.93" type="cav" route="A1W-A1:RS" depart="321.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.94" type="cav" route="A1W-A1:SSS" depart="321.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:SSS" depart="321.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:LRL" depart="322.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:LSRRSS" depart="322.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:R" depart="322.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:RR" depart="322.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.88" type="cav" route="B2S-B2:RS" depart="322.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:RLLS" depart="322.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:SSL" depart="323.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:RSLSS" depart="323.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:LRRLS" depart="323.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:SSS" depart="325.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:LRSS" depart="325.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:L" depart="325.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:R" depart="326.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:L" depart="326.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:SSS" depart="327.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:SSS" depart="327.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:SSS" depart="327.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:SSS" depart="328.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:SRRS" depart="328.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:SLSS" depart="329.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.88" type="cav" route="A2S-A2:SL" depart="330.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:SSS" depart="330.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:SSS" depart="330.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SL" depart="330.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:SLRS" depart="331.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:SSS" depart="331.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.95" type="cav" route="A1W-A1:SLRS" depart="331.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:SSS" depart="331.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.89" type="cav" route="A2S-A2:SSS" depart="332.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:SSS" depart="332.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:LSRL" depart="332.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SSR" depart="332.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.89" type="cav" route="B2S-B2:SLLS" depart="332.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:L" depart="332.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:SSRSS" depart="333.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:LSRRSLLSS" depart="333.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.91" type="cav" route="B0N-B0:RS" depart="334.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:SSR" depart="334.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.92" type="cav" route="B0N-B0:SSS" depart="334.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:SSS" depart="334.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:SR" depart="335.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.90" type="cav" route="B2S-B2:RR" depart="337.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:LSS" depart="337.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.93" type="cav" route="B0N-B0:LRSL" depart="337.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.94" type="cav" route="B0N-B0:SLRS" depart="337.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.96" type="cav" route="A1W-A1:SLLS" depart="338.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.97" type="cav" route="A1W-A1:SLRRSL" depart="338.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.90" type="cav" route="A2S-A2:L" depart="338.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:SLRS" depart="338.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.91" type="cav" route="B2S-B2:RS" depart="339.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.95" type="cav" route="B0N-B0:SRRS" depart="339.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.98" type="cav" route="A1W-A1:SSS" depart="339.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.92" type="cav" route="B2S-B2:LL" depart="339.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:SSS" depart="339.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:L" depart="340.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.91" type="cav" route="A2S-A2:RR" depart="341.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.92" type="cav" route="A2S-A2:L" depart="342.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:SSS" depart="342.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.93" type="cav" route="A2S-A2:SRSS" depart="342.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:SL" depart="343.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.94" type="cav" route="A2S-A2:SSRSS" depart="343.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:RS" depart="344.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:RLRS" depart="344.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:LSL" depart="345.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:SSRSL" depart="345.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:RR" depart="345.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.96" type="cav" route="B0N-B0:SSS" depart="346.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:SR" depart="346.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:LSRRSS" depart="346.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.93" type="cav" route="B2S-B2:LL" depart="346.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:SSS" depart="347.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:SSR" depart="347.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:L" depart="347.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:R" depart="348.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.95" type="cav" route="A2S-A2:SSS" depart="348.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.97" type="cav" route="B0N-B0:SLLS" depart="348.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:SSS" depart="349.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:SSS" depart="349.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.99" type="cav" route="A1W-A1:SSLR" depart="349.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.82" type="cav" route="C0E-C0:R" depart="349.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.94" type="cav" route="B2S-B2:SSS" depart="350.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.98" type="cav" route="B0N-B0:RS" depart="350.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.100" type="cav" route="A1W-A1:SSLS" depart="351.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.96" type="cav" route="A2S-A2:RLRS" depart="352.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.101" type="cav" route="A1W-A1:SRS" depart="352.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:SSS" depart="352.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:SSS" depart="352.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.99" type="cav" route="B0N-B0:LS" depart="352.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.100" type="cav" route="B0N-B0:SLS" depart="352.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.102" type="cav" route="A1W-A1:SLS" depart="353.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.97" type="cav" route="A2S-A2:SSS" depart="353.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.103" type="cav" route="A1W-A1:SLS" depart="354.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.98" type="cav" route="A2S-A2:SSS" depart="354.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.99" type="cav" route="A2S-A2:SL" depart="355.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.83" type="cav" route="C0E-C0:R" depart="355.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:SSRSS" depart="355.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:SSS" depart="357.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.100" type="cav" route="A2S-A2:L" depart="357.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:SR" depart="357.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.101" type="cav" route="B0N-B0:SSS" depart="357.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:LSRSRRLS" depart="357.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.101" type="cav" route="A2S-A2:SL" depart="358.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.102" type="cav" route="A2S-A2:SSL" depart="358.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:SSS" depart="359.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:RSS" depart="360.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:LRL" depart="360.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.104" type="cav" route="A1W-A1:SRRS" depart="360.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:SSS" depart="361.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.95" type="cav" route="B2S-B2:RS" depart="361.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:RSS" depart="361.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:SL" depart="361.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.84" type="cav" route="C0E-C0:SLSS" depart="362.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:RLR" depart="362.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:R" depart="363.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:RR" depart="363.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.103" type="cav" route="A2S-A2:SSL" depart="363.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.85" type="cav" route="C0E-C0:R" depart="363.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.102" type="cav" route="B0N-B0:SRS" depart="363.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.105" type="cav" route="A1W-A1:SSS" depart="363.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:SSS" depart="364.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:SSS" depart="364.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:L" depart="364.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:SSLSS" depart="364.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.86" type="cav" route="C0E-C0:SLSLS" depart="365.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:RSR" depart="366.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.97" type="cav" route="C2E-C2:SSS" depart="366.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.103" type="cav" route="B0N-B0:SSS" depart="366.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:SLSS" depart="366.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.98" type="cav" route="C2E-C2:SRSS" depart="367.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:R" depart="367.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.99" type="cav" route="C2E-C2:RR" depart="367.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.104" type="cav" route="B0N-B0:RS" depart="367.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:LS" depart="367.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.104" type="cav" route="A2S-A2:SSL" depart="367.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:RSS" depart="367.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.106" type="cav" route="A1W-A1:RR" depart="367.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.107" type="cav" route="A1W-A1:LRL" depart="368.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:SR" depart="368.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:LRL" depart="368.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.108" type="cav" route="A1W-A1:SSS" depart="368.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.100" type="cav" route="C2E-C2:SSS" depart="369.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.109" type="cav" route="A1W-A1:LL" depart="369.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.110" type="cav" route="A1W-A1:RR" depart="369.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:SLRS" depart="370.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.96" type="cav" route="B2S-B2:RS" depart="370.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:SSLSS" depart="370.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:R" depart="370.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:LS" depart="371.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.105" type="cav" route="B0N-B0:SSS" depart="371.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.97" type="cav" route="B2S-B2:LS" depart="372.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:L" depart="372.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.106" type="cav" route="B0N-B0:SRRL" depart="372.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.111" type="cav" route="A1W-A1:SLS" depart="373.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.101" type="cav" route="C2E-C2:SSS" depart="373.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:SSLS" depart="374.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:SL" depart="374.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:SR" depart="375.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.98" type="cav" route="B2S-B2:SLLR" depart="375.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:SSS" depart="376.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:LSS" depart="376.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.105" type="cav" route="A2S-A2:SL" depart="377.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.99" type="cav" route="B2S-B2:SRRS" depart="377.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:RLSLLR" depart="377.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.112" type="cav" route="A1W-A1:SRLS" depart="377.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.106" type="cav" route="A2S-A2:SRLS" depart="377.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.107" type="cav" route="A2S-A2:SSS" depart="377.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.102" type="cav" route="C2E-C2:L" depart="377.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.87" type="cav" route="C0E-C0:R" depart="377.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:RSLR" depart="378.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:SSS" depart="378.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.100" type="cav" route="B2S-B2:SLS" depart="378.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.108" type="cav" route="A2S-A2:SSL" depart="379.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.109" type="cav" route="A2S-A2:SRRS" depart="379.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.110" type="cav" route="A2S-A2:RSLLSS" depart="379.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.88" type="cav" route="C0E-C0:SSS" depart="380.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:RR" depart="381.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:SSS" depart="381.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.111" type="cav" route="A2S-A2:SSS" depart="382.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:SRLS" depart="382.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:SLSLS" depart="382.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.101" type="cav" route="B2S-B2:SLS" depart="382.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.113" type="cav" route="A1W-A1:SLLR" depart="382.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.103" type="cav" route="C2E-C2:SSS" depart="383.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:SLSS" depart="383.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:LS" depart="385.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.81" type="cav" route="A0W-A0:SL" depart="385.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.102" type="cav" route="B2S-B2:SLRS" depart="385.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.103" type="cav" route="B2S-B2:SLS" depart="385.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.104" type="cav" route="C2E-C2:SRSS" depart="386.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.112" type="cav" route="A2S-A2:RSS" depart="386.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.114" type="cav" route="A1W-A1:SLS" depart="386.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.89" type="cav" route="C0E-C0:LRSS" depart="386.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.115" type="cav" route="A1W-A1:SSLR" depart="386.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:SSS" depart="387.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:SR" depart="387.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:LSL" depart="388.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.105" type="cav" route="C2E-C2:L" depart="388.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:SSS" depart="388.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.82" type="cav" route="A0W-A0:RR" depart="388.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:RS" depart="389.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:SR" depart="389.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.113" type="cav" route="A2S-A2:L" depart="389.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:SSS" depart="389.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.107" type="cav" route="B0N-B0:SSS" depart="390.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.116" type="cav" route="A1W-A1:SSRRL" depart="390.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.104" type="cav" route="B2S-B2:SSS" depart="390.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:RLRS" depart="390.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:SRS" depart="390.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.105" type="cav" route="B2S-B2:RS" depart="391.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.106" type="cav" route="C2E-C2:RSS" depart="392.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.90" type="cav" route="C0E-C0:LSS" depart="392.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.117" type="cav" route="A1W-A1:SLS" depart="392.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.114" type="cav" route="A2S-A2:L" depart="392.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:SSS" depart="393.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.106" type="cav" route="B2S-B2:SLS" depart="393.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.83" type="cav" route="A0W-A0:L" depart="394.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.108" type="cav" route="B0N-B0:SLS" depart="395.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.115" type="cav" route="A2S-A2:SRSRS" depart="395.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.116" type="cav" route="A2S-A2:L" depart="395.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:LSS" depart="395.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:SSS" depart="396.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.109" type="cav" route="B0N-B0:SSLLSS" depart="396.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.110" type="cav" route="B0N-B0:SSLR" depart="397.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:LSS" depart="397.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.107" type="cav" route="C2E-C2:RR" depart="397.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.107" type="cav" route="B2S-B2:SLS" depart="397.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.108" type="cav" route="B2S-B2:SSS" depart="398.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:SLRS" depart="398.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:R" depart="398.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.111" type="cav" route="B0N-B0:LS" depart="398.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:SSS" depart="399.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:RS" depart="400.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:SL" depart="401.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.118" type="cav" route="A1W-A1:SRLS" depart="401.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:LS" depart="402.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.92" type="cav" route="A0N-A0:LL" depart="402.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.91" type="cav" route="C0E-C0:SSLSS" depart="402.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:SLLS" depart="402.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.119" type="cav" route="A1W-A1:SLLS" depart="402.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.112" type="cav" route="B0N-B0:RLR" depart="403.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.109" type="cav" route="B2S-B2:LRSRSS" depart="404.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.92" type="cav" route="C0E-C0:SLRLS" depart="404.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.113" type="cav" route="B0N-B0:SSS" depart="404.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.120" type="cav" route="A1W-A1:SSRS" depart="404.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.121" type="cav" route="A1W-A1:SSS" depart="404.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.122" type="cav" route="A1W-A1:LS" depart="405.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.84" type="cav" route="A0W-A0:SRRS" depart="405.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.93" type="cav" route="C0E-C0:SLSS" depart="406.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:RSS" depart="407.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:RSS" depart="407.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.85" type="cav" route="A0W-A0:SRSS" depart="408.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:R" depart="408.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.114" type="cav" route="B0N-B0:LS" depart="408.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.86" type="cav" route="A0W-A0:SRSS" depart="409.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:LSS" depart="410.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.90" type="cav" route="C1E-C1:RR" depart="410.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.110" type="cav" route="B2S-B2:LL" depart="410.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.93" type="cav" route="A0N-A0:SSS" depart="410.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.91" type="cav" route="C1E-C1:RS" depart="410.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.111" type="cav" route="B2S-B2:LL" depart="411.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.92" type="cav" route="C1E-C1:RS" depart="411.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.108" type="cav" route="C2E-C2:RSLSS" depart="411.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.87" type="cav" route="A0W-A0:SRSS" depart="412.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.96" type="cav" route="C2S-C2:LSS" depart="412.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.97" type="cav" route="C2S-C2:LSS" depart="412.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.88" type="cav" route="A0W-A0:RR" depart="413.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:SL" depart="413.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.94" type="cav" route="A0N-A0:SSR" depart="413.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.89" type="cav" route="A0W-A0:SRLLR" depart="413.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.117" type="cav" route="A2S-A2:L" depart="413.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.112" type="cav" route="B2S-B2:RR" depart="413.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.94" type="cav" route="C0E-C0:SSS" depart="413.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.115" type="cav" route="B0N-B0:RR" depart="413.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.116" type="cav" route="B0N-B0:SRRS" depart="414.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.95" type="cav" route="A0N-A0:R" depart="414.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.98" type="cav" route="C2S-C2:SLSS" depart="414.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.96" type="cav" route="A0N-A0:SSLSS" depart="414.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.123" type="cav" route="A1W-A1:RS" depart="415.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.124" type="cav" route="A1W-A1:SSRRSS" depart="415.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.118" type="cav" route="A2S-A2:L" depart="416.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.95" type="cav" route="C0E-C0:SSS" depart="417.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.97" type="cav" route="A0N-A0:SLSRS" depart="417.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.106" type="cav" route="C0N-C0:RR" depart="417.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:LL" depart="417.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.96" type="cav" route="C0E-C0:SLLS" depart="418.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.109" type="cav" route="C2E-C2:RSR" depart="418.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.99" type="cav" route="C2S-C2:R" depart="418.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.107" type="cav" route="C0N-C0:SSL" depart="418.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.93" type="cav" route="C1E-C1:RLLSS" depart="418.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.97" type="cav" route="C0E-C0:SR" depart="419.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.125" type="cav" route="A1W-A1:SSLS" depart="420.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.94" type="cav" route="C1E-C1:SLLS" depart="420.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.95" type="cav" route="C1E-C1:SLRRL" depart="420.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.108" type="cav" route="C0N-C0:RSR" depart="420.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.119" type="cav" route="A2S-A2:SRSS" depart="421.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:SLSLS" depart="421.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.100" type="cav" route="C2S-C2:R" depart="421.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.101" type="cav" route="C2S-C2:R" depart="421.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.110" type="cav" route="C2E-C2:SSRSL" depart="421.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.90" type="cav" route="A0W-A0:RSS" depart="422.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.102" type="cav" route="C2S-C2:SR" depart="423.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.103" type="cav" route="C2S-C2:SR" depart="423.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.96" type="cav" route="C1E-C1:LL" depart="423.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.126" type="cav" route="A1W-A1:SSS" depart="424.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.91" type="cav" route="A0W-A0:SL" depart="424.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.98" type="cav" route="C0E-C0:R" depart="424.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.127" type="cav" route="A1W-A1:SLS" depart="424.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.117" type="cav" route="B0N-B0:SSS" depart="425.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.113" type="cav" route="B2S-B2:SSS" depart="425.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.104" type="cav" route="C2S-C2:SSS" depart="425.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.98" type="cav" route="A0N-A0:SSS" depart="426.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.111" type="cav" route="C2E-C2:SSRSL" depart="426.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.97" type="cav" route="C1E-C1:SLRS" depart="426.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.98" type="cav" route="C1E-C1:SRRS" depart="427.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.118" type="cav" route="B0N-B0:SSRS" depart="427.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:SR" depart="427.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.119" type="cav" route="B0N-B0:RR" depart="427.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.105" type="cav" route="C2S-C2:SSS" depart="428.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.120" type="cav" route="A2S-A2:RR" depart="428.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.99" type="cav" route="A0N-A0:LL" depart="428.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.128" type="cav" route="A1W-A1:LRL" depart="429.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.99" type="cav" route="C0E-C0:SSLSLLRRS" depart="429.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.112" type="cav" route="C2E-C2:SSS" depart="429.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.100" type="cav" route="A0N-A0:SLSLS" depart="429.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.113" type="cav" route="C2E-C2:SSL" depart="429.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.114" type="cav" route="B2S-B2:LRSS" depart="429.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.121" type="cav" route="A2S-A2:SL" depart="430.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.101" type="cav" route="A0N-A0:SSLSS" depart="430.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.114" type="cav" route="C2E-C2:SSS" depart="430.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.102" type="cav" route="A0N-A0:SLRRS" depart="430.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.120" type="cav" route="B0N-B0:SSLS" depart="430.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.122" type="cav" route="A2S-A2:L" depart="431.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.109" type="cav" route="C0N-C0:SL" depart="431.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.115" type="cav" route="B2S-B2:RR" depart="432.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.121" type="cav" route="B0N-B0:SLS" depart="432.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.103" type="cav" route="A0N-A0:R" depart="432.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.123" type="cav" route="A2S-A2:L" depart="432.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.92" type="cav" route="A0W-A0:RSS" depart="432.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.99" type="cav" route="C1E-C1:LS" depart="433.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.129" type="cav" route="A1W-A1:SLS" depart="433.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.124" type="cav" route="A2S-A2:SRSS" depart="433.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.110" type="cav" route="C0N-C0:SRSS" depart="434.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.122" type="cav" route="B0N-B0:SRS" depart="434.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.93" type="cav" route="A0W-A0:L" depart="435.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.123" type="cav" route="B0N-B0:LS" depart="435.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.116" type="cav" route="B2S-B2:LS" depart="435.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.130" type="cav" route="A1W-A1:SRRS" depart="436.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.115" type="cav" route="C2E-C2:SL" depart="436.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.100" type="cav" route="C0E-C0:LL" depart="436.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.124" type="cav" route="B0N-B0:LS" depart="436.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.106" type="cav" route="C2S-C2:SLSS" depart="436.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:SSLSLSLR" depart="437.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.116" type="cav" route="C2E-C2:L" depart="437.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.125" type="cav" route="A2S-A2:SSS" depart="437.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.104" type="cav" route="A0N-A0:SSS" depart="437.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.101" type="cav" route="C0E-C0:SSS" depart="437.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.102" type="cav" route="C0E-C0:R" depart="437.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:R" depart="437.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.126" type="cav" route="A2S-A2:L" depart="438.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.100" type="cav" route="C1E-C1:SSLS" depart="438.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.103" type="cav" route="C0E-C0:SSS" depart="438.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.94" type="cav" route="A0W-A0:RSR" depart="438.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:SSS" depart="439.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.104" type="cav" route="C0E-C0:SSS" depart="439.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.101" type="cav" route="C1E-C1:SLS" depart="439.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.131" type="cav" route="A1W-A1:SRS" depart="439.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.132" type="cav" route="A1W-A1:LRSS" depart="440.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:R" depart="440.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:R" depart="441.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.105" type="cav" route="C0E-C0:SR" depart="442.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.105" type="cav" route="A0N-A0:SLSRL" depart="442.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.106" type="cav" route="A0N-A0:R" depart="443.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.117" type="cav" route="B2S-B2:SLS" depart="444.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.107" type="cav" route="A0N-A0:R" depart="444.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.95" type="cav" route="A0W-A0:RLSS" depart="444.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.102" type="cav" route="C1E-C1:SSS" depart="446.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.133" type="cav" route="A1W-A1:SRS" depart="446.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.134" type="cav" route="A1W-A1:SSRL" depart="446.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.127" type="cav" route="A2S-A2:RR" depart="446.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.128" type="cav" route="A2S-A2:SRSRRL" depart="446.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.125" type="cav" route="B0N-B0:SSS" depart="446.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:SSS" depart="447.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.126" type="cav" route="B0N-B0:SSLS" depart="447.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.103" type="cav" route="C1E-C1:SLRS" depart="448.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.106" type="cav" route="C0E-C0:SR" depart="449.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.135" type="cav" route="A1W-A1:LS" depart="449.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.136" type="cav" route="A1W-A1:LRSS" depart="449.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.111" type="cav" route="C0N-C0:SSS" depart="449.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.129" type="cav" route="A2S-A2:SSS" depart="449.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.118" type="cav" route="B2S-B2:RLSR" depart="451.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.107" type="cav" route="C0E-C0:SSS" depart="451.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.96" type="cav" route="A0W-A0:SSS" depart="451.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.130" type="cav" route="A2S-A2:L" depart="451.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.112" type="cav" route="C0N-C0:RSS" depart="451.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.131" type="cav" route="A2S-A2:SL" depart="452.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.127" type="cav" route="B0N-B0:RS" depart="452.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.117" type="cav" route="C2E-C2:SSRL" depart="452.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.107" type="cav" route="C2S-C2:SSLLSS" depart="452.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.104" type="cav" route="C1E-C1:SRLR" depart="453.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.119" type="cav" route="B2S-B2:RS" depart="453.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.108" type="cav" route="A0N-A0:SLSS" depart="453.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.120" type="cav" route="B2S-B2:LS" depart="453.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.137" type="cav" route="A1W-A1:LS" depart="453.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:LSS" depart="454.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.128" type="cav" route="B0N-B0:SRS" depart="454.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.105" type="cav" route="C1E-C1:SSS" depart="455.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.121" type="cav" route="B2S-B2:SSLR" depart="455.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.122" type="cav" route="B2S-B2:SSRS" depart="455.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.118" type="cav" route="C2E-C2:SSS" depart="455.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.129" type="cav" route="B0N-B0:SSRS" depart="455.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.109" type="cav" route="A0N-A0:SLRS" depart="455.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.113" type="cav" route="C0N-C0:SSS" depart="455.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.110" type="cav" route="A0N-A0:SLSS" depart="455.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.97" type="cav" route="A0W-A0:SRLS" depart="456.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.108" type="cav" route="C2S-C2:LRSS" depart="456.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.98" type="cav" route="A0W-A0:SSL" depart="456.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:SLRS" depart="456.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.99" type="cav" route="A0W-A0:SSRSS" depart="457.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.106" type="cav" route="C1E-C1:SSLR" depart="458.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.100" type="cav" route="A0W-A0:SL" depart="458.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.130" type="cav" route="B0N-B0:RS" depart="458.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.108" type="cav" route="C0E-C0:R" depart="459.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.107" type="cav" route="C1E-C1:RLLRS" depart="460.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.123" type="cav" route="B2S-B2:SLLS" depart="460.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.108" type="cav" route="C1E-C1:SSS" depart="460.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.124" type="cav" route="B2S-B2:SLS" depart="460.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.119" type="cav" route="C2E-C2:RLSLR" depart="461.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.109" type="cav" route="C2S-C2:SLSRRSS" depart="461.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.120" type="cav" route="C2E-C2:L" depart="461.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.114" type="cav" route="C0N-C0:RLSS" depart="461.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.138" type="cav" route="A1W-A1:SSS" depart="461.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.125" type="cav" route="B2S-B2:SLS" depart="462.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.131" type="cav" route="B0N-B0:RR" depart="463.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.109" type="cav" route="C0E-C0:SR" depart="464.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.111" type="cav" route="A0N-A0:SLSRRSL" depart="464.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:R" depart="464.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.112" type="cav" route="A0N-A0:SSS" depart="464.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.126" type="cav" route="B2S-B2:RS" depart="464.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.121" type="cav" route="C2E-C2:RSLR" depart="464.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.139" type="cav" route="A1W-A1:RS" depart="464.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.109" type="cav" route="C1E-C1:RS" depart="464.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.113" type="cav" route="A0N-A0:LL" depart="465.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.132" type="cav" route="B0N-B0:SLS" depart="465.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.115" type="cav" route="C0N-C0:SSRSS" depart="465.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.132" type="cav" route="A2S-A2:RSLR" depart="466.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.133" type="cav" route="B0N-B0:SSRS" depart="466.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.127" type="cav" route="B2S-B2:SSS" depart="466.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.128" type="cav" route="B2S-B2:SSLS" depart="466.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:SSR" depart="467.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.116" type="cav" route="C0N-C0:SSS" depart="467.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.133" type="cav" route="A2S-A2:SL" depart="468.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.134" type="cav" route="A2S-A2:SSS" depart="468.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.135" type="cav" route="A2S-A2:SSS" depart="469.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.129" type="cav" route="B2S-B2:SSLLSS" depart="469.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.110" type="cav" route="C1E-C1:SLS" depart="469.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.114" type="cav" route="A0N-A0:SR" depart="469.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.115" type="cav" route="A0N-A0:R" depart="470.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.101" type="cav" route="A0W-A0:RR" depart="470.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.136" type="cav" route="A2S-A2:SSS" depart="470.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.130" type="cav" route="B2S-B2:RLSS" depart="470.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.108" type="cav" route="A2W-A2:SLLS" depart="471.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.110" type="cav" route="C0E-C0:LSL" depart="471.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.140" type="cav" route="A1W-A1:SLS" depart="472.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.134" type="cav" route="B0N-B0:SSRS" depart="472.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.111" type="cav" route="C0E-C0:SSS" depart="473.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.122" type="cav" route="C2E-C2:RSS" depart="473.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.110" type="cav" route="C2S-C2:R" depart="473.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.137" type="cav" route="A2S-A2:SSRSS" depart="474.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.135" type="cav" route="B0N-B0:SSS" depart="474.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.131" type="cav" route="B2S-B2:LS" depart="475.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.116" type="cav" route="A0N-A0:SSS" depart="475.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.132" type="cav" route="B2S-B2:SSRRSS" depart="476.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.141" type="cav" route="A1W-A1:SSS" depart="476.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.117" type="cav" route="A0N-A0:SLSLS" depart="476.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.117" type="cav" route="C0N-C0:SL" depart="476.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.133" type="cav" route="B2S-B2:LS" depart="476.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.111" type="cav" route="C2S-C2:SSS" depart="477.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.102" type="cav" route="A0W-A0:SSS" depart="478.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.111" type="cav" route="C1E-C1:SSLLSR" depart="478.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.136" type="cav" route="B0N-B0:SSLS" depart="479.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.137" type="cav" route="B0N-B0:LS" depart="481.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.109" type="cav" route="A2W-A2:SLSS" depart="481.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.138" type="cav" route="B0N-B0:SLS" depart="481.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.118" type="cav" route="A0N-A0:SSS" depart="481.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.112" type="cav" route="C0E-C0:LSS" depart="481.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.138" type="cav" route="A2S-A2:L" depart="483.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.123" type="cav" route="C2E-C2:SRSS" depart="483.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.103" type="cav" route="A0W-A0:SSS" depart="483.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.142" type="cav" route="A1W-A1:SSLS" depart="483.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.139" type="cav" route="A2S-A2:SL" depart="483.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.118" type="cav" route="C0N-C0:RSLSS" depart="483.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.134" type="cav" route="B2S-B2:RR" depart="483.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.112" type="cav" route="C1E-C1:SSLS" depart="483.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.143" type="cav" route="A1W-A1:SSRL" depart="484.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.104" type="cav" route="A0W-A0:SSL" depart="484.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.144" type="cav" route="A1W-A1:SLRS" depart="484.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.112" type="cav" route="C2S-C2:LRSS" depart="484.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.139" type="cav" route="B0N-B0:RS" depart="484.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.119" type="cav" route="A0N-A0:SSS" depart="484.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.119" type="cav" route="C0N-C0:SL" depart="484.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.124" type="cav" route="C2E-C2:SRSLS" depart="485.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.140" type="cav" route="A2S-A2:SRRS" depart="485.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.141" type="cav" route="A2S-A2:RSS" depart="485.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.135" type="cav" route="B2S-B2:SSS" depart="485.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.113" type="cav" route="C0E-C0:R" depart="485.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.113" type="cav" route="C2S-C2:SSLSLSS" depart="486.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.120" type="cav" route="C0N-C0:L" depart="486.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.136" type="cav" route="B2S-B2:SRS" depart="486.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.137" type="cav" route="B2S-B2:LS" depart="486.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.114" type="cav" route="C0E-C0:SSLR" depart="487.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.121" type="cav" route="C0N-C0:SSS" depart="487.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.113" type="cav" route="C1E-C1:LRSS" depart="487.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.110" type="cav" route="A2W-A2:SR" depart="487.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.115" type="cav" route="C0E-C0:SLSLR" depart="487.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.105" type="cav" route="A0W-A0:SSS" depart="488.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.106" type="cav" route="A0W-A0:L" depart="489.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.145" type="cav" route="A1W-A1:RS" depart="490.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.138" type="cav" route="B2S-B2:SSRRL" depart="490.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.139" type="cav" route="B2S-B2:SRLS" depart="490.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.142" type="cav" route="A2S-A2:L" depart="491.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.107" type="cav" route="A0W-A0:L" depart="491.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.116" type="cav" route="C0E-C0:SR" depart="491.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.140" type="cav" route="B0N-B0:SSS" depart="491.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.143" type="cav" route="A2S-A2:RSR" depart="492.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.122" type="cav" route="C0N-C0:SSS" depart="492.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.120" type="cav" route="A0N-A0:LSRRLS" depart="493.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.146" type="cav" route="A1W-A1:LS" depart="493.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.144" type="cav" route="A2S-A2:SSS" depart="493.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.123" type="cav" route="C0N-C0:SRSS" depart="494.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.108" type="cav" route="A0W-A0:L" depart="495.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.114" type="cav" route="C2S-C2:SSS" depart="495.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.117" type="cav" route="C0E-C0:SLSLLR" depart="495.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.121" type="cav" route="A0N-A0:LSL" depart="495.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.147" type="cav" route="A1W-A1:SLLS" depart="495.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.111" type="cav" route="A2W-A2:SSR" depart="495.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.109" type="cav" route="A0W-A0:SRSS" depart="495.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.114" type="cav" route="C1E-C1:RR" depart="495.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.125" type="cav" route="C2E-C2:SRSS" depart="496.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.115" type="cav" route="C2S-C2:SSS" depart="496.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.148" type="cav" route="A1W-A1:SSS" depart="496.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.126" type="cav" route="C2E-C2:L" depart="497.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.141" type="cav" route="B0N-B0:LS" depart="497.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.124" type="cav" route="C0N-C0:SSS" depart="498.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.115" type="cav" route="C1E-C1:LS" depart="498.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.118" type="cav" route="C0E-C0:SSLLSS" depart="499.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.119" type="cav" route="C0E-C0:SR" depart="499.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.122" type="cav" route="A0N-A0:SLSS" depart="499.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.125" type="cav" route="C0N-C0:SSS" depart="499.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.116" type="cav" route="C2S-C2:SR" depart="499.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.117" type="cav" route="C2S-C2:R" depart="499.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.149" type="cav" route="A1W-A1:SSS" depart="500.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.150" type="cav" route="A1W-A1:RS" depart="500.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.120" type="cav" route="C0E-C0:R" depart="500.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.110" type="cav" route="A0W-A0:SSL" depart="500.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.116" type="cav" route="C1E-C1:SRS" depart="500.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.140" type="cav" route="B2S-B2:LS" depart="501.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.145" type="cav" route="A2S-A2:SSS" depart="501.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.118" type="cav" route="C2S-C2:SSS" depart="502.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.117" type="cav" route="C1E-C1:SSRS" depart="502.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.127" type="cav" route="C2E-C2:L" depart="503.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.141" type="cav" route="B2S-B2:LS" depart="503.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.146" type="cav" route="A2S-A2:SL" depart="503.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.119" type="cav" route="C2S-C2:SR" depart="503.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.147" type="cav" route="A2S-A2:SSL" depart="503.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.142" type="cav" route="B2S-B2:SRS" depart="503.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.112" type="cav" route="A2W-A2:SSS" depart="503.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.148" type="cav" route="A2S-A2:L" depart="504.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.149" type="cav" route="A2S-A2:SSS" depart="504.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.151" type="cav" route="A1W-A1:SSRS" depart="505.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.113" type="cav" route="A2W-A2:R" depart="505.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.150" type="cav" route="A2S-A2:SL" depart="505.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.152" type="cav" route="A1W-A1:SSLR" depart="505.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.111" type="cav" route="A0W-A0:SRSS" depart="506.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.126" type="cav" route="C0N-C0:SSRRSS" depart="506.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.142" type="cav" route="B0N-B0:SSS" depart="506.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.127" type="cav" route="C0N-C0:RSS" depart="506.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.128" type="cav" route="C0N-C0:RR" depart="507.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.118" type="cav" route="C1E-C1:LL" depart="507.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.143" type="cav" route="B0N-B0:RR" depart="508.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.151" type="cav" route="A2S-A2:SSRRSS" depart="509.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.152" type="cav" route="A2S-A2:SSS" depart="509.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.121" type="cav" route="C0E-C0:SLSRS" depart="510.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.122" type="cav" route="C0E-C0:SR" depart="510.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.112" type="cav" route="A0W-A0:L" depart="510.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.129" type="cav" route="C0N-C0:SSS" depart="510.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.114" type="cav" route="A2W-A2:SSS" depart="511.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.153" type="cav" route="A1W-A1:SSRRSS" depart="512.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.130" type="cav" route="C0N-C0:RSS" depart="512.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.113" type="cav" route="A0W-A0:RLSLS" depart="512.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.144" type="cav" route="B0N-B0:SSLS" depart="513.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.114" type="cav" route="A0W-A0:SSL" depart="513.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.119" type="cav" route="C1E-C1:RLSR" depart="514.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.131" type="cav" route="C0N-C0:SSL" depart="515.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.120" type="cav" route="C2S-C2:R" depart="515.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.120" type="cav" route="C1E-C1:RS" depart="515.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.121" type="cav" route="C1E-C1:RS" depart="516.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.115" type="cav" route="A0W-A0:SSS" depart="517.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.121" type="cav" route="C2S-C2:R" depart="517.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.116" type="cav" route="A0W-A0:SSL" depart="517.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.123" type="cav" route="C0E-C0:SSLR" depart="517.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.123" type="cav" route="A0N-A0:SSR" depart="518.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.132" type="cav" route="C0N-C0:SRSRS" depart="519.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.143" type="cav" route="B2S-B2:SSS" depart="519.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.124" type="cav" route="C0E-C0:R" depart="519.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.153" type="cav" route="A2S-A2:L" depart="519.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.117" type="cav" route="A0W-A0:SSS" depart="520.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.144" type="cav" route="B2S-B2:SLS" depart="520.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.154" type="cav" route="A1W-A1:RS" depart="521.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.145" type="cav" route="B2S-B2:SLS" depart="521.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.124" type="cav" route="A0N-A0:R" depart="521.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.146" type="cav" route="B2S-B2:RS" depart="521.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.145" type="cav" route="B0N-B0:SRS" depart="521.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.146" type="cav" route="B0N-B0:LS" depart="522.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.125" type="cav" route="A0N-A0:SSS" depart="522.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.147" type="cav" route="B2S-B2:LS" depart="522.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.115" type="cav" route="A2W-A2:SLSS" depart="523.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.128" type="cav" route="C2E-C2:RSR" depart="523.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.125" type="cav" route="C0E-C0:SSS" depart="524.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.155" type="cav" route="A1W-A1:LS" depart="525.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.122" type="cav" route="C2S-C2:SLRRS" depart="525.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.156" type="cav" route="A1W-A1:RLSR" depart="526.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.126" type="cav" route="C0E-C0:SSS" depart="526.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.129" type="cav" route="C2E-C2:L" depart="526.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.123" type="cav" route="C2S-C2:SR" depart="526.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.157" type="cav" route="A1W-A1:LS" depart="526.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.127" type="cav" route="C0E-C0:SSR" depart="527.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.118" type="cav" route="A0W-A0:L" depart="527.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.124" type="cav" route="C2S-C2:SR" depart="528.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.133" type="cav" route="C0N-C0:L" depart="528.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.134" type="cav" route="C0N-C0:SSS" depart="529.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.122" type="cav" route="C1E-C1:SRS" depart="529.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.135" type="cav" route="C0N-C0:L" depart="529.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.128" type="cav" route="C0E-C0:SSLSS" depart="530.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.126" type="cav" route="A0N-A0:R" depart="530.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.127" type="cav" route="A0N-A0:LSRSL" depart="530.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.154" type="cav" route="A2S-A2:L" depart="530.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.147" type="cav" route="B0N-B0:SSS" depart="532.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.148" type="cav" route="B0N-B0:RR" depart="532.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.155" type="cav" route="A2S-A2:L" depart="532.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.136" type="cav" route="C0N-C0:SSL" depart="532.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.137" type="cav" route="C0N-C0:L" depart="532.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.119" type="cav" route="A0W-A0:SRSLLSS" depart="532.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.129" type="cav" route="C0E-C0:SSLSS" depart="533.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.128" type="cav" route="A0N-A0:LSS" depart="533.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.156" type="cav" route="A2S-A2:SSS" depart="534.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.116" type="cav" route="A2W-A2:SSR" depart="534.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.138" type="cav" route="C0N-C0:SL" depart="535.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.130" type="cav" route="C2E-C2:SSS" depart="536.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.123" type="cav" route="C1E-C1:SLS" depart="537.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.130" type="cav" route="C0E-C0:SSLR" depart="537.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.149" type="cav" route="B0N-B0:SSS" depart="537.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.124" type="cav" route="C1E-C1:SSS" depart="537.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.157" type="cav" route="A2S-A2:SSS" depart="538.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.125" type="cav" route="C1E-C1:SSLS" depart="538.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.150" type="cav" route="B0N-B0:SRS" depart="538.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.148" type="cav" route="B2S-B2:SSS" depart="539.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.117" type="cav" route="A2W-A2:SSS" depart="539.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.125" type="cav" route="C2S-C2:SSS" depart="539.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.158" type="cav" route="A1W-A1:SSS" depart="539.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.126" type="cav" route="C1E-C1:SRLS" depart="540.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.118" type="cav" route="A2W-A2:SR" depart="540.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.126" type="cav" route="C2S-C2:SSS" depart="540.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.127" type="cav" route="C2S-C2:LSRSS" depart="541.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.131" type="cav" route="C2E-C2:RSR" depart="541.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.132" type="cav" route="C2E-C2:L" depart="541.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.158" type="cav" route="A2S-A2:SSS" depart="542.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.128" type="cav" route="C2S-C2:SSR" depart="543.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.159" type="cav" route="A1W-A1:RS" depart="543.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.139" type="cav" route="C0N-C0:RSR" depart="544.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.131" type="cav" route="C0E-C0:LSL" depart="544.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.129" type="cav" route="C2S-C2:SLSLS" depart="544.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.159" type="cav" route="A2S-A2:SSS" depart="544.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.130" type="cav" route="C2S-C2:R" depart="545.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.140" type="cav" route="C0N-C0:RSS" depart="545.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.160" type="cav" route="A2S-A2:L" depart="546.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.133" type="cav" route="C2E-C2:RSLSS" depart="546.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.131" type="cav" route="C2S-C2:SSS" depart="549.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.127" type="cav" route="C1E-C1:SSS" depart="549.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.132" type="cav" route="C2S-C2:LSL" depart="549.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.160" type="cav" route="A1W-A1:RLLSRS" depart="549.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.149" type="cav" route="B2S-B2:SSS" depart="549.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.151" type="cav" route="B0N-B0:SSS" depart="550.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.119" type="cav" route="A2W-A2:SLSS" depart="550.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.120" type="cav" route="A0W-A0:RSR" depart="551.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.150" type="cav" route="B2S-B2:SLS" depart="551.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.151" type="cav" route="B2S-B2:SSS" depart="551.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.161" type="cav" route="A1W-A1:LS" depart="551.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.161" type="cav" route="A2S-A2:SSL" depart="552.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.141" type="cav" route="C0N-C0:SRRLS" depart="552.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.162" type="cav" route="A1W-A1:LS" depart="552.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.142" type="cav" route="C0N-C0:SSS" depart="553.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.152" type="cav" route="B2S-B2:RS" depart="553.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.163" type="cav" route="A1W-A1:RS" depart="554.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.162" type="cav" route="A2S-A2:RSS" depart="554.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.163" type="cav" route="A2S-A2:SSS" depart="555.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.164" type="cav" route="A2S-A2:RSS" depart="555.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.164" type="cav" route="A1W-A1:SRS" depart="555.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.165" type="cav" route="A1W-A1:LS" depart="555.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.143" type="cav" route="C0N-C0:SRSS" depart="556.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.132" type="cav" route="C0E-C0:SSR" depart="556.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.165" type="cav" route="A2S-A2:RLLS" depart="556.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.121" type="cav" route="A0W-A0:SRSS" depart="556.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.133" type="cav" route="C0E-C0:R" depart="556.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.128" type="cav" route="C1E-C1:RLLSS" depart="556.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.134" type="cav" route="C2E-C2:SSS" depart="557.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.134" type="cav" route="C0E-C0:R" depart="557.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.133" type="cav" route="C2S-C2:SSS" depart="557.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.134" type="cav" route="C2S-C2:R" depart="557.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.135" type="cav" route="C2E-C2:SSRSS" depart="557.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.166" type="cav" route="A1W-A1:RS" depart="557.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.144" type="cav" route="C0N-C0:L" depart="558.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.122" type="cav" route="A0W-A0:SRSS" depart="558.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.136" type="cav" route="C2E-C2:L" depart="558.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.120" type="cav" route="A2W-A2:SSS" depart="558.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.167" type="cav" route="A1W-A1:SLRS" depart="558.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.123" type="cav" route="A0W-A0:SSS" depart="559.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.135" type="cav" route="C0E-C0:LSL" depart="559.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.137" type="cav" route="C2E-C2:SL" depart="560.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.153" type="cav" route="B2S-B2:LS" depart="560.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.168" type="cav" route="A1W-A1:RS" depart="560.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.169" type="cav" route="A1W-A1:SLRRSRSL" depart="561.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.154" type="cav" route="B2S-B2:RS" depart="561.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.121" type="cav" route="A2W-A2:R" depart="561.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.138" type="cav" route="C2E-C2:SRSRS" depart="562.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.136" type="cav" route="C0E-C0:LSRSS" depart="562.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.145" type="cav" route="C0N-C0:RSS" depart="563.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.152" type="cav" route="B0N-B0:RLSLSS" depart="563.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.129" type="cav" route="A0N-A0:SSR" depart="563.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.122" type="cav" route="A2W-A2:SLSLS" depart="563.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.137" type="cav" route="C0E-C0:SSS" depart="563.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.170" type="cav" route="A1W-A1:SLS" depart="563.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.130" type="cav" route="A0N-A0:SSR" depart="563.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.129" type="cav" route="C1E-C1:SSLS" depart="564.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.124" type="cav" route="A0W-A0:SSS" depart="564.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.123" type="cav" route="A2W-A2:SSS" depart="566.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.125" type="cav" route="A0W-A0:SSS" depart="566.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.139" type="cav" route="C2E-C2:SSL" depart="566.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.124" type="cav" route="A2W-A2:SSLR" depart="567.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.140" type="cav" route="C2E-C2:L" depart="568.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.131" type="cav" route="A0N-A0:SSS" depart="568.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.126" type="cav" route="A0W-A0:L" depart="569.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.146" type="cav" route="C0N-C0:SL" depart="569.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.138" type="cav" route="C0E-C0:LSS" depart="569.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.139" type="cav" route="C0E-C0:LSS" depart="569.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.166" type="cav" route="A2S-A2:SSS" depart="569.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.171" type="cav" route="A1W-A1:SRS" depart="570.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.140" type="cav" route="C0E-C0:LL" depart="570.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.132" type="cav" route="A0N-A0:SLSLS" depart="570.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.125" type="cav" route="A2W-A2:SSS" depart="572.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.135" type="cav" route="C2S-C2:SSS" depart="572.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.167" type="cav" route="A2S-A2:SRLS" depart="572.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.155" type="cav" route="B2S-B2:SLLR" depart="572.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.130" type="cav" route="C1E-C1:SSLS" depart="573.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.131" type="cav" route="C1E-C1:SRRS" depart="573.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.132" type="cav" route="C1E-C1:SSS" depart="573.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.172" type="cav" route="A1W-A1:LS" depart="573.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.168" type="cav" route="A2S-A2:RR" depart="573.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.169" type="cav" route="A2S-A2:SRLLS" depart="574.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.136" type="cav" route="C2S-C2:LL" depart="574.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.147" type="cav" route="C0N-C0:SL" depart="574.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.133" type="cav" route="A0N-A0:LRSRRL" depart="574.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.126" type="cav" route="A2W-A2:SSLR" depart="575.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.141" type="cav" route="C2E-C2:SL" depart="575.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.148" type="cav" route="C0N-C0:SSS" depart="575.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.173" type="cav" route="A1W-A1:SRS" depart="576.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.141" type="cav" route="C0E-C0:SSS" depart="576.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.137" type="cav" route="C2S-C2:R" depart="576.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.133" type="cav" route="C1E-C1:SLRL" depart="578.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.142" type="cav" route="C2E-C2:RR" depart="578.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.127" type="cav" route="A0W-A0:SRLS" depart="578.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.149" type="cav" route="C0N-C0:SL" depart="578.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.170" type="cav" route="A2S-A2:SSS" depart="578.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.138" type="cav" route="C2S-C2:SSLSLSS" depart="578.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.134" type="cav" route="A0N-A0:SR" depart="579.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.174" type="cav" route="A1W-A1:RLSS" depart="579.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.171" type="cav" route="A2S-A2:SRRS" depart="579.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.172" type="cav" route="A2S-A2:SSL" depart="580.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.153" type="cav" route="B0N-B0:SRLS" depart="580.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.175" type="cav" route="A1W-A1:SSLS" depart="580.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.156" type="cav" route="B2S-B2:SSRS" depart="581.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.143" type="cav" route="C2E-C2:SSRSS" depart="581.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.157" type="cav" route="B2S-B2:RS" depart="581.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.134" type="cav" route="C1E-C1:SRLS" depart="581.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.173" type="cav" route="A2S-A2:RSLR" depart="582.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.135" type="cav" route="A0N-A0:SSLSS" depart="582.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.135" type="cav" route="C1E-C1:SSRS" depart="582.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.136" type="cav" route="A0N-A0:SLSS" depart="583.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.154" type="cav" route="B0N-B0:SLS" depart="583.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.139" type="cav" route="C2S-C2:LSRSS" depart="583.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.155" type="cav" route="B0N-B0:LS" depart="584.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.174" type="cav" route="A2S-A2:SSL" depart="584.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.176" type="cav" route="A1W-A1:SSS" depart="584.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.156" type="cav" route="B0N-B0:SSLS" depart="585.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.158" type="cav" route="B2S-B2:SSS" depart="587.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.142" type="cav" route="C0E-C0:SLSLR" depart="587.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.150" type="cav" route="C0N-C0:L" depart="587.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.159" type="cav" route="B2S-B2:SLLS" depart="588.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.144" type="cav" route="C2E-C2:SL" depart="588.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.143" type="cav" route="C0E-C0:LSRSS" depart="588.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.177" type="cav" route="A1W-A1:SSS" depart="589.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.144" type="cav" route="C0E-C0:SR" depart="590.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.128" type="cav" route="A0W-A0:SRSRRL" depart="590.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.175" type="cav" route="A2S-A2:SRRS" depart="590.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.137" type="cav" route="A0N-A0:R" depart="591.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.176" type="cav" route="A2S-A2:SSS" depart="591.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.177" type="cav" route="A2S-A2:L" depart="591.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.157" type="cav" route="B0N-B0:SSS" depart="592.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.151" type="cav" route="C0N-C0:SL" depart="592.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.127" type="cav" route="A2W-A2:R" depart="592.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.160" type="cav" route="B2S-B2:LRRLLS" depart="593.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.128" type="cav" route="A2W-A2:SSS" depart="593.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.129" type="cav" route="A0W-A0:RSS" depart="594.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.145" type="cav" route="C2E-C2:SSS" depart="594.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.129" type="cav" route="A2W-A2:SSS" depart="595.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.138" type="cav" route="A0N-A0:LSS" depart="595.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.136" type="cav" route="C1E-C1:SSLS" depart="595.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.137" type="cav" route="C1E-C1:SLLR" depart="595.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.146" type="cav" route="C2E-C2:SRSS" depart="596.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.139" type="cav" route="A0N-A0:SSR" depart="596.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.130" type="cav" route="A0W-A0:SSS" depart="598.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.147" type="cav" route="C2E-C2:SSS" depart="599.77" departLane="1" departPos="base" departSpeed="max" />
</routes>