<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRRLS" edges="A0N-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0N-A0:LRSRL" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0N-A0:LRSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRRLS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSRSL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:LSRSS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:SLLS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SLRLS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SLRRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:SLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:SLSRL" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:SLSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLLSRS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:SSLR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0N-A0:SSLSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A0N-A0:SSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLLS" edges="A0W-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0W-A0:RLRLS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RLSRS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:RLSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLLSRS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0W-A0:RSLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:SRRLS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSLS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0W-A0:SSRRLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSRRSLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SSRRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRRSS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:LRSL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:LRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLSR" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:SRRS" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SRS" edges="A1W-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:SSLLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A1W-A1:SSLLSS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SSLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A1W-A1:SSLS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SSRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SSRRSS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SSRS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:SSS" edges="A1W-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:L" edges="A2S-A2 A2-A2W" />
  <route id="A2S-A2:RLRLLSR" edges="A2S-A2 A2-B2 B2-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SRRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSLS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:SRSRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A2S-A2:SRSRRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:LRSRS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:LRSS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRRL" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A2W-A2:SLSLR" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRL" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRSRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:LRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLRL" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:SLRS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="B0N-B0:SSRRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRL" edges="B2S-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B2S-B2:LRRSS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:LRSRL" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="B2S-B2:LRSRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLSS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:RLR" edges="B2S-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B2S-B2:RLSLLRRS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:RLSR" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="B2S-B2:RLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLR" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLLSS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SRRL" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="B2S-B2:SSLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SSRRSS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRRS" edges="C0E-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LRSLR" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C0E-C0:LRSRL" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0E-C0:LRSRRL" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C0E-C0:LRSRS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLRS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:SLSRL" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="C0E-C0:SLSRRL" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C0E-C0:SLSRS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSLLRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLSS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSLR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SRRS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SRSLS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0N-C0:SSRRLLS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SSRSL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0N-C0:SSRSRRLS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRL" edges="C1E-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C1E-C1:LRSL" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLSLSLLLS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLRRSS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SLRS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLLSS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SRLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRS" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLLSS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLLRL" edges="C2E-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:RLLS" edges="C2E-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2E-C2:RLRS" edges="C2E-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:RLSLS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSLSLSLR" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C2E-C2:RSLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLRRSS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRLRS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SRLS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:SRRLS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SRRS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SRSLS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:SRSRL" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRRSLS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRLS" edges="C2S-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:LRRLS" edges="C2S-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2S-C2:LRRS" edges="C2S-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LRSLLSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:LRSLS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:LRSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSRRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LSRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:SLLS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:SLSLS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:LS" depart="0.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:SR" depart="0.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:SSL" depart="1.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:R" depart="1.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:LS" depart="1.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:SSS" depart="1.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:SLS" depart="1.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:SRRS" depart="1.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:SLSLS" depart="1.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:SRLS" depart="1.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:L" depart="2.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:SRS" depart="3.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:RSR" depart="3.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:SR" depart="4.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:R" depart="4.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:SSS" depart="5.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SSS" depart="5.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:RSLR" depart="6.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SRS" depart="7.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:SSS" depart="8.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:SSS" depart="8.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:L" depart="8.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:SSRL" depart="8.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:SSS" depart="9.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:SSLLRS" depart="10.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SSS" depart="10.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SLS" depart="10.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:SR" depart="10.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:LSL" depart="11.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:SSL" depart="13.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:LL" depart="13.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:SSS" depart="13.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:R" depart="14.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:SSRRLS" depart="14.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:RSS" depart="15.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:SSRRSS" depart="16.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:L" depart="16.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:RSS" depart="17.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:LRLLS" depart="17.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:SSS" depart="17.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:SSS" depart="18.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:R" depart="19.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:SSS" depart="19.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:LL" depart="19.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:SRLS" depart="19.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:L" depart="20.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:SSR" depart="21.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:LRSRL" depart="21.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:SSS" depart="21.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:LS" depart="23.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:SSS" depart="24.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:SSS" depart="24.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:SSS" depart="24.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:SSS" depart="26.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:L" depart="26.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:L" depart="26.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:SSR" depart="27.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:SSS" depart="28.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:SSS" depart="30.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:LSRSS" depart="30.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:RS" depart="30.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:LSS" depart="31.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:SSRL" depart="31.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:R" depart="31.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:SSR" depart="32.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:R" depart="32.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:SRS" depart="33.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:SSS" depart="33.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:SSS" depart="33.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:LL" depart="34.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:SSS" depart="34.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:R" depart="34.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:SSS" depart="35.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:RLR" depart="36.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:SSLS" depart="36.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:SSS" depart="37.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:SSRL" depart="37.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:LSS" depart="37.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:SR" depart="37.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:SSS" depart="37.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:R" depart="38.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:SSS" depart="38.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:RSLSS" depart="39.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:SSS" depart="41.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:SLRS" depart="41.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:SSS" depart="41.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:RLSRS" depart="42.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:LL" depart="42.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:LS" depart="43.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:LRRSS" depart="43.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:SSS" depart="43.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:SSS" depart="45.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:RR" depart="46.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:R" depart="46.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:R" depart="48.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SSS" depart="48.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:LS" depart="48.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:SRS" depart="49.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:SRS" depart="51.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:SSLLR" depart="52.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:R" depart="52.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:SLS" depart="52.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:RS" depart="52.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:SR" depart="52.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:LRLS" depart="52.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:RSLSS" depart="54.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:RLSS" depart="54.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:SSS" depart="55.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:LS" depart="55.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:LL" depart="56.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:RSLSLSLR" depart="57.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:RLRS" depart="57.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:SSLSS" depart="57.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:SSS" depart="58.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:SR" depart="58.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:LRSRL" depart="58.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:RS" depart="59.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:R" depart="59.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:SR" depart="62.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:LL" depart="62.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:SSS" depart="62.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:SSS" depart="62.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:LRSL" depart="63.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:RSS" depart="63.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:LRSRRL" depart="64.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:SSRSL" depart="64.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:SSS" depart="64.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:RSR" depart="65.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:SSS" depart="65.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:RR" depart="65.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:L" depart="66.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:LRRLS" depart="66.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:SSS" depart="67.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:RLSS" depart="67.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:LSS" depart="67.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:R" depart="67.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:SSS" depart="67.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:SSRSS" depart="68.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:SSS" depart="69.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:SR" depart="70.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:SSRSS" depart="70.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:SLSS" depart="70.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:LS" depart="71.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:R" depart="71.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:SSS" depart="71.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:R" depart="72.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:SSRRL" depart="72.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:SL" depart="72.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:SSS" depart="73.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:SRS" depart="73.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:LRSS" depart="74.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:R" depart="74.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:SSRS" depart="75.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:SRRS" depart="76.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:L" depart="76.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:SL" depart="76.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:SSR" depart="77.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:SSLSS" depart="78.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:SL" depart="78.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SLS" depart="79.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:SL" depart="79.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:SSRS" depart="79.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:LS" depart="80.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:RS" depart="80.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SSS" depart="80.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:SR" depart="81.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:LRSRS" depart="81.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:SRS" depart="82.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:R" depart="83.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:SSLS" depart="84.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:SSRS" depart="85.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:SSL" depart="87.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:SL" depart="87.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:LL" depart="87.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:SSS" depart="88.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:SL" depart="88.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:SR" depart="89.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:SSS" depart="89.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:R" depart="90.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:RLSS" depart="90.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:LS" depart="90.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:R" depart="91.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:SRS" depart="91.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:SRRS" depart="91.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:RR" depart="92.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:LRSS" depart="92.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:SSS" depart="92.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:SL" depart="93.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:RSS" depart="93.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:SSR" depart="93.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:SSRL" depart="93.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:SRLS" depart="94.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:LL" depart="94.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:SLS" depart="95.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:R" depart="95.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:RSLSS" depart="96.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:SR" depart="96.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:SL" depart="96.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:SSS" depart="97.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:SSRS" depart="97.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:SLSS" depart="98.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:SSS" depart="98.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:SLS" depart="98.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:LSS" depart="98.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:LRRSS" depart="99.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:SL" depart="99.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:SSS" depart="100.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:SSR" depart="100.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:SSS" depart="100.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:L" depart="100.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:SSRS" depart="101.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:SSLR" depart="101.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:SSS" depart="102.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:SSLLR" depart="102.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:RR" depart="102.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:SSS" depart="102.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:SLS" depart="104.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:LL" depart="105.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:SLRS" depart="106.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:SSS" depart="106.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:SL" depart="106.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:SSS" depart="106.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:LS" depart="107.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:R" depart="109.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:SLRS" depart="109.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:RLSR" depart="109.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:L" depart="110.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:LSL" depart="110.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:SSRSL" depart="110.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:LSL" depart="111.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:SSS" depart="111.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:LS" depart="111.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:LL" depart="111.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:RR" depart="111.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:SLSS" depart="112.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:RLRLLSR" depart="112.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:R" depart="112.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:LL" depart="112.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:SSS" depart="112.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:LSS" depart="112.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:SLSS" depart="113.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SSS" depart="113.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:SSR" depart="114.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:SSS" depart="115.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:LSL" depart="115.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:SR" depart="116.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:SSR" depart="116.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:SSR" depart="117.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:SLLS" depart="119.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SSRS" depart="119.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:SRSS" depart="119.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:SSS" depart="119.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:SSS" depart="119.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:SRLRRSS" depart="120.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:SSS" depart="121.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:LRSRS" depart="121.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:SRSRL" depart="122.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:SLRL" depart="123.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:SSS" depart="124.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:SSS" depart="125.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:SSR" depart="126.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:LL" depart="126.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:L" depart="126.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:SRS" depart="127.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:RLSS" depart="127.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:RS" depart="129.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:LL" depart="129.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:SSS" depart="130.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:SSRRLLS" depart="130.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:LS" depart="131.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:SSS" depart="131.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:SSS" depart="132.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:L" depart="134.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:SSR" depart="136.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:R" depart="137.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:R" depart="138.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:SLRS" depart="139.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:SSS" depart="139.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:LSRSS" depart="141.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:SSLR" depart="142.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:SR" depart="142.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:L" depart="142.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:SRLS" depart="143.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:L" depart="144.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:SSLR" depart="144.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:SSLLSRS" depart="145.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:SR" depart="145.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:SSS" depart="146.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:SLRS" depart="147.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:SSS" depart="148.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:SSRRSS" depart="148.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:LL" depart="150.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:SLS" depart="150.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:SSLS" depart="151.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:SR" depart="151.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:LS" depart="151.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:SLLS" depart="151.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:RR" depart="151.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:SSS" depart="152.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SSS" depart="152.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:SRLRS" depart="152.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:SRSS" depart="153.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:LL" depart="153.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:SSS" depart="153.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:RSS" depart="153.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:SSS" depart="154.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:SLLS" depart="154.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:SSS" depart="154.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:RLLS" depart="154.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:SSL" depart="155.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:LSS" depart="155.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:SSRL" depart="156.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:SSLSLLRS" depart="156.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:L" depart="156.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:SRRLS" depart="157.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:SSRSL" depart="157.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:SSR" depart="158.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:SLS" depart="158.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:SLLS" depart="159.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:RS" depart="161.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:R" depart="161.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:SRRS" depart="162.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:SR" depart="163.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:SSS" depart="164.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:SSRL" depart="165.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:SSL" depart="165.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:LL" depart="165.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:SLRS" depart="167.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:SL" depart="167.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:SLLRS" depart="167.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:RSS" depart="167.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:SSR" depart="169.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:R" depart="169.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:SRS" depart="169.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:LSRRSS" depart="169.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:LRSLR" depart="170.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:LRSLS" depart="170.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:LS" depart="171.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:SLSS" depart="173.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:RLSS" depart="173.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:SSS" depart="174.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:LSL" depart="175.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:SSS" depart="175.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:LSS" depart="176.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:SR" depart="176.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:SSL" depart="177.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:RS" depart="178.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:RS" depart="178.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:RR" depart="178.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:SSR" depart="178.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:SSLS" depart="179.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:SRRS" depart="179.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:SSS" depart="179.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:L" depart="181.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:SSLS" depart="181.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:SLSRRL" depart="182.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:R" depart="183.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:SSS" depart="183.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:R" depart="183.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:L" depart="183.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:LRRS" depart="183.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:SLS" depart="184.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:SLLR" depart="184.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:SRS" depart="185.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:SRSS" depart="185.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:SSL" depart="186.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:SR" depart="186.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:SLLS" depart="186.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SRSS" depart="186.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:SSS" depart="187.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:RS" depart="187.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:SSS" depart="187.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:LRSS" depart="188.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:SSR" depart="188.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:R" depart="189.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:SSS" depart="190.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:RLSR" depart="192.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:SSR" depart="192.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:SRSLS" depart="192.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:L" depart="192.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:LSS" depart="192.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:SSLLSS" depart="193.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:SRSLS" depart="193.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:R" depart="194.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:SLSRS" depart="196.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:R" depart="196.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:SSS" depart="196.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:SSL" depart="197.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:SSLS" depart="198.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:LSS" depart="198.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:SRLR" depart="198.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:SL" depart="199.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:R" depart="199.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:RS" depart="199.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:SSS" depart="199.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:SSLS" depart="199.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:LS" depart="200.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:L" depart="200.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:SSLS" depart="202.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:SSR" depart="204.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:RSS" depart="204.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:SLSLS" depart="204.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:RS" depart="205.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:SLS" depart="205.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:R" depart="205.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:RLLRL" depart="206.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:L" depart="206.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SRLRS" depart="207.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:SR" depart="207.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:SSL" depart="207.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:SR" depart="207.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SSS" depart="209.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SSS" depart="209.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:R" depart="209.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:RSS" depart="209.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:LS" depart="210.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:SSS" depart="210.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:L" depart="211.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:R" depart="212.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:SSS" depart="212.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:LSS" depart="212.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:L" depart="213.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:R" depart="213.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:SLRS" depart="213.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:SL" depart="214.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:SLSRS" depart="215.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:SSR" depart="216.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:SSLS" depart="216.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:SSS" depart="217.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:SSS" depart="217.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:SSS" depart="217.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:RR" depart="218.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:SSS" depart="218.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:SLS" depart="219.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:R" depart="219.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:SSS" depart="219.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:R" depart="219.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:SR" depart="220.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:SLS" depart="220.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:LS" depart="220.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:SRSS" depart="220.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:LS" depart="221.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:RLSS" depart="221.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:RR" depart="222.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:LS" depart="227.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:SSS" depart="227.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:SSLLSS" depart="228.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:SSS" depart="228.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SSL" depart="228.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:SRSS" depart="229.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:RR" depart="229.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:SLRS" depart="230.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:LRSRSS" depart="232.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:SRRS" depart="233.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:SSS" depart="233.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:SSS" depart="234.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:SRLS" depart="234.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:SRS" depart="234.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:SSLSR" depart="235.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:SSRSL" depart="237.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:L" depart="237.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:R" depart="237.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:SSR" depart="237.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:SSS" depart="238.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:SL" depart="239.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:SR" depart="241.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SSS" depart="241.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:RR" depart="241.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:SSS" depart="242.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:SSLLR" depart="243.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:SSS" depart="244.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:LRSRRL" depart="245.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:RLSLS" depart="245.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:R" depart="246.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:SLS" depart="246.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:LL" depart="246.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:SLS" depart="247.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:SLRS" depart="247.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:SSRRSLS" depart="248.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:SSLSS" depart="248.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:RLSS" depart="248.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:SLRRL" depart="249.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:LRSS" depart="249.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SRLS" depart="249.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:SLSS" depart="249.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:SSRL" depart="250.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:SSS" depart="251.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:SLSS" depart="251.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:LL" depart="252.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:SSLS" depart="253.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:SL" depart="254.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:SSS" depart="254.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:SLLS" depart="255.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:L" depart="255.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SRS" depart="256.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:R" depart="256.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:SL" depart="258.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:SSS" depart="258.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:SSS" depart="259.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:SSS" depart="261.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:SLRRSS" depart="263.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:L" depart="263.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:SSR" depart="263.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:SRSS" depart="263.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:SR" depart="264.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:R" depart="264.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:SSS" depart="264.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:L" depart="264.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:L" depart="265.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:L" depart="265.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:SR" depart="266.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:LS" depart="266.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:R" depart="267.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:SRS" depart="268.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:SSS" depart="268.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:SL" depart="268.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:SSRRSS" depart="268.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:SSRRLLS" depart="269.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:L" depart="269.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:SLRS" depart="269.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:L" depart="269.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:R" depart="269.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:SSS" depart="269.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:LL" depart="270.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:R" depart="270.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:SRSS" depart="271.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:R" depart="272.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:L" depart="272.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:SSS" depart="272.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:SL" depart="273.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:SL" depart="274.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:LS" depart="275.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:RR" depart="275.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:SSR" depart="275.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:SSL" depart="276.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:RS" depart="276.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:SSS" depart="276.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SR" depart="278.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:L" depart="278.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:RSS" depart="278.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:RS" depart="278.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:R" depart="279.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:SSS" depart="279.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:RS" depart="281.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:L" depart="281.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:R" depart="282.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:SSS" depart="282.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:LRSL" depart="282.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:LL" depart="282.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:R" depart="283.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:SSLS" depart="283.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:SSRS" depart="283.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:LRSRS" depart="283.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SR" depart="284.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:SSS" depart="284.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:SSS" depart="285.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:R" depart="285.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:R" depart="285.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:SRS" depart="285.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:SSS" depart="286.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:LL" depart="286.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:SSR" depart="286.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:RLSS" depart="286.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:SRS" depart="287.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:SLLS" depart="287.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:R" depart="288.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:LSS" depart="288.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:LSS" depart="288.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:L" depart="289.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:LS" depart="290.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:SRSRS" depart="290.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:LSL" depart="292.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:SSLS" depart="292.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SSS" depart="292.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SSRSRRLS" depart="292.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:R" depart="292.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:SLLS" depart="293.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:SSRS" depart="293.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:SRRLS" depart="294.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:LSS" depart="294.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:SSLLSS" depart="294.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SLSS" depart="295.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:SLRS" depart="296.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:SSS" depart="296.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:SSS" depart="297.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:LS" depart="297.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:SLLRS" depart="297.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:LSS" depart="298.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:SL" depart="298.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:SLRS" depart="298.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:RSR" depart="298.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:SSS" depart="299.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:LSS" depart="300.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:LL" depart="301.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:RR" depart="301.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:SL" depart="301.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:RSS" depart="301.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:RS" depart="302.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:RS" depart="302.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:SSS" depart="304.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:SSS" depart="304.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:LS" depart="304.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:SSS" depart="305.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:SLLRS" depart="306.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:SSS" depart="306.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:SL" depart="307.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:RLLS" depart="308.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:SSS" depart="308.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:LS" depart="308.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:SLSLR" depart="308.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:R" depart="308.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:SL" depart="309.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:LRL" depart="309.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:RS" depart="309.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:SR" depart="310.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:RLSS" depart="310.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:SSS" depart="310.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:SSS" depart="311.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:RLSR" depart="311.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:SSS" depart="312.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:SRSRS" depart="312.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SSS" depart="314.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:SSLR" depart="316.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:RLLSS" depart="318.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:SSRS" depart="318.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:LS" depart="319.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:SSS" depart="320.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:LS" depart="320.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:SSS" depart="320.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:SSL" depart="321.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:SSS" depart="321.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:L" depart="321.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:SSS" depart="322.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:SSR" depart="322.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:SSRS" depart="323.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:SR" depart="323.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:SRRS" depart="323.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SSS" depart="323.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:SLSS" depart="324.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:L" depart="325.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:RLSLSLLLS" depart="325.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:SSLS" depart="326.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:RR" depart="326.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:SLLS" depart="327.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:SLSS" depart="328.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SSS" depart="329.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:R" depart="330.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:L" depart="330.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:SLLS" depart="331.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:SSS" depart="331.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:SSS" depart="331.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:SLS" depart="332.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:SSS" depart="332.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:SSRSL" depart="332.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:SSL" depart="332.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:SSRS" depart="334.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:R" depart="334.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:SSS" depart="334.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:LRSRSS" depart="335.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:RSS" depart="335.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:LS" depart="335.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:SSS" depart="335.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:SSR" depart="335.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:SSS" depart="336.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:LRRS" depart="336.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:SSRSS" depart="337.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:LL" depart="337.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:LSL" depart="337.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:SR" depart="337.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:SSS" depart="338.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:SSS" depart="338.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:LL" depart="339.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:R" depart="339.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:RSS" depart="340.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:L" depart="340.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:SRRL" depart="340.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SSR" depart="340.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:SSS" depart="341.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:SR" depart="342.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:SSLR" depart="342.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:SSS" depart="343.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:LSL" depart="343.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:SL" depart="343.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:SR" depart="344.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:L" depart="346.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:R" depart="346.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:SSS" depart="347.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:SR" depart="347.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:R" depart="347.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:R" depart="349.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:SRSS" depart="349.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:SSS" depart="349.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:L" depart="350.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:LSS" depart="350.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:LL" depart="350.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:SSS" depart="350.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:LS" depart="351.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:SSS" depart="351.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:SSS" depart="352.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:LRRSS" depart="352.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:RR" depart="352.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:RSS" depart="352.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:LL" depart="352.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:L" depart="353.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:SL" depart="353.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:SSS" depart="354.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:RR" depart="354.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:R" depart="354.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:SL" depart="355.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:SSS" depart="355.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:SSLLR" depart="356.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:SSS" depart="356.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:SSS" depart="356.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:RSS" depart="357.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:RLLS" depart="357.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:SRSS" depart="357.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:LL" depart="358.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:SSLSS" depart="358.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:R" depart="359.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:SRSLS" depart="359.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:SSS" depart="359.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:SSS" depart="360.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:L" depart="361.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:RR" depart="361.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:L" depart="362.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:SSS" depart="362.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:SL" depart="364.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:SLS" depart="364.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:RR" depart="365.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:SSRL" depart="365.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:L" depart="365.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:SSS" depart="365.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:L" depart="365.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:SR" depart="367.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:SSS" depart="368.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:LSS" depart="368.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:SSS" depart="368.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:SSS" depart="369.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:LSL" depart="369.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:RS" depart="370.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:SLS" depart="370.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:SLS" depart="372.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:R" depart="372.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:SRSRS" depart="373.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:SRLS" depart="373.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:R" depart="374.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:SRLLSS" depart="374.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:SSS" depart="375.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:SR" depart="376.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:SRRL" depart="376.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:SLS" depart="378.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:SSS" depart="379.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:RSLLSRS" depart="379.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:R" depart="379.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:SSS" depart="380.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:SLLS" depart="381.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:LS" depart="381.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:SL" depart="381.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:LS" depart="383.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:SR" depart="383.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:R" depart="383.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:SSS" depart="383.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:LSL" depart="384.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:SLSLS" depart="384.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:SSL" depart="385.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:SSR" depart="385.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:SLS" depart="386.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:RR" depart="386.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:RS" depart="387.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:SL" depart="387.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:SSL" depart="389.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:SSRSS" depart="389.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:SRRS" depart="389.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:RS" depart="389.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:SSS" depart="390.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:SSL" depart="391.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:SSS" depart="392.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:R" depart="393.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:SSS" depart="393.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:LL" depart="393.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:RS" depart="394.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:RR" depart="394.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:LSRRLS" depart="395.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:SSR" depart="395.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:R" depart="395.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSRSS" depart="395.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:SSS" depart="396.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:RR" depart="396.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:SR" depart="397.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:SRRS" depart="397.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:R" depart="400.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:RSS" depart="400.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:RSS" depart="401.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:SSS" depart="401.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:SRLS" depart="401.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:SRSS" depart="402.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:R" depart="402.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:R" depart="403.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:LS" depart="403.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:SLSS" depart="403.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:L" depart="403.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:SSLR" depart="403.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:SSR" depart="404.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:SSS" depart="404.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:SL" depart="405.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:SL" depart="405.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:SLLS" depart="405.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:RR" depart="406.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:L" depart="407.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:RS" depart="408.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:SR" depart="408.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:SSLLR" depart="409.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:R" depart="410.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:R" depart="410.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:SSL" depart="410.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:R" depart="410.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:R" depart="410.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:SSS" depart="411.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:LRSS" depart="411.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:LS" depart="412.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:SSLS" depart="413.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:SSLSS" depart="414.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:SRRS" depart="414.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:L" depart="414.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:SLS" depart="416.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SSS" depart="418.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:SR" depart="420.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:LS" depart="420.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:RSS" depart="421.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:L" depart="421.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:LRSLLSS" depart="422.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:RR" depart="423.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:SSS" depart="424.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:SSS" depart="424.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:R" depart="424.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:RR" depart="425.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSL" depart="426.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:SSS" depart="426.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:SLLS" depart="426.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:LSRSL" depart="426.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:SRS" depart="427.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:SSS" depart="427.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:SL" depart="427.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:LL" depart="428.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:SSS" depart="428.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:SSS" depart="428.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:R" depart="428.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:LSL" depart="428.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:RLSS" depart="429.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:RR" depart="429.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:SSLSS" depart="430.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:SSS" depart="431.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:SR" depart="432.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:RSS" depart="432.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:LSS" depart="433.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:RS" depart="433.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:LSS" depart="434.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:RS" depart="434.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:SRSRS" depart="434.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:SLRRS" depart="434.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:SRS" depart="434.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:RS" depart="434.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:SRRS" depart="435.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:SL" depart="435.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:SSS" depart="437.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:SL" depart="437.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:LSS" depart="437.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SRS" depart="437.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.82" type="cav" route="C0E-C0:LSS" depart="438.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:SL" depart="438.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:RS" depart="438.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.83" type="cav" route="C0E-C0:SSS" depart="438.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SSS" depart="439.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:SSL" depart="440.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:SSS" depart="441.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:SSS" depart="442.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:R" depart="443.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSS" depart="443.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:SRRS" depart="444.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:RS" depart="444.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:SSRSS" depart="445.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:SSR" depart="446.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:SSL" depart="446.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:SRS" depart="447.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:RS" depart="447.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:LL" depart="447.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:RR" depart="447.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.84" type="cav" route="C0E-C0:SR" depart="447.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:SSS" depart="447.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:SSS" depart="447.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:LL" depart="447.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:SSS" depart="448.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.85" type="cav" route="C0E-C0:R" depart="449.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:LL" depart="450.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:SSS" depart="450.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:RS" depart="451.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:L" depart="452.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:SSS" depart="453.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:SR" depart="454.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:R" depart="454.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:SSS" depart="455.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:L" depart="455.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:RSR" depart="455.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:SRS" depart="455.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:SSS" depart="456.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:SLS" depart="456.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:LL" depart="457.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:RSS" depart="457.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:SSLS" depart="459.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:RS" depart="460.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:SSLLSS" depart="461.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:R" depart="461.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:SLSRS" depart="461.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:SSS" depart="461.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:SSRRSS" depart="462.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:LSS" depart="462.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:SSS" depart="462.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:SLSS" depart="463.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:L" depart="463.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:RSR" depart="463.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:SR" depart="463.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.84" type="cav" route="B2S-B2:SSS" depart="464.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.86" type="cav" route="C0E-C0:LSS" depart="465.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:SSS" depart="465.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:SSRSS" depart="466.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.87" type="cav" route="C0E-C0:R" depart="466.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:SSS" depart="466.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:SSRS" depart="467.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.85" type="cav" route="B2S-B2:SSRS" depart="468.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:RS" depart="468.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:SSS" depart="468.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:LSS" depart="468.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:SRLS" depart="468.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:LL" depart="469.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:RSS" depart="469.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:SL" depart="469.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:SLS" depart="469.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:R" depart="470.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:R" depart="470.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:R" depart="470.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:SSR" depart="470.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.86" type="cav" route="B2S-B2:RS" depart="470.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.88" type="cav" route="C0E-C0:R" depart="470.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:RLSLS" depart="471.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.87" type="cav" route="B2S-B2:SSLLR" depart="471.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.89" type="cav" route="C0E-C0:SSLSS" depart="473.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.90" type="cav" route="C0E-C0:SSS" depart="473.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:R" depart="474.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:RS" depart="474.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:RR" depart="475.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:R" depart="475.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:SL" depart="475.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.88" type="cav" route="B2S-B2:SSS" depart="475.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.91" type="cav" route="C0E-C0:LRSS" depart="475.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:LL" depart="475.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:L" depart="477.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:R" depart="477.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:LRSS" depart="477.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.92" type="cav" route="A0N-A0:SSS" depart="479.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:R" depart="481.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:SR" depart="481.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SL" depart="482.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.93" type="cav" route="A0N-A0:SSS" depart="482.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.94" type="cav" route="A0N-A0:SLRLS" depart="483.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:SRLS" depart="483.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:LL" depart="484.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:SSR" depart="485.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:SSS" depart="485.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:SLSLS" depart="486.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:RR" depart="487.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:SLSS" depart="487.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:LSL" depart="487.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.92" type="cav" route="C0E-C0:LSS" depart="488.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.89" type="cav" route="B2S-B2:SRS" depart="488.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:SLS" depart="489.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:SL" depart="489.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:L" depart="490.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:SSL" depart="490.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:SR" depart="491.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:RR" depart="492.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.95" type="cav" route="A0N-A0:LSL" depart="492.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:RS" depart="493.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:L" depart="493.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.93" type="cav" route="C0E-C0:SSS" depart="493.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:RSS" depart="494.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:SR" depart="494.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:RSS" depart="494.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.94" type="cav" route="C0E-C0:SSS" depart="495.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:R" depart="495.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:LSS" depart="496.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SL" depart="497.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:SSRS" depart="497.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:RLSR" depart="498.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:LRSS" depart="498.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.90" type="cav" route="B2S-B2:SLLS" depart="498.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.96" type="cav" route="A0N-A0:SSS" depart="499.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:SRRS" depart="499.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:RSS" depart="499.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:RSS" depart="499.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.97" type="cav" route="A0N-A0:SSS" depart="499.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:RS" depart="499.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.91" type="cav" route="B2S-B2:RR" depart="500.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:L" depart="500.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:SSRS" depart="501.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.98" type="cav" route="A0N-A0:SSLSR" depart="501.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:SSS" depart="501.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.92" type="cav" route="B2S-B2:LRL" depart="501.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.99" type="cav" route="A0N-A0:SSS" depart="502.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:RR" depart="502.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:SL" depart="503.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:RLSS" depart="503.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:SSL" depart="504.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.93" type="cav" route="B2S-B2:LL" depart="504.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:LSL" depart="504.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:RS" depart="504.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:RSS" depart="505.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:SRSS" depart="505.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:L" depart="505.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:SRSRRL" depart="508.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:RS" depart="509.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:SLSS" depart="509.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:SL" depart="509.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:SSRS" depart="509.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:SSRRSS" depart="509.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:SSS" depart="510.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.95" type="cav" route="C0E-C0:SSS" depart="510.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:SSRL" depart="511.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:LS" depart="513.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:SSS" depart="513.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:SSL" depart="513.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:SSS" depart="513.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:LSS" depart="514.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SSS" depart="514.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.96" type="cav" route="C0E-C0:R" depart="514.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.97" type="cav" route="C0E-C0:SSS" depart="514.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:L" depart="515.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.100" type="cav" route="A0N-A0:SR" depart="515.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:SSS" depart="516.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:SSL" depart="517.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.98" type="cav" route="C0E-C0:SLSRL" depart="518.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:SSR" depart="520.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:LRSS" depart="521.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:L" depart="521.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:SSS" depart="522.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:L" depart="523.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:SSRSS" depart="523.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:SL" depart="524.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:R" depart="524.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:L" depart="524.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:SSS" depart="525.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:LL" depart="525.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:SSS" depart="525.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:SSS" depart="525.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:L" depart="526.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:SSRS" depart="526.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:LS" depart="526.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:SSLLSS" depart="526.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.99" type="cav" route="C0E-C0:SSR" depart="527.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.101" type="cav" route="A0N-A0:LSRSS" depart="527.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:L" depart="528.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:SRRS" depart="528.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:SR" depart="529.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.94" type="cav" route="B2S-B2:SLS" depart="529.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:SSLS" depart="530.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:RSS" depart="530.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.102" type="cav" route="A0N-A0:SSR" depart="530.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:SRLS" depart="531.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.95" type="cav" route="B2S-B2:SSLLR" depart="531.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.103" type="cav" route="A0N-A0:SSR" depart="531.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:L" depart="532.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:LRL" depart="533.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.100" type="cav" route="C0E-C0:SLSS" depart="536.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:SRRLS" depart="536.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:SSS" depart="536.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:RS" depart="536.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:SRSS" depart="536.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:SL" depart="537.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:SSLS" depart="537.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:SSS" depart="537.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:SRRS" depart="537.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.96" type="cav" route="B2S-B2:SSS" depart="538.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:SSRSS" depart="539.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:SSS" depart="540.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.101" type="cav" route="C0E-C0:LL" depart="540.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.104" type="cav" route="A0N-A0:SSS" depart="541.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:SLS" depart="541.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:RSS" depart="542.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:SSS" depart="542.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:LS" depart="542.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:LS" depart="543.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:SSS" depart="543.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:SLSS" depart="544.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:L" depart="545.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:SSR" depart="545.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:SRSLS" depart="545.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.88" type="cav" route="A2S-A2:SSS" depart="545.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:SSS" depart="545.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:LRRLS" depart="546.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:SRLS" depart="546.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:SSS" depart="546.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:RSS" depart="546.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:SSS" depart="546.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:SSS" depart="547.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.89" type="cav" route="A2S-A2:L" depart="548.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:LS" depart="548.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.105" type="cav" route="A0N-A0:LSS" depart="548.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:SL" depart="548.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:SSLR" depart="548.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.102" type="cav" route="C0E-C0:R" depart="549.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.97" type="cav" route="B2S-B2:SSLS" depart="549.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:R" depart="549.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:L" depart="550.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.96" type="cav" route="C2S-C2:SSS" depart="551.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:RR" depart="552.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.90" type="cav" route="A2S-A2:SSS" depart="552.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.91" type="cav" route="A2S-A2:SRLS" depart="553.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:RR" depart="553.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:L" depart="553.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:SRRS" depart="554.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:RSS" depart="554.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:L" depart="554.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:SRRLS" depart="555.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.81" type="cav" route="A0W-A0:RLRLS" depart="555.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.97" type="cav" route="C2S-C2:SSS" depart="558.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.98" type="cav" route="C2S-C2:LSS" depart="558.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:SLSRL" depart="558.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:SLS" depart="559.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.99" type="cav" route="C2S-C2:LSRSS" depart="559.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.82" type="cav" route="A0W-A0:SSS" depart="559.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:LL" depart="560.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.98" type="cav" route="B2S-B2:SRS" depart="561.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.100" type="cav" route="C2S-C2:SSR" depart="562.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.101" type="cav" route="C2S-C2:SSS" depart="563.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:RSS" depart="563.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:SSS" depart="564.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:SSRRSS" depart="564.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:L" depart="564.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.92" type="cav" route="A2S-A2:SSS" depart="564.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.102" type="cav" route="C2S-C2:R" depart="564.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:SSS" depart="565.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:SRS" depart="565.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:SLS" depart="565.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:SSL" depart="566.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.83" type="cav" route="A0W-A0:L" depart="566.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.84" type="cav" route="A0W-A0:L" depart="567.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:SSS" depart="568.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.103" type="cav" route="C2S-C2:R" depart="568.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.106" type="cav" route="A0N-A0:SLSS" depart="568.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:RS" depart="568.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:SSS" depart="569.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:RS" depart="569.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.107" type="cav" route="A0N-A0:R" depart="569.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.104" type="cav" route="C2S-C2:SSS" depart="569.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.108" type="cav" route="A0N-A0:SLLS" depart="569.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.109" type="cav" route="A0N-A0:SSLSLSR" depart="569.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.99" type="cav" route="B2S-B2:SLS" depart="571.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.100" type="cav" route="B2S-B2:RLSLLRRS" depart="571.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.105" type="cav" route="C2S-C2:SR" depart="571.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.85" type="cav" route="A0W-A0:RSS" depart="571.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.86" type="cav" route="A0W-A0:SSRRSLS" depart="572.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:L" depart="572.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:SSS" depart="574.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.106" type="cav" route="C2S-C2:LSS" depart="574.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:SSS" depart="574.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:SSLLSS" depart="574.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:RR" depart="575.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.90" type="cav" route="A1W-A1:SSLS" depart="575.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.91" type="cav" route="A1W-A1:SSLR" depart="575.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:SR" depart="575.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.87" type="cav" route="A0W-A0:SRRS" depart="576.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.93" type="cav" route="A2S-A2:SL" depart="578.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.92" type="cav" route="A1W-A1:SLRS" depart="578.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:RS" depart="578.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.101" type="cav" route="B2S-B2:SSRL" depart="578.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.88" type="cav" route="A0W-A0:SSRSS" depart="579.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.94" type="cav" route="A2S-A2:RSS" depart="580.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.102" type="cav" route="B2S-B2:LS" depart="581.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:R" depart="582.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.95" type="cav" route="A2S-A2:RSS" depart="582.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:SLRS" depart="583.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.107" type="cav" route="C2S-C2:R" depart="583.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:SSLR" depart="583.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.93" type="cav" route="A1W-A1:SSS" depart="585.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.103" type="cav" route="B2S-B2:RS" depart="585.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:L" depart="586.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.96" type="cav" route="A2S-A2:SRSRL" depart="586.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.97" type="cav" route="A2S-A2:SSS" depart="588.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.104" type="cav" route="B2S-B2:RR" depart="589.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.110" type="cav" route="A0N-A0:SLSRL" depart="589.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.89" type="cav" route="A0W-A0:L" depart="590.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.98" type="cav" route="A2S-A2:L" depart="590.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.111" type="cav" route="A0N-A0:SLSS" depart="590.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.94" type="cav" route="A1W-A1:LS" depart="591.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:SLRS" depart="591.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.90" type="cav" route="A0W-A0:RSS" depart="591.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:SLS" depart="591.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.99" type="cav" route="A2S-A2:SSRSRSS" depart="593.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:R" depart="593.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.105" type="cav" route="B2S-B2:SSS" depart="593.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.91" type="cav" route="A0W-A0:L" depart="593.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.106" type="cav" route="B2S-B2:SRLLSS" depart="593.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:LL" depart="594.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.100" type="cav" route="A2S-A2:RSS" depart="595.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:L" depart="595.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:SSL" depart="595.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:RS" depart="596.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.112" type="cav" route="A0N-A0:LRSRL" depart="596.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:SR" depart="596.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.95" type="cav" route="A1W-A1:SSS" depart="596.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.107" type="cav" route="B2S-B2:SLLS" depart="597.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:L" depart="598.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:SRSS" depart="598.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.113" type="cav" route="A0N-A0:SSLSS" depart="598.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.103" type="cav" route="C0E-C0:SLLS" depart="598.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:RSS" depart="599.48" departLane="0" departPos="base" departSpeed="max" />
</routes>