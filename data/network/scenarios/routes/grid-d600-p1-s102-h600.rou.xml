<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRSLS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:LRSRL" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0N-A0:LRSRRL" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="A0N-A0:LRSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SLRLR" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:SLSLR" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A0N-A0:SLSLS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SLSRS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SLSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SSLR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0N-A0:SSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLSRL" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:RLSRRSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:RLSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0W-A0:RSLSR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0W-A0:RSLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSRRL" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0W-A0:SSRRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SSRSRL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRSL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLLSS" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:RLSR" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLR" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:SRRS" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SRS" edges="A1W-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:SSLLSS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SSLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A1W-A1:SSLS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SSRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SSRS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:SSS" edges="A1W-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:L" edges="A2S-A2 A2-A2W" />
  <route id="A2S-A2:RLLS" edges="A2S-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSLLRS" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RSLR" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2S-A2:RSLSS" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLRS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSLLSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A2S-A2:SRSLS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:SRSRRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SRSRS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRRLS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SSRSRL" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A2S-A2:SSRSRSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:LRSLS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:LRSRS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSRSRRLS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="A2W-A2:LSRSRSL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRRL" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A2W-A2:SLRRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:SLRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRL" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A2W-A2:SLSRRL" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRL" edges="B0N-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="B0N-B0:LRRSS" edges="B0N-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:LRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLSLLRS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:RLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLR" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLRL" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:SLRS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLLSS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SRLR" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRL" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="B0N-B0:SSRRSL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRRLS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="B2S-B2:LRSL" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="B2S-B2:LRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLSLR" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:RLLSS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLR" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRRSS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLR" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="B2S-B2:SRLS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:SRRL" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSRL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0E-C0:LSRSL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLRL" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:SLLRS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:SLSLR" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C0E-C0:SLSLS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0E-C0:SLSRL" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="C0E-C0:SLSRS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLSRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLLS" edges="C0N-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0N-C0:RLSS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLRS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRSLR" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C0N-C0:SRSRRL" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRRLLS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SSRSL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0N-C0:SSRSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRRSRS" edges="C1E-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:LRSS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLLSRRSS" edges="C1E-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:RLR" edges="C1E-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C1E-C1:RLSLLRS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLLR" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C1E-C1:SLLS" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLLSS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SRLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRL" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C1E-C1:SRRS" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLLSR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="C1E-C1:SSLLSS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SSLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLRS" edges="C2E-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:RLSRS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:RLSS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:SRRS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SRSLS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:SRSRS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2E-C2:SSRSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C2E-C2:SSRSRSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRLS" edges="C2S-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:LSRRLS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSRRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LSRSL" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLRRSS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SLLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:SLSLR" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C2S-C2:SLSRS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLLRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SSLLSRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:SSLLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSLSLLRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:L" depart="0.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:LSS" depart="0.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:LS" depart="1.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:SSRRLS" depart="1.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:SSS" depart="3.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:RS" depart="4.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:SLS" depart="5.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:SSS" depart="5.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:SLS" depart="5.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SLLS" depart="6.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:SSL" depart="6.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:SSS" depart="7.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:SSS" depart="7.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:SLRS" depart="7.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:R" depart="7.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:SSS" depart="8.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:SLRS" depart="9.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:LSS" depart="9.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SRSS" depart="10.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:SSRSS" depart="10.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:SSS" depart="10.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SSS" depart="11.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:SRS" depart="11.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:RR" depart="11.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:SRSS" depart="12.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:RSS" depart="12.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:RS" depart="13.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SSS" depart="13.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:R" depart="13.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:RSLR" depart="14.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:SSS" depart="15.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:SSRRSS" depart="15.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:SL" depart="15.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:SLSLS" depart="16.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:L" depart="17.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:SSR" depart="18.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:R" depart="18.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:SL" depart="18.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:SSS" depart="19.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:SR" depart="19.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:R" depart="21.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:SSRS" depart="22.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:SSRSL" depart="22.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:SSS" depart="22.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:SSS" depart="22.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:RR" depart="23.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:RS" depart="23.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:SLRRS" depart="23.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:LL" depart="23.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:SR" depart="23.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:SSS" depart="24.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:RLLS" depart="24.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:LS" depart="25.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:R" depart="25.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:RS" depart="27.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:LL" depart="28.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:SSS" depart="28.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:LL" depart="28.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:SRLS" depart="29.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:SSS" depart="30.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:SLSS" depart="30.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:LL" depart="30.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:SRS" depart="31.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:SR" depart="33.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:SSR" depart="33.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:LSS" depart="33.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:SSS" depart="34.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:LS" depart="34.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:SSS" depart="35.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:L" depart="35.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:SRSRRL" depart="35.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:L" depart="35.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:SLLS" depart="36.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:RSS" depart="36.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:SLSS" depart="37.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:LS" depart="37.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:SRSLS" depart="37.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:LSL" depart="37.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:SSS" depart="38.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:SR" depart="38.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:SSRSRL" depart="38.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:RR" depart="38.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:SSLSLLRS" depart="38.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:SSS" depart="39.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SSL" depart="39.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:SSS" depart="39.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:SLSS" depart="40.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:SSL" depart="40.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:SSS" depart="40.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:SSS" depart="40.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:SR" depart="41.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:SSS" depart="41.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:L" depart="41.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:L" depart="42.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:SSS" depart="42.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:SLSRS" depart="44.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:SR" depart="44.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:SSRL" depart="44.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:SSRSL" depart="44.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:RSLR" depart="44.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:R" depart="45.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:SRSS" depart="47.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:SSS" depart="48.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:SRS" depart="48.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:SSS" depart="50.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:RLLSS" depart="50.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:SRSRS" depart="51.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:SRS" depart="52.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:SRLS" depart="52.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:RSR" depart="52.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:SSS" depart="52.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:SSS" depart="52.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:RSS" depart="53.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:SRS" depart="53.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:SSS" depart="54.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:SRSLR" depart="55.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:RR" depart="55.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:SSS" depart="55.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:SLSLS" depart="55.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:SRRL" depart="56.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:SRS" depart="56.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:SSS" depart="56.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:RS" depart="57.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:SLLS" depart="57.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:SL" depart="58.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:LL" depart="58.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:RR" depart="59.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:SSS" depart="59.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:L" depart="60.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:SRSS" depart="60.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:RSS" depart="60.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:SLLS" depart="61.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:SSR" depart="61.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:SL" depart="61.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:SSS" depart="62.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:SSS" depart="62.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:L" depart="63.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:LS" depart="63.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:SRSRRL" depart="65.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:SRS" depart="65.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:SLLRRSS" depart="65.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:SSS" depart="65.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:RR" depart="66.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:SSS" depart="66.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:SLSS" depart="66.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:SLLS" depart="67.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:L" depart="68.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:SSS" depart="68.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:RSS" depart="68.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:LS" depart="69.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:SSS" depart="69.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:SSS" depart="69.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:LS" depart="71.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:SSS" depart="71.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:SSS" depart="71.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:LSS" depart="72.12" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:SSLSR" depart="72.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:RSS" depart="73.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:L" depart="75.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:SSS" depart="76.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:SSS" depart="76.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:SSL" depart="76.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:SSS" depart="77.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:SRSS" depart="77.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:LRSLS" depart="78.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:SSS" depart="78.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:LL" depart="78.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:SSS" depart="79.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:SR" depart="79.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:RS" depart="79.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:RLSS" depart="79.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:SRLRS" depart="80.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:RSS" depart="80.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:LSS" depart="81.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:SRS" depart="82.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:SSL" depart="82.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:SSLR" depart="82.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:SLS" depart="83.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:SSRRLLS" depart="84.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:SRLRS" depart="86.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:L" depart="87.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:SRSS" depart="87.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:LS" depart="87.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:SSRSS" depart="88.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:R" depart="89.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:SSS" depart="89.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:SSS" depart="90.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:RSLSS" depart="90.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:SL" depart="90.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:RSS" depart="90.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:LS" depart="90.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:SSS" depart="90.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:LSL" depart="90.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:R" depart="90.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:SRSS" depart="91.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:SSRS" depart="91.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:RSS" depart="91.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:SSLLSR" depart="91.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:SLS" depart="91.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:SL" depart="92.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:SSRSS" depart="92.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:RSS" depart="92.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:RSS" depart="92.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:R" depart="93.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:SL" depart="93.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:SRSS" depart="95.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:SSL" depart="95.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:RLSS" depart="97.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:SSS" depart="97.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:SSS" depart="97.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:SSS" depart="99.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:SRSS" depart="100.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:RS" depart="100.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:SRSRRL" depart="101.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:LL" depart="101.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:SLRRSS" depart="101.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:L" depart="101.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SSS" depart="102.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:SR" depart="102.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:SSS" depart="104.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:LRSLS" depart="104.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:SSS" depart="105.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:SSS" depart="106.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:SRLR" depart="106.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:SLS" depart="106.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:LS" depart="106.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:LSRRLS" depart="106.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:LL" depart="107.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:LRSS" depart="108.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:SL" depart="109.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:R" depart="109.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:L" depart="109.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:SSS" depart="110.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:SLLS" depart="111.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:LS" depart="111.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:SSL" depart="112.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:L" depart="112.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:R" depart="112.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:SSS" depart="113.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:RSS" depart="113.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:SRLS" depart="113.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:RLSRS" depart="113.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:LSS" depart="114.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:SR" depart="114.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:SSS" depart="114.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SSLS" depart="114.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:SSS" depart="115.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:R" depart="115.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:LS" depart="115.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:SRSRRL" depart="115.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SSRS" depart="115.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:RSS" depart="116.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:SSL" depart="117.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:SRSS" depart="117.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:SLLRS" depart="117.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:R" depart="118.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:SRSS" depart="118.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:LS" depart="118.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:LSS" depart="119.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:L" depart="120.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:R" depart="121.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:RS" depart="121.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:LS" depart="121.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:SSR" depart="121.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:LS" depart="122.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:LS" depart="122.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:SSS" depart="122.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:SLS" depart="122.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:SRLS" depart="123.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:L" depart="124.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:RS" depart="124.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:L" depart="125.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:RS" depart="125.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:SSS" depart="126.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:SRLS" depart="128.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:L" depart="129.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:RR" depart="130.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:SSS" depart="131.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:SR" depart="131.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:LSS" depart="132.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:SSRS" depart="132.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:SRS" depart="133.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:SSLS" depart="134.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:LRRSS" depart="134.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:LSL" depart="135.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:SRLS" depart="135.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:RS" depart="135.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:RR" depart="135.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:LSS" depart="136.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:LRSRL" depart="136.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:SLS" depart="136.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:L" depart="136.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:RS" depart="137.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:LS" depart="138.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:LSL" depart="139.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:RR" depart="139.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:LRSL" depart="139.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:SL" depart="141.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:R" depart="141.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SRLS" depart="142.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:LRSS" depart="142.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:SSS" depart="143.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:SSLLSRS" depart="143.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SSS" depart="144.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:SSS" depart="144.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:LSS" depart="144.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:RSS" depart="144.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:LS" depart="144.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:L" depart="144.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:SSRL" depart="145.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:SSS" depart="145.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:SR" depart="145.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:R" depart="146.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:RLRS" depart="146.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:SR" depart="146.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:SSS" depart="146.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:SR" depart="146.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:R" depart="149.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SR" depart="149.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:RR" depart="149.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:SSRRSL" depart="150.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:SSLR" depart="152.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:RS" depart="152.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:SSS" depart="152.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:R" depart="153.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:SSR" depart="153.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:SRSRS" depart="154.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:SLLR" depart="155.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:SSS" depart="156.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:SL" depart="156.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:SSS" depart="156.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:SSLSR" depart="157.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:SSS" depart="157.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SSRSRL" depart="157.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:SSS" depart="157.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:L" depart="158.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:RSR" depart="158.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:L" depart="159.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:SSS" depart="159.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:SLSS" depart="159.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:RLLSS" depart="159.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:SSS" depart="159.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:RSR" depart="160.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:SSS" depart="161.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:RS" depart="161.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:SSS" depart="161.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SRSS" depart="162.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:SSR" depart="162.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:RSS" depart="163.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:SRRS" depart="164.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:RSR" depart="164.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:SSR" depart="165.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:SSS" depart="165.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:LL" depart="165.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:SSS" depart="165.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:LSS" depart="166.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:SSS" depart="166.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:RSR" depart="167.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:SSRS" depart="168.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:SRRS" depart="168.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:LSS" depart="168.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:SSS" depart="168.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:SSLS" depart="168.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:SSLLSRS" depart="168.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:SSR" depart="169.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:SSR" depart="170.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:L" depart="170.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:RLLS" depart="170.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:SSL" depart="170.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:RR" depart="171.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:LL" depart="172.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:SSS" depart="173.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:RSS" depart="174.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:SSS" depart="174.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:SSS" depart="176.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:SSS" depart="176.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:L" depart="177.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:RSLSR" depart="178.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:SRRS" depart="179.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:SSR" depart="179.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:SSS" depart="179.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:RLSRL" depart="180.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:RR" depart="180.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:SSS" depart="180.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:L" depart="181.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:L" depart="181.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:RS" depart="181.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:RLSR" depart="182.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:SSRS" depart="182.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:R" depart="183.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:SR" depart="183.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:R" depart="183.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:SSS" depart="184.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:SRLRS" depart="184.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:SRS" depart="184.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:LSS" depart="185.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SSS" depart="186.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SSRSS" depart="186.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:LRSS" depart="187.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:R" depart="187.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:RS" depart="187.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:L" depart="188.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:R" depart="188.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:SR" depart="188.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:RR" depart="188.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:L" depart="188.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:SRRS" depart="189.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:SRS" depart="189.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:SSLS" depart="189.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:LL" depart="190.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:SSRS" depart="190.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:R" depart="191.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:L" depart="191.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:SRSS" depart="192.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:SSS" depart="192.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:LSS" depart="192.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:LS" depart="193.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:SLLS" depart="194.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:L" depart="194.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:R" depart="195.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:SSLR" depart="195.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:SLS" depart="196.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:RS" depart="196.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:SR" depart="196.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:RSS" depart="196.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:SRRS" depart="197.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:SR" depart="197.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:SSS" depart="197.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:SSRS" depart="197.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:LSS" depart="197.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:SL" depart="198.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:LS" depart="198.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:LL" depart="199.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:LSS" depart="200.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:SSS" depart="201.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:SLLS" depart="201.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:SSS" depart="202.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SSRSS" depart="202.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:SRS" depart="202.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:SSS" depart="203.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:SL" depart="204.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:SSS" depart="204.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:SL" depart="204.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:SSS" depart="204.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:SL" depart="204.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:SSS" depart="204.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:SRS" depart="204.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:LL" depart="205.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:SSS" depart="205.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:SSS" depart="206.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:SSS" depart="208.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:SR" depart="208.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:SLSRS" depart="208.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:LRRSRS" depart="209.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:SSS" depart="209.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:SSS" depart="210.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:R" depart="211.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:L" depart="211.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:LRL" depart="211.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:SSRSRSS" depart="212.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:LL" depart="212.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:RR" depart="214.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:SSS" depart="215.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:RS" depart="217.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:R" depart="217.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:SRLLSS" depart="217.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:R" depart="219.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:L" depart="220.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:SRLS" depart="220.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:SSS" depart="222.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:RS" depart="222.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:R" depart="222.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:LL" depart="223.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:SLS" depart="223.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:SRRS" depart="224.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:LRSRS" depart="224.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:L" depart="224.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:LS" depart="224.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SSL" depart="225.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:L" depart="226.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:SLSRL" depart="228.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:LS" depart="229.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:LRSS" depart="230.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:R" depart="230.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:LL" depart="231.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:SSRL" depart="231.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:SRS" depart="232.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:L" depart="232.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:SRS" depart="232.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:SSS" depart="233.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:L" depart="233.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:SSS" depart="233.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:LSRSRSL" depart="233.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:R" depart="234.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:RSR" depart="234.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:SSS" depart="234.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SRSS" depart="234.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SSLLR" depart="234.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SSLS" depart="235.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:R" depart="235.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:SSRL" depart="235.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:SSS" depart="235.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:SLS" depart="236.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:SLRS" depart="237.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:LS" depart="237.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:RR" depart="238.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:L" depart="238.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:SRLS" depart="239.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:SSRSRSRRSS" depart="239.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:SRSS" depart="241.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:RS" depart="241.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:R" depart="241.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:SSRS" depart="241.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:RLR" depart="242.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:SRLS" depart="242.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:SSLLSS" depart="242.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:RR" depart="242.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:LS" depart="243.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:SSS" depart="243.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:RS" depart="243.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:L" depart="243.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:SSS" depart="244.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:RS" depart="244.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:LL" depart="245.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:SLLR" depart="245.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:SSS" depart="248.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:SLLS" depart="248.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:LSS" depart="249.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:RSS" depart="249.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:SRS" depart="249.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:LL" depart="249.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:SRS" depart="251.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:SRSS" depart="251.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:L" depart="252.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:SSLR" depart="252.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:LL" depart="252.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:SLS" depart="254.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:LS" depart="254.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:SSS" depart="255.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:LL" depart="255.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:RSLR" depart="258.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:R" depart="258.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:SSS" depart="259.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:LS" depart="259.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:LS" depart="259.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:SRS" depart="259.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:SSS" depart="260.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:SSL" depart="261.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:SSRS" depart="261.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:R" depart="262.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:R" depart="263.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:R" depart="263.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:LL" depart="263.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:SSS" depart="263.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:L" depart="264.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:SRRS" depart="264.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:SSS" depart="265.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:SSLS" depart="265.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:SSS" depart="267.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:SLRS" depart="267.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:SSRL" depart="267.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:SSR" depart="267.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:RS" depart="267.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:RSS" depart="267.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:RR" depart="268.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:L" depart="268.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:L" depart="269.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:SL" depart="269.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:SSS" depart="270.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:SSRS" depart="270.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:L" depart="270.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:RSS" depart="271.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:L" depart="271.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:SSS" depart="271.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:SRSS" depart="271.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:LSL" depart="272.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:R" depart="272.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:L" depart="272.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:SL" depart="273.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:SSS" depart="275.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:LS" depart="277.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:SSR" depart="278.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:SSS" depart="279.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:SR" depart="280.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:RLSS" depart="280.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:SSS" depart="281.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SRS" depart="281.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:SSS" depart="281.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:SRS" depart="282.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:SRLS" depart="282.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:SLSLS" depart="282.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:SRRS" depart="282.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:SRS" depart="282.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:L" depart="283.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:SLS" depart="283.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:SSS" depart="283.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:SSS" depart="284.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:RS" depart="285.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:SSS" depart="285.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:SSS" depart="286.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:L" depart="286.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:SSS" depart="287.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:L" depart="288.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:SSRS" depart="289.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:SSS" depart="289.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:RSR" depart="289.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:SSS" depart="289.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:LSL" depart="289.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:SLS" depart="290.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:SSS" depart="290.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:RS" depart="290.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:RS" depart="291.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:RR" depart="291.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:SSS" depart="292.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:RR" depart="292.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:SLRLR" depart="292.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:SLRS" depart="292.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:LS" depart="292.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:SSS" depart="292.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:SSS" depart="293.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SSS" depart="293.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:LSL" depart="295.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:LSRL" depart="295.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:R" depart="296.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:L" depart="296.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:SSS" depart="296.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:SLS" depart="297.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:SRS" depart="297.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:SRSS" depart="299.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:L" depart="299.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:SSS" depart="300.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:SSLS" depart="300.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:LSRSL" depart="300.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:LS" depart="300.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:SSS" depart="300.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:LS" depart="300.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:SRSRS" depart="302.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:SSR" depart="302.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:SSS" depart="303.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:SSRS" depart="303.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:RS" depart="305.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:L" depart="305.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:SSS" depart="306.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:LSRSL" depart="307.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:SSS" depart="307.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:SSS" depart="308.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:R" depart="309.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:SRSLS" depart="309.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:SLSRS" depart="309.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:SLLS" depart="310.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:SSS" depart="311.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:SRRS" depart="311.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:SLSLR" depart="312.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SSS" depart="312.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:RR" depart="313.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:RLSS" depart="313.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:SLSS" depart="313.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:R" depart="313.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:LL" depart="315.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:SL" depart="315.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:RSS" depart="315.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:RSS" depart="315.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:SSS" depart="315.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:LS" depart="316.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:RLSS" depart="317.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:LRLS" depart="317.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:SL" depart="317.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:L" depart="317.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:R" depart="318.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:R" depart="318.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:SSLR" depart="319.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:SLLRS" depart="320.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:SSS" depart="320.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:L" depart="320.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:RR" depart="320.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:L" depart="320.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SSS" depart="321.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:SRRS" depart="321.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:SSS" depart="321.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:SSLLRS" depart="322.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:SSLS" depart="322.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:LSL" depart="322.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:SSS" depart="323.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:SLS" depart="323.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:SRSS" depart="323.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:SSS" depart="324.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SSS" depart="324.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:LL" depart="324.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SSS" depart="326.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:SSS" depart="326.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:LSRL" depart="327.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:SR" depart="327.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:RSS" depart="327.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:RR" depart="328.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:R" depart="328.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:SSLSR" depart="328.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:SL" depart="328.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:SR" depart="329.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:SSS" depart="329.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:LS" depart="329.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:LRSRRL" depart="330.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:SSS" depart="330.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:SSS" depart="330.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:L" depart="330.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:LS" depart="330.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:SLLRL" depart="330.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:SSS" depart="330.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSS" depart="331.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:RSS" depart="331.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:LSS" depart="332.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:RSS" depart="332.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:RS" depart="332.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:SL" depart="333.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:SSS" depart="333.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:SRRS" depart="333.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:SRLS" depart="334.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:SRLS" depart="335.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:SRRL" depart="336.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:RS" depart="336.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:RS" depart="336.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:SRSS" depart="336.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:SR" depart="337.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:L" depart="337.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:SSS" depart="338.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:SRRS" depart="338.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSRL" depart="339.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:SSR" depart="339.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:SSS" depart="340.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:RSLSS" depart="341.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:SSLS" depart="341.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:L" depart="341.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:SSS" depart="343.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:SSS" depart="344.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:SSS" depart="344.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:SLRL" depart="344.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:SL" depart="345.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:SSS" depart="346.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:L" depart="346.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:SSS" depart="347.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:LS" depart="348.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:RS" depart="348.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:L" depart="348.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:LS" depart="349.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:SR" depart="349.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SLLS" depart="350.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:SR" depart="351.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:RSS" depart="352.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:SLSS" depart="353.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:LL" depart="353.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:SSS" depart="353.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:SSS" depart="354.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:SSRSRL" depart="354.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:SLLS" depart="355.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:SSS" depart="355.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:SSS" depart="355.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:SLS" depart="355.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:SLS" depart="355.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:L" depart="356.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:L" depart="356.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:RSS" depart="357.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:SLLS" depart="358.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:SSS" depart="358.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:LS" depart="358.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:SSS" depart="358.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:SLLS" depart="358.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:SSRS" depart="358.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:SSS" depart="358.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:SR" depart="359.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:SRS" depart="360.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:SSS" depart="361.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:SSS" depart="363.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:SSS" depart="363.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:SLS" depart="364.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SLRRS" depart="365.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:SRLS" depart="365.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:RLSS" depart="366.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:RSR" depart="367.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:LS" depart="368.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:SRS" depart="368.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:SSS" depart="369.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:L" depart="369.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSS" depart="370.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:LS" depart="370.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:SSR" depart="371.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:SSL" depart="371.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:LS" depart="371.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:L" depart="371.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:L" depart="371.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:SSS" depart="372.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:SSLR" depart="372.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:R" depart="372.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:LRSS" depart="372.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:L" depart="373.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SSS" depart="373.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:SR" depart="373.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:SSS" depart="373.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:SSL" depart="374.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:RLLS" depart="374.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:SSS" depart="376.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:SSRL" depart="377.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:SSS" depart="377.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:LS" depart="378.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:SSS" depart="378.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:SSS" depart="379.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:RLSS" depart="380.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:SL" depart="380.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:SRLS" depart="381.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:SSS" depart="381.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:SRSS" depart="383.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:SSS" depart="383.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:SSLS" depart="384.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:SSLSS" depart="384.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:LS" depart="385.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:SSLSS" depart="386.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SSS" depart="387.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:SL" depart="387.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:RSS" depart="387.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:RR" depart="388.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:L" depart="389.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:SSS" depart="390.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:SRLS" depart="390.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:LS" depart="391.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:RS" depart="391.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:SSS" depart="391.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:SLSS" depart="391.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:R" depart="391.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:SSR" depart="393.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:LL" depart="393.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:LS" depart="394.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:RSS" depart="394.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:LL" depart="394.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:SSL" depart="394.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:SSR" depart="394.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:SSLS" depart="395.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:RR" depart="396.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:RS" depart="396.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:SSS" depart="396.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:SSS" depart="396.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:L" depart="397.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:SRRS" depart="397.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:SSLS" depart="398.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:SSS" depart="400.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:SSS" depart="401.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:L" depart="401.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:SSS" depart="401.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:RSS" depart="402.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:SSRSS" depart="402.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:SLS" depart="403.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:SSRSS" depart="403.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:SR" depart="404.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:LS" depart="404.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:L" depart="404.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:SSS" depart="405.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:SRLS" depart="405.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:SRSRS" depart="405.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:SSL" depart="406.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:RR" depart="406.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:SSS" depart="406.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:R" depart="406.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:SSS" depart="407.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:RS" depart="407.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:SRS" depart="407.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:LS" depart="408.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:SRRS" depart="408.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:SSS" depart="408.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:SSRRSS" depart="410.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:SLRRS" depart="410.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:SSS" depart="411.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:SL" depart="411.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SRSLLSS" depart="411.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:SSS" depart="411.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:SSLR" depart="412.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:SSS" depart="412.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:SSR" depart="412.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SSS" depart="412.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:LL" depart="413.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:RSS" depart="414.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:SSS" depart="414.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:SSLR" depart="414.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:SRRS" depart="415.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:SLLS" depart="415.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:R" depart="415.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:SSS" depart="417.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:SRRL" depart="418.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:SLS" depart="419.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:SSS" depart="420.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:LS" depart="421.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:SSS" depart="421.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:SRSRRL" depart="422.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:SSR" depart="422.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:SSRS" depart="422.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:RS" depart="422.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:LL" depart="422.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:SSS" depart="423.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.91" type="cav" route="B0N-B0:RS" depart="424.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:R" depart="425.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:SR" depart="428.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:R" depart="428.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:SSR" depart="428.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:SSS" depart="428.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:SR" depart="428.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.92" type="cav" route="B0N-B0:SLLS" depart="430.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:LRSL" depart="430.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.93" type="cav" route="B0N-B0:LL" depart="430.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:SL" depart="431.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:SSRS" depart="431.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:RLLSRRSS" depart="432.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:L" depart="432.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:SSS" depart="432.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:SSS" depart="432.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:SL" depart="433.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:SLS" depart="434.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:RLLS" depart="435.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:SSS" depart="436.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:SSS" depart="436.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:SSLSS" depart="436.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:SSS" depart="437.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:SLSS" depart="437.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:RSR" depart="437.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:SR" depart="437.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:SLRRL" depart="439.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:LL" depart="439.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:L" depart="440.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:LS" depart="440.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:SLRS" depart="440.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:L" depart="441.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:SLRS" depart="441.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:SL" depart="441.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:LS" depart="441.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:SSLLSR" depart="442.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:SSS" depart="442.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:RLLSLR" depart="442.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:SSR" depart="443.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:LS" depart="443.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:SSS" depart="445.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.94" type="cav" route="B0N-B0:SSS" depart="446.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:L" depart="447.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:SRSS" depart="447.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:SSLLSS" depart="447.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:LRL" depart="447.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:LSS" depart="448.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:SSLSS" depart="449.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:SSS" depart="451.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:SSS" depart="451.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:LL" depart="452.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:LSS" depart="452.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:RS" depart="452.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:SLSLR" depart="454.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:RSS" depart="458.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:SRSS" depart="458.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:SSR" depart="458.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:SSRSS" depart="461.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:SSS" depart="461.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:RS" depart="461.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:LS" depart="461.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:SSLSR" depart="461.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:L" depart="462.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:LSL" depart="462.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:SSS" depart="462.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.95" type="cav" route="B0N-B0:RR" depart="462.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:LL" depart="462.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:SSRS" depart="464.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:LL" depart="464.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:LSS" depart="464.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:LSS" depart="464.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.96" type="cav" route="B0N-B0:LS" depart="465.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:LSL" depart="465.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:SRSRS" depart="465.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:R" depart="466.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:R" depart="467.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.97" type="cav" route="B0N-B0:LS" depart="467.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:SL" depart="468.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:R" depart="468.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:R" depart="469.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:SSS" depart="470.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.88" type="cav" route="A2S-A2:SRSRS" depart="471.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.89" type="cav" route="A2S-A2:SRSRRL" depart="472.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:SRSS" depart="472.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:SSS" depart="473.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:SRSS" depart="473.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.98" type="cav" route="B0N-B0:SLRS" depart="473.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:SSS" depart="473.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:SL" depart="473.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.90" type="cav" route="A2S-A2:SSRSS" depart="474.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:RSS" depart="474.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:LL" depart="475.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:LRSLS" depart="477.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:SSS" depart="477.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:SLSS" depart="478.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:SSS" depart="478.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.99" type="cav" route="B0N-B0:RR" depart="479.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:LSRRSS" depart="479.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:L" depart="481.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:SSL" depart="481.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:SSS" depart="482.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:SLSRS" depart="482.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:L" depart="483.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.100" type="cav" route="B0N-B0:SRRS" depart="483.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:RS" depart="485.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.90" type="cav" route="C1E-C1:RS" depart="485.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.101" type="cav" route="B0N-B0:RS" depart="486.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:RSLSS" depart="486.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:SSRRSS" depart="486.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:SLSS" depart="487.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.91" type="cav" route="A2S-A2:SSS" depart="489.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:SLS" depart="489.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.92" type="cav" route="A2S-A2:SSRSS" depart="492.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:SSS" depart="493.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.93" type="cav" route="A2S-A2:SSL" depart="493.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.94" type="cav" route="A2S-A2:RLLS" depart="494.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.102" type="cav" route="B0N-B0:RR" depart="494.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.95" type="cav" route="A2S-A2:SSRRSS" depart="496.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.91" type="cav" route="C1E-C1:SRLLSS" depart="497.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:SLRS" depart="497.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:LSS" depart="497.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:L" depart="497.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:R" depart="498.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:R" depart="498.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.103" type="cav" route="B0N-B0:LS" depart="498.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SSS" depart="499.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.104" type="cav" route="B0N-B0:LRSS" depart="499.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:LRLS" depart="499.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.105" type="cav" route="B0N-B0:SSS" depart="499.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:SSS" depart="500.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.106" type="cav" route="B0N-B0:SSS" depart="500.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:SSS" depart="500.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:R" depart="501.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:R" depart="501.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:SSLSS" depart="502.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.92" type="cav" route="C1E-C1:SLS" depart="502.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:SSS" depart="504.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:SSS" depart="504.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:L" depart="504.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.81" type="cav" route="A0W-A0:SL" depart="505.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:R" depart="505.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:SSS" depart="505.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:SSLR" depart="506.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.96" type="cav" route="A2S-A2:SSS" depart="506.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.82" type="cav" route="A0W-A0:SSS" depart="506.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:SSS" depart="507.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:SLSRL" depart="508.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:SSR" depart="509.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:SLLS" depart="509.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.83" type="cav" route="A0W-A0:L" depart="510.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:SSRS" depart="510.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.97" type="cav" route="A2S-A2:SL" depart="510.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.84" type="cav" route="A0W-A0:SRRS" depart="510.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:LL" depart="513.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:LL" depart="513.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:R" depart="513.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:SSS" depart="514.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:RSS" depart="515.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:SSS" depart="515.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:SSR" depart="515.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.98" type="cav" route="A2S-A2:RR" depart="516.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:LSS" depart="516.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:LRSLS" depart="517.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.99" type="cav" route="A2S-A2:L" depart="517.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:R" depart="517.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:SSLLSS" depart="518.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.100" type="cav" route="A2S-A2:L" depart="518.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:R" depart="518.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:RS" depart="518.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.101" type="cav" route="A2S-A2:L" depart="519.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.93" type="cav" route="C1E-C1:LS" depart="519.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.102" type="cav" route="A2S-A2:L" depart="519.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:R" depart="519.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:SRSS" depart="519.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:R" depart="520.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.107" type="cav" route="B0N-B0:RS" depart="521.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:SSS" depart="521.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:LL" depart="521.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.85" type="cav" route="A0W-A0:SSS" depart="523.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.84" type="cav" route="B2S-B2:LRRLS" depart="523.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:SSS" depart="523.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.108" type="cav" route="B0N-B0:RS" depart="524.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.103" type="cav" route="A2S-A2:SSL" depart="524.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:SSRS" depart="524.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:SR" depart="527.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.109" type="cav" route="B0N-B0:SRLR" depart="527.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.110" type="cav" route="B0N-B0:SLS" depart="527.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:LSS" depart="527.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.86" type="cav" route="A0W-A0:RSLR" depart="528.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:R" depart="530.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.104" type="cav" route="A2S-A2:SSS" depart="531.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:SR" depart="531.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.94" type="cav" route="C1E-C1:LS" depart="532.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.111" type="cav" route="B0N-B0:RR" depart="534.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.95" type="cav" route="C1E-C1:RR" depart="534.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.112" type="cav" route="B0N-B0:LL" depart="535.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:SSS" depart="535.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:SSR" depart="536.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.113" type="cav" route="B0N-B0:LRSS" depart="536.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:SSLLSS" depart="536.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.87" type="cav" route="A0W-A0:SSS" depart="536.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:SSS" depart="537.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:SL" depart="538.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.105" type="cav" route="A2S-A2:RR" depart="538.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:SSS" depart="539.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.114" type="cav" route="B0N-B0:RS" depart="539.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:SSLSR" depart="540.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.96" type="cav" route="C1E-C1:LRSS" depart="540.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.88" type="cav" route="A0W-A0:RSS" depart="541.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:SSS" depart="541.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:SSLSS" depart="542.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.97" type="cav" route="C1E-C1:LS" depart="542.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.115" type="cav" route="B0N-B0:SLS" depart="543.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.106" type="cav" route="A2S-A2:SSS" depart="544.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:SLSS" depart="544.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.98" type="cav" route="C1E-C1:SSS" depart="545.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.107" type="cav" route="A2S-A2:L" depart="545.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:R" depart="545.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:SSR" depart="545.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:SSS" depart="545.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.89" type="cav" route="A0W-A0:SSL" depart="546.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:SR" depart="546.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:SSS" depart="547.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:LSRSRRLS" depart="548.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.85" type="cav" route="B2S-B2:SLS" depart="548.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:SLSS" depart="548.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.99" type="cav" route="C1E-C1:SRS" depart="550.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.108" type="cav" route="A2S-A2:SL" depart="550.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.90" type="cav" route="A0W-A0:RLSRRSS" depart="550.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.86" type="cav" route="B2S-B2:SSRS" depart="550.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:R" depart="550.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:SSS" depart="550.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:L" depart="551.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.116" type="cav" route="B0N-B0:SLS" depart="551.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.87" type="cav" route="B2S-B2:SRLR" depart="552.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:R" depart="552.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.106" type="cav" route="C0N-C0:RR" depart="553.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:SSLR" depart="553.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.117" type="cav" route="B0N-B0:SRS" depart="553.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.109" type="cav" route="A2S-A2:SSS" depart="554.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.118" type="cav" route="B0N-B0:SSS" depart="554.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:SSS" depart="555.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:LSS" depart="555.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.100" type="cav" route="C1E-C1:LS" depart="555.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:SSL" depart="555.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.101" type="cav" route="C1E-C1:SLS" depart="555.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:R" depart="556.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.91" type="cav" route="A0W-A0:SRSS" depart="556.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:SSS" depart="556.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:SSLS" depart="556.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:SSRSS" depart="558.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.92" type="cav" route="A0W-A0:RR" depart="559.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.88" type="cav" route="B2S-B2:RR" depart="561.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:SLSS" depart="561.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:SLRS" depart="562.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.102" type="cav" route="C1E-C1:SRRL" depart="562.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:RLSR" depart="562.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:L" depart="563.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.107" type="cav" route="C0N-C0:RLSS" depart="563.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.103" type="cav" route="C1E-C1:SSS" depart="564.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.89" type="cav" route="B2S-B2:SLLR" depart="564.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.90" type="cav" route="B2S-B2:RS" depart="565.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:LRSRS" depart="566.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:SSLSS" depart="566.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.104" type="cav" route="C1E-C1:RLSS" depart="567.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.110" type="cav" route="A2S-A2:SSL" depart="567.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:SLSRRL" depart="568.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.119" type="cav" route="B0N-B0:SLS" depart="568.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.111" type="cav" route="A2S-A2:SSS" depart="568.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:SSLSS" depart="569.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:LS" depart="569.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.112" type="cav" route="A2S-A2:RSLLRS" depart="572.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.113" type="cav" route="A2S-A2:SSL" depart="572.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.93" type="cav" route="A0W-A0:SSS" depart="572.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.114" type="cav" route="A2S-A2:L" depart="572.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:SR" depart="572.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.120" type="cav" route="B0N-B0:RS" depart="573.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.105" type="cav" route="C1E-C1:RLSLLRS" depart="573.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.106" type="cav" route="C1E-C1:RLSS" depart="574.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:R" depart="574.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:LSS" depart="575.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:SSLR" depart="575.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:RS" depart="575.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:LRSS" depart="576.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:SSLSS" depart="577.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.94" type="cav" route="A0W-A0:SL" depart="578.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.121" type="cav" route="B0N-B0:SRRS" depart="580.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:R" depart="580.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:SLLS" depart="580.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:SSS" depart="581.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:SRRS" depart="581.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:SSS" depart="581.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:SSS" depart="581.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:R" depart="581.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:LSS" depart="581.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:L" depart="582.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.107" type="cav" route="C1E-C1:SLS" depart="582.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:SLSS" depart="583.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.108" type="cav" route="C0N-C0:L" depart="584.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:LSS" depart="584.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:SSS" depart="585.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:LS" depart="586.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:SLSS" depart="586.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.95" type="cav" route="A0W-A0:L" depart="587.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:SLRS" depart="587.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:SLS" depart="588.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.115" type="cav" route="A2S-A2:SRSS" depart="588.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.116" type="cav" route="A2S-A2:RSS" depart="588.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:SLSLR" depart="589.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:SSS" depart="591.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.108" type="cav" route="A2W-A2:SLRS" depart="592.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.108" type="cav" route="C1E-C1:SSS" depart="593.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.122" type="cav" route="B0N-B0:RLSLLRS" depart="593.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.109" type="cav" route="C1E-C1:SRRS" depart="593.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.96" type="cav" route="C2S-C2:SSR" depart="594.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.91" type="cav" route="B2S-B2:LS" depart="594.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.117" type="cav" route="A2S-A2:SSS" depart="594.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.109" type="cav" route="C0N-C0:SSS" depart="595.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.109" type="cav" route="A2W-A2:SR" depart="596.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:RLSS" depart="596.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:SRLR" depart="596.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.97" type="cav" route="C2E-C2:SSRSRSRL" depart="596.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.98" type="cav" route="C2E-C2:SL" depart="597.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.99" type="cav" route="C2E-C2:SSS" depart="597.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.110" type="cav" route="C1E-C1:LS" depart="597.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:LS" depart="597.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:SSS" depart="598.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.92" type="cav" route="B2S-B2:LS" depart="599.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.100" type="cav" route="C2E-C2:L" depart="599.53" departLane="2" departPos="base" departSpeed="max" />
</routes>