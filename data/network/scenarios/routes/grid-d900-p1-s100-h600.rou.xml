<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRSLLSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:LRSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0N-A0:LSRSL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:SLSLLR" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A0N-A0:SLSLR" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A0N-A0:SLSRRSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:SLSRS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SLSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLLSRL" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:SSLLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SSLR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0N-A0:SSLSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A0N-A0:SSLSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLLRS" edges="A0W-A0 A0-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0W-A0:RLRS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:RLSLLR" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A0W-A0:RLSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A0W-A0:RSLR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0W-A0:RSLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLLR" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A0W-A0:SRLLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:SRRLS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSLR" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A0W-A0:SRSLS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0W-A0:SSRRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SSRSL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:SSRSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRRLS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A1W-A1:LRRSS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:LRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLLRS" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A1W-A1:RLLSRL" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:RLLSS" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:RLSLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:RLSR" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLR" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRL" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:SLRRSL" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLLSLR" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A1W-A1:SRLS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:SRRL" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A1W-A1:SRRS" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SRS" edges="A1W-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:SSLLSR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="A1W-A1:SSLLSS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SSLS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SSRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A1W-A1:SSRRL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A1W-A1:SSRRSL" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="A1W-A1:SSRS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:SSS" edges="A1W-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:L" edges="A2S-A2 A2-A2W" />
  <route id="A2S-A2:RLLS" edges="A2S-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2S-A2:RLSLR" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSLSR" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A2S-A2:RSLSS" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLRL" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A2S-A2:SRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SRRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSLS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2S-A2:SRSRRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SRSRS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRL" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A2S-A2:SSRRLS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SSRSRSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLLR" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A2W-A2:LRLRS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:LRSRS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSRL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A2W-A2:LSRRLS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:LSRRSLS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A2W-A2:LSRSL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRRL" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A2W-A2:SLRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SLSLLR" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRRSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A2W-A2:SSLSLSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="A2W-A2:SSLSR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRL" edges="B0N-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="B0N-B0:LRRSS" edges="B0N-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:LRSL" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:LRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLR" edges="B0N-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="B0N-B0:RLSR" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="B0N-B0:RLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLRS" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLLSS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SRLR" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLLSS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRL" edges="B2S-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B2S-B2:LRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLRLS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:RLR" edges="B2S-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B2S-B2:RLSLLRRS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:RLSLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:RLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLR" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRRSL" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SLRRSRSL" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLLR" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="B2S-B2:SRLR" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="B2S-B2:SRLS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLLSS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SSRRSS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRLRS" edges="C0E-C0 C0-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:LRRS" edges="C0E-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LRSLS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:LRSRL" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSRSL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0E-C0:LSRSS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRLS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SLRRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:SLSLS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0E-C0:SLSRS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SSLLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C0E-C0:SSLSR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLLS" edges="C0N-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0N-C0:RLRS" edges="C0N-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:RLSLR" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C0N-C0:RLSRRSL" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C0N-C0:RLSRS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:RLSS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSLR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0N-C0:RSLSS" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLRS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRRS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SRSLLR" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C0N-C0:SRSLR" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C0N-C0:SRSLS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SRSRL" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0N-C0:SSRRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SSRSL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRL" edges="C1E-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C1E-C1:LRRLS" edges="C1E-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C1E-C1:LRRSS" edges="C1E-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:LRSRRLS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:LRSRSL" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:LRSS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLR" edges="C1E-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLLS" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SLRL" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="C1E-C1:SLRRSS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C1E-C1:SRLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRL" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLLSS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SSLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLLRS" edges="C2E-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2E-C2:RLLS" edges="C2E-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2E-C2:RLSS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSLLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2E-C2:RSLSR" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C2E-C2:RSLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLRS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SRSLS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:SRSRL" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C2E-C2:SRSRRL" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="C2E-C2:SRSRS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2E-C2:SSRRLS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C2E-C2:SSRSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRLS" edges="C2S-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:LRSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSL" edges="C2S-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2S-C2:LSRSRL" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C2S-C2:LSRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLRRL" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2S-C2:SLLS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:SLSRS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLLRRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SSLLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSLSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SSLSR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C2S-C2:SSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:SSS" depart="0.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:SSR" depart="1.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:SL" depart="1.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:SSR" depart="2.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:SRS" depart="2.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SRS" depart="2.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:SSS" depart="3.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:R" depart="4.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:RLSS" depart="4.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:LS" depart="4.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:SSS" depart="4.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:RS" depart="5.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:SSS" depart="5.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:L" depart="5.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:SLLS" depart="5.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SSS" depart="6.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:SL" depart="6.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:SSS" depart="6.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:SRSS" depart="6.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:SR" depart="6.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:SSS" depart="7.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:SLRS" depart="8.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:L" depart="8.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:SSS" depart="8.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:SSS" depart="8.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:SSS" depart="8.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:SSLR" depart="8.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:LRSS" depart="9.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:L" depart="9.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:SR" depart="9.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:SRSS" depart="10.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:SRS" depart="10.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:LSS" depart="11.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:SL" depart="12.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:SR" depart="12.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:RS" depart="12.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SSLS" depart="12.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:SSRS" depart="13.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:RSS" depart="13.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:SSS" depart="13.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:SSLSLSS" depart="13.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:SRS" depart="13.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:SSL" depart="13.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:R" depart="13.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:SSS" depart="14.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:SSS" depart="14.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:SL" depart="14.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:SSLSS" depart="15.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:RR" depart="15.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:SL" depart="15.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:SSS" depart="16.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:RLSS" depart="16.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:R" depart="16.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:SSLR" depart="17.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:R" depart="17.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SRSRS" depart="17.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:SSS" depart="18.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:SRLS" depart="18.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:LL" depart="19.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:RSS" depart="19.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:LS" depart="19.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:SSS" depart="19.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:LL" depart="19.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:LRSRSL" depart="19.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:SSS" depart="19.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:LSL" depart="20.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:R" depart="20.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:L" depart="20.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:SLSRS" depart="20.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:LS" depart="20.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:SSS" depart="20.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:SSS" depart="22.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:SSRSS" depart="22.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:LRSS" depart="22.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:SSS" depart="23.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:R" depart="24.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:SSRRL" depart="24.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:L" depart="24.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:LL" depart="24.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:SSRRSS" depart="25.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:SR" depart="25.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:SRS" depart="25.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:SSRL" depart="25.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:SR" depart="25.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:R" depart="26.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:SSR" depart="26.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:RSR" depart="26.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:RLR" depart="27.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:SSLLSS" depart="28.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:LRRSS" depart="28.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:R" depart="28.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:L" depart="30.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:SSS" depart="31.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:LS" depart="31.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:SSS" depart="31.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:SSS" depart="31.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:SR" depart="32.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:SLS" depart="32.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:SRSRL" depart="32.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:SSS" depart="33.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:SLSRS" depart="33.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:SRLS" depart="33.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:SLSS" depart="33.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:SSLSR" depart="34.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:SR" depart="34.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:SSS" depart="36.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:L" depart="36.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:RS" depart="36.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:SSS" depart="36.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:SSS" depart="37.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:SSS" depart="37.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:RSLSS" depart="37.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:SSS" depart="37.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:SSS" depart="37.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:SRLLR" depart="37.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:SR" depart="38.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:R" depart="38.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:SLSS" depart="38.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:L" depart="39.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:SSLS" depart="39.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:SR" depart="39.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:SRSLR" depart="39.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:SR" depart="40.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:SR" depart="40.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:SSR" depart="40.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:SSR" depart="40.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:SSR" depart="40.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:SSLSS" depart="40.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:SLSLR" depart="41.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:LS" depart="41.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SL" depart="41.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:SSS" depart="42.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:SSS" depart="42.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:LS" depart="42.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:SSRSRSS" depart="42.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:L" depart="42.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:SSRSS" depart="42.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:LSS" depart="43.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:SR" depart="43.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:SRSLS" depart="43.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:SLSS" depart="43.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:L" depart="44.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:SSS" depart="44.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:SL" depart="44.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:SL" depart="44.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:SR" depart="45.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:SLS" depart="45.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:SSLR" depart="45.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:SLLS" depart="45.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:LRL" depart="45.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:SLSS" depart="46.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:SRSLR" depart="46.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:SSS" depart="46.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:L" depart="46.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:SLSS" depart="47.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:RSR" depart="47.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:SRLS" depart="48.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:SSS" depart="48.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:SSRL" depart="48.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:SLS" depart="49.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:SSS" depart="49.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:R" depart="49.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:SLLR" depart="49.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:L" depart="50.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:SRLS" depart="50.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:SSR" depart="50.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:SSRL" depart="51.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:SLS" depart="51.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:RR" depart="51.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:LSRSS" depart="51.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:SSS" depart="52.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:L" depart="52.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:SSR" depart="53.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:R" depart="53.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:SL" depart="53.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:SSS" depart="54.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:RLSS" depart="54.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:SRS" depart="54.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:LRRSS" depart="54.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:SRSLS" depart="54.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:R" depart="55.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:SSS" depart="55.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:LSL" depart="56.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:SSS" depart="57.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:SSRSRSS" depart="57.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:SLSS" depart="57.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:SSRRSS" depart="57.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:L" depart="58.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:L" depart="59.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:L" depart="59.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:SSRSS" depart="59.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:SR" depart="60.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:SSL" depart="60.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SSS" depart="60.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:SSS" depart="60.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:SSRRSL" depart="60.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:LSL" depart="61.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:SSL" depart="61.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:L" depart="61.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:R" depart="62.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:LS" depart="62.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:SL" depart="62.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:RSS" depart="62.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:SSS" depart="63.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:LRSRS" depart="63.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:L" depart="63.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:SRS" depart="63.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:L" depart="63.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SRS" depart="64.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:SL" depart="64.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:RLSS" depart="64.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:SL" depart="65.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:SLS" depart="65.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:RLLS" depart="66.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:SSS" depart="66.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:L" depart="66.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:SSS" depart="67.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:SSS" depart="67.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:SSS" depart="67.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:SSS" depart="68.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:L" depart="68.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:SSS" depart="68.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:SSLLR" depart="68.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:SSS" depart="68.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:LSRRLS" depart="69.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:SSRS" depart="70.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:LS" depart="70.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:SSRL" depart="71.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:SSS" depart="71.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:SLLS" depart="71.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:LL" depart="72.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:SL" depart="72.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:SSLS" depart="72.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:SR" depart="73.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SSRRSS" depart="73.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:SL" depart="73.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:LRSRS" depart="74.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:SR" depart="74.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:RS" depart="74.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:SSS" depart="74.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:LS" depart="75.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:SLRS" depart="76.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:LSRL" depart="76.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:SLLS" depart="76.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:RSR" depart="76.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:LS" depart="76.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:LSS" depart="77.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:L" depart="77.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:R" depart="77.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:L" depart="78.12" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:SSS" depart="79.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:LSRSS" depart="79.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:L" depart="79.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:SSRS" depart="80.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:SSRSS" depart="80.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:SSS" depart="80.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:SR" depart="80.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:RS" depart="80.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:LL" depart="80.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:SRLS" depart="80.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:LSL" depart="80.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:L" depart="80.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:RR" depart="81.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:RS" depart="81.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:SSS" depart="81.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SSRS" depart="81.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:L" depart="82.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:R" depart="82.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:SSS" depart="82.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:SL" depart="82.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:SSS" depart="83.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:SSRS" depart="84.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SSL" depart="84.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:SLSS" depart="85.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:SRLS" depart="85.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:SR" depart="85.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:SSRL" depart="85.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:R" depart="85.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:R" depart="86.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:SSS" depart="86.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:LL" depart="86.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:R" depart="87.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:RSS" depart="87.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:LS" depart="87.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:SSLS" depart="88.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:SSS" depart="88.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:L" depart="88.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:SRS" depart="88.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:L" depart="89.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:L" depart="89.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:SSS" depart="89.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:R" depart="89.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:SRSS" depart="89.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:SSLSR" depart="89.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:SRRL" depart="89.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:SSS" depart="90.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:RS" depart="91.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:L" depart="91.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:SSS" depart="91.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:SR" depart="91.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:RSS" depart="92.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:SR" depart="92.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:SSS" depart="92.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:LS" depart="92.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:LS" depart="93.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:R" depart="93.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:SSLLRRS" depart="93.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:L" depart="93.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:RS" depart="93.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:SSRS" depart="94.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:SSRS" depart="94.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:SSS" depart="94.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:R" depart="95.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:L" depart="95.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:SL" depart="95.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:LL" depart="95.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:SSRRSS" depart="95.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:SL" depart="96.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:R" depart="96.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:SL" depart="96.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SSS" depart="97.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:RS" depart="97.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:LSS" depart="97.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:R" depart="98.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:LS" depart="98.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SL" depart="98.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:LS" depart="98.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:SSS" depart="99.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:SRS" depart="99.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SSS" depart="99.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:R" depart="99.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:SSLS" depart="99.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:SL" depart="100.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:SSS" depart="100.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:SRSRS" depart="101.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:L" depart="101.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:LSRL" depart="102.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:LRSS" depart="102.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:SRSS" depart="102.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:LSL" depart="102.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:RSLLSS" depart="102.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:SL" depart="102.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SL" depart="103.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:SLS" depart="103.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:SSS" depart="104.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:SSS" depart="104.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:SLS" depart="104.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:RS" depart="106.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:SLS" depart="106.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:SSLSLSLR" depart="106.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:LSS" depart="107.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:SSLSS" depart="107.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:L" depart="107.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:LL" depart="107.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:SRSS" depart="107.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:SL" depart="108.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:SLLS" depart="109.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:LL" depart="109.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:SSS" depart="109.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:SSS" depart="109.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:SSS" depart="109.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:LS" depart="110.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:L" depart="110.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:LL" depart="110.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:R" depart="110.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:SSLSR" depart="111.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:L" depart="111.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:SSLR" depart="111.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:LSS" depart="112.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:SLSRS" depart="112.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:SRS" depart="113.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:SSRS" depart="113.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:SSRL" depart="113.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:SL" depart="113.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:SSS" depart="114.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:SL" depart="115.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:SSR" depart="116.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:RS" depart="116.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:R" depart="116.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:SRLR" depart="116.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:LL" depart="116.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:RS" depart="117.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:SR" depart="118.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:LRRSS" depart="118.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:SR" depart="119.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:SR" depart="119.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SLRS" depart="120.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:RSS" depart="121.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:SLRRSS" depart="121.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:SSS" depart="121.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:RLR" depart="122.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:R" depart="122.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:RS" depart="122.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:RS" depart="123.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:SSS" depart="124.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:L" depart="124.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:SRS" depart="124.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:SL" depart="124.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:R" depart="124.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:SLLS" depart="124.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:SRRS" depart="124.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:SSLS" depart="125.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:SSS" depart="125.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:SSS" depart="126.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:SR" depart="126.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:SSS" depart="126.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:LL" depart="126.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SL" depart="127.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:LS" depart="127.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:SSS" depart="127.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:SSL" depart="127.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:SRSS" depart="128.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:SSS" depart="128.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:RLSS" depart="128.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:SSR" depart="129.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:R" depart="129.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:R" depart="129.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:SLSS" depart="130.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:SSRS" depart="130.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:LL" depart="130.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:RSS" depart="131.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:SSS" depart="131.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:R" depart="131.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:LSS" depart="131.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:SRSS" depart="131.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:LSL" depart="132.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:SRSS" depart="132.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:RSR" depart="132.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:RR" depart="133.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:SSR" depart="133.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:L" depart="133.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:RSLSS" depart="134.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:RSLR" depart="134.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:RLSS" depart="134.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:L" depart="134.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:R" depart="134.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:SRSRRL" depart="134.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:SSR" depart="135.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:SSS" depart="135.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:SSRS" depart="135.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:RR" depart="135.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:RSS" depart="136.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:RSS" depart="136.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:SRRS" depart="136.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:LS" depart="139.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:SLS" depart="139.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:L" depart="139.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:SSS" depart="139.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:L" depart="140.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:RLSR" depart="140.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:SSS" depart="140.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:SLSLLR" depart="140.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:SR" depart="140.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:RLSS" depart="141.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:SR" depart="143.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:LRSS" depart="143.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:SLRRSL" depart="143.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:L" depart="143.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:LRLRS" depart="144.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:SRRS" depart="144.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:SSS" depart="145.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:SLS" depart="147.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:LL" depart="147.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:SSL" depart="147.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:SSS" depart="149.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:RR" depart="149.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:RSS" depart="150.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:SSL" depart="150.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:SSS" depart="150.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:RLSS" depart="150.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:LS" depart="150.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:R" depart="151.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:SLRS" depart="151.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:LL" depart="152.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:RS" depart="152.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:SLRRL" depart="152.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:RSR" depart="153.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:SRSS" depart="153.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:LRSS" depart="154.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:SSS" depart="154.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:LL" depart="155.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:LS" depart="155.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:SSR" depart="155.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:LS" depart="156.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:LSS" depart="156.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:SSRS" depart="156.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:SL" depart="156.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:SSS" depart="156.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:SSS" depart="156.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:LS" depart="157.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:RSS" depart="157.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:SSL" depart="158.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:SSRSS" depart="158.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:SSS" depart="158.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:SSRS" depart="158.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:SSRL" depart="159.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:SSS" depart="160.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:SSS" depart="161.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:R" depart="161.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:LRL" depart="161.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:SRRLS" depart="162.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:SSR" depart="163.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:RS" depart="164.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:SSS" depart="165.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:SSS" depart="165.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:R" depart="166.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:SRS" depart="166.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:L" depart="166.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:SRSLS" depart="166.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:RLSS" depart="167.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:SLRLS" depart="167.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:R" depart="167.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:R" depart="167.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:RSS" depart="167.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:SSS" depart="167.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:SR" depart="167.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:SSS" depart="168.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:LSRSS" depart="169.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:SL" depart="169.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:SSLS" depart="170.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:SL" depart="171.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:SSS" depart="171.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:SR" depart="172.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:RR" depart="172.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:RLSS" depart="172.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:L" depart="172.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:LRSS" depart="173.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:SSS" depart="173.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:SSS" depart="174.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:SR" depart="174.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SSS" depart="175.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:SSR" depart="176.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:SRSRS" depart="176.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:SRS" depart="176.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:LS" depart="177.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:RS" depart="177.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:SSR" depart="177.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:SSR" depart="177.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:L" depart="177.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:LS" depart="179.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:SSS" depart="179.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:RR" depart="180.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:SR" depart="180.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:SSS" depart="181.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SSRL" depart="181.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:SSRRSS" depart="182.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SR" depart="182.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:SSS" depart="183.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:SLRRS" depart="183.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SSLSR" depart="183.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:SSS" depart="184.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:SSS" depart="184.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:SSR" depart="184.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:SRLS" depart="184.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:SSS" depart="185.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:R" depart="185.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:R" depart="185.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:SSL" depart="185.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:RS" depart="185.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:LRLS" depart="186.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:SSL" depart="186.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:R" depart="186.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:R" depart="186.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:RS" depart="187.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:SSS" depart="188.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:SRS" depart="188.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:R" depart="188.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:SLLS" depart="189.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:SSS" depart="189.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:SSS" depart="189.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:SLS" depart="189.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:SSS" depart="190.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:LS" depart="191.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:L" depart="191.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:LSS" depart="192.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:RR" depart="192.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:SL" depart="192.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:L" depart="194.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:SR" depart="194.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:SSS" depart="195.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:SSS" depart="195.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:LL" depart="196.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:RSS" depart="196.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:LSS" depart="196.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:SSS" depart="198.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:SSS" depart="199.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:L" depart="199.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:RSS" depart="199.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:LL" depart="199.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:SSS" depart="199.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:SRLS" depart="199.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:SRS" depart="199.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:SSS" depart="200.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:SSS" depart="200.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:LRRSS" depart="201.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:SSS" depart="201.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:L" depart="201.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:R" depart="202.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:SR" depart="202.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:SRS" depart="202.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:SR" depart="202.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:L" depart="202.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:SRRL" depart="204.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:SL" depart="204.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:R" depart="204.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:RS" depart="205.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:SRSS" depart="205.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:R" depart="205.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:RSLR" depart="205.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:LL" depart="206.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:SSS" depart="206.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:SSS" depart="206.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:SR" depart="208.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:L" depart="209.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:SRSLLR" depart="209.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:SSS" depart="210.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:SRSS" depart="210.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:SSR" depart="210.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:LS" depart="211.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:RR" depart="211.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:LS" depart="212.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:SLRS" depart="212.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:LSS" depart="212.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:SRLLS" depart="212.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:SSS" depart="212.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:RLSS" depart="213.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:SRS" depart="213.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:LS" depart="213.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:RSR" depart="213.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:RR" depart="214.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:RLSS" depart="214.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:L" depart="216.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:L" depart="217.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:RS" depart="218.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:LSRSS" depart="218.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SSS" depart="219.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:SRSS" depart="219.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:SLSS" depart="219.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:SRLLS" depart="220.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:SSS" depart="220.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:SSLLSS" depart="220.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:SRSS" depart="220.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:LSS" depart="220.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:SLS" depart="221.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:R" depart="221.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:SSS" depart="221.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:SLS" depart="222.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:L" depart="222.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:SSS" depart="223.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:L" depart="223.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:RR" depart="224.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:RS" depart="224.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:L" depart="224.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:SSR" depart="224.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:SL" depart="224.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:RSS" depart="224.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:R" depart="225.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:SSLR" depart="225.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:RLSS" depart="225.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:L" depart="226.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:LS" depart="227.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:RR" depart="227.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:RR" depart="227.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:SR" depart="227.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:LS" depart="229.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:SRSRS" depart="229.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:RLRS" depart="229.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:SSS" depart="229.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:RSR" depart="229.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:RS" depart="230.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:LS" depart="230.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:SSS" depart="230.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:SSRSRSRRSS" depart="230.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SLRL" depart="231.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:LRSL" depart="231.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:RSS" depart="231.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:SRSS" depart="232.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:SSS" depart="232.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:SSS" depart="232.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:SSS" depart="232.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:L" depart="233.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:LSRL" depart="234.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:SRS" depart="234.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:RR" depart="234.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:LSS" depart="234.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:SSLSLSS" depart="235.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:SSS" depart="235.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:SL" depart="235.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:RSLSR" depart="237.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:SL" depart="237.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:SSS" depart="237.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:LL" depart="238.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:SSS" depart="238.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:LS" depart="238.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:SSS" depart="238.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:L" depart="238.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:L" depart="239.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:SRLRS" depart="240.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:LSS" depart="240.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:SSS" depart="240.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SSLSLSS" depart="240.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:SRRS" depart="241.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:SSRL" depart="241.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:SSL" depart="241.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:LS" depart="241.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:SRRS" depart="241.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:L" depart="241.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:R" depart="242.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSRSL" depart="242.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:LSRSS" depart="242.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:SRS" depart="243.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:R" depart="243.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:SSS" depart="243.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:L" depart="243.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SL" depart="243.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:RSS" depart="244.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:L" depart="244.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:LL" depart="244.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:SSLSS" depart="244.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:SRS" depart="244.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSRL" depart="245.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:LS" depart="245.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:SSS" depart="246.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:L" depart="246.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:R" depart="247.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SSS" depart="247.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:SRSRS" depart="248.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:L" depart="248.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:SSR" depart="248.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:SSS" depart="248.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:SSS" depart="249.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:SRS" depart="250.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:RR" depart="250.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SSRL" depart="251.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:SSS" depart="251.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:SSS" depart="251.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:R" depart="251.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:SSS" depart="252.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SSS" depart="252.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:RS" depart="252.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:SR" depart="253.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:SSR" depart="253.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:RSS" depart="253.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:LRRLS" depart="253.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:SSS" depart="253.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:SSS" depart="253.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:R" depart="253.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:LSS" depart="254.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SSS" depart="254.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:SSS" depart="254.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:SSR" depart="255.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:SSS" depart="255.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:SSS" depart="255.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:SLS" depart="255.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:SSR" depart="256.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SSLSLSR" depart="256.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:SLSLLR" depart="257.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:SLS" depart="258.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:SSRL" depart="258.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SL" depart="259.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:RSS" depart="259.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:SSLR" depart="260.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:SSS" depart="260.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:LS" depart="260.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:LS" depart="260.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:SSS" depart="261.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:SSS" depart="261.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:SSS" depart="262.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:SSS" depart="263.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:SR" depart="263.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:LL" depart="263.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:SSRS" depart="263.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:SLS" depart="263.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:LL" depart="263.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:RLLS" depart="264.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:SSS" depart="264.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:SR" depart="264.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:SSS" depart="266.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:SRS" depart="267.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:SSS" depart="267.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:L" depart="267.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:SLS" depart="268.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:SLSS" depart="268.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:SL" depart="268.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:RR" depart="269.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:L" depart="269.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:SLSS" depart="270.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:SRSS" depart="270.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:SSS" depart="270.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:R" depart="270.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:SSS" depart="270.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.88" type="cav" route="A2S-A2:SSRSS" depart="270.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:LS" depart="271.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:SLSS" depart="272.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:RSR" depart="272.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:LRLLR" depart="272.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:SLRS" depart="272.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:SSS" depart="273.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:SSS" depart="273.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:LRSS" depart="274.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:LSS" depart="274.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:LS" depart="275.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:RR" depart="275.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:SLRL" depart="276.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:L" depart="276.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:SSS" depart="277.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:R" depart="277.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:RS" depart="278.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:SSS" depart="278.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:SSLLRS" depart="279.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:SRRS" depart="279.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:R" depart="280.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:LS" depart="280.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:RLSLR" depart="280.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:SRLR" depart="280.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:LSL" depart="280.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:SL" depart="281.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:LSS" depart="281.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:SSS" depart="282.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:RSR" depart="282.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:SSRL" depart="282.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:L" depart="282.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:SSS" depart="284.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:SSS" depart="284.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:SR" depart="285.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:LRRSS" depart="286.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:LS" depart="286.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:SSLR" depart="287.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:RSS" depart="290.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:SSRS" depart="291.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:SRS" depart="291.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:RS" depart="291.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:RSS" depart="291.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:RS" depart="291.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:L" depart="291.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.89" type="cav" route="A2S-A2:RLSLR" depart="292.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:SSS" depart="292.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:LSS" depart="292.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:SRS" depart="293.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.90" type="cav" route="A2S-A2:SRRS" depart="293.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:SSRL" depart="294.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:RR" depart="295.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.91" type="cav" route="A2S-A2:SRLRL" depart="296.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:LS" depart="296.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:SRSRS" depart="296.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:LRL" depart="297.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:SSR" depart="297.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:SRRS" depart="297.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:SSR" depart="297.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:LL" depart="297.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.92" type="cav" route="A2S-A2:SSS" depart="298.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:R" depart="298.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:RR" depart="298.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:SLSS" depart="298.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:SSS" depart="298.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:SRLLSS" depart="299.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:SSS" depart="299.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:R" depart="300.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:SSLR" depart="300.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:SSS" depart="300.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:LS" depart="301.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:SLRS" depart="301.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:RLSS" depart="301.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.93" type="cav" route="A2S-A2:SSL" depart="301.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:SSLR" depart="301.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:SSLLSS" depart="301.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:LL" depart="301.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:SSL" depart="302.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:SRLR" depart="302.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:RSR" depart="303.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:SSS" depart="303.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:RR" depart="304.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:LSS" depart="304.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:LS" depart="304.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:RLSS" depart="304.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:SSL" depart="305.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:SSS" depart="305.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:SSS" depart="305.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:SLLS" depart="306.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:R" depart="306.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:SLLR" depart="306.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:SSLLSS" depart="306.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:RR" depart="306.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:SRSS" depart="307.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:SSS" depart="307.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:SR" depart="308.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:SLS" depart="308.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.94" type="cav" route="A2S-A2:SL" depart="309.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:R" depart="309.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:LSS" depart="309.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:SSS" depart="310.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:RLRS" depart="310.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:SSS" depart="310.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:SSR" depart="311.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.95" type="cav" route="A2S-A2:SRSLS" depart="311.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:RLSS" depart="311.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:SSS" depart="311.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:SSS" depart="311.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:SLSS" depart="312.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:L" depart="312.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SSS" depart="312.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:LSS" depart="314.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:RR" depart="314.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:LRSS" depart="314.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:RSR" depart="314.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.96" type="cav" route="A2S-A2:L" depart="314.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:SR" depart="314.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.97" type="cav" route="A2S-A2:SRSRS" depart="314.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:L" depart="316.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:L" depart="316.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:R" depart="316.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:LL" depart="316.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:SLLS" depart="316.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:RS" depart="317.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:SSS" depart="318.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:LRSS" depart="318.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:LL" depart="318.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:LRL" depart="319.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:SRS" depart="319.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:SSLSS" depart="320.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:SLLS" depart="320.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:SL" depart="320.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:SSR" depart="320.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.98" type="cav" route="A2S-A2:SSS" depart="320.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:SSS" depart="321.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:SRS" depart="321.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:SSS" depart="321.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:SSR" depart="321.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:SSS" depart="322.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.99" type="cav" route="A2S-A2:SRSS" depart="322.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:SSS" depart="322.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:SR" depart="323.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:SSS" depart="323.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:RLSS" depart="323.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:LS" depart="324.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:SR" depart="324.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.100" type="cav" route="A2S-A2:RSR" depart="325.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:SLS" depart="325.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:RS" depart="327.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:R" depart="327.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:RR" depart="327.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:LSS" depart="328.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:RLSR" depart="329.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:SLLS" depart="329.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:SSLS" depart="329.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:RS" depart="330.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:R" depart="330.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:RLLRLS" depart="330.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:RSS" depart="331.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.101" type="cav" route="A2S-A2:SSS" depart="331.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.82" type="cav" route="C0E-C0:SLSS" depart="331.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:SSS" depart="331.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:SSS" depart="332.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:RSS" depart="332.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:SSS" depart="333.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:RR" depart="334.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.102" type="cav" route="A2S-A2:L" depart="334.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SSLR" depart="335.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:SSS" depart="335.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.83" type="cav" route="C0E-C0:SR" depart="336.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:SSLLSS" depart="336.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:L" depart="336.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:SSRSL" depart="336.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:SRLLR" depart="336.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:L" depart="336.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:L" depart="337.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:L" depart="337.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.90" type="cav" route="C1E-C1:SSLS" depart="338.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:SR" depart="338.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:SSS" depart="338.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:RSS" depart="339.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:RSR" depart="339.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.84" type="cav" route="C0E-C0:SLLS" depart="339.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:SRSS" depart="339.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.91" type="cav" route="C1E-C1:RS" depart="340.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.85" type="cav" route="C0E-C0:SR" depart="340.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:R" depart="340.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:RSR" depart="340.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:LRSS" depart="341.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:SSR" depart="341.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:L" depart="341.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.86" type="cav" route="C0E-C0:LRRS" depart="342.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.92" type="cav" route="C1E-C1:SSS" depart="342.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:SSS" depart="343.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.87" type="cav" route="C0E-C0:SSS" depart="343.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:RR" depart="343.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:RS" depart="343.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:SRSS" depart="343.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:RSS" depart="343.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.93" type="cav" route="C1E-C1:SSS" depart="344.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:L" depart="344.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:SRLRS" depart="344.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:SSL" depart="344.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:LL" depart="344.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:SLSRS" depart="345.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:SSS" depart="345.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:SSLS" depart="345.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:SSS" depart="346.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:LS" depart="347.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:SLLS" depart="347.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.94" type="cav" route="C1E-C1:LL" depart="348.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.88" type="cav" route="C0E-C0:SSLSS" depart="348.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.103" type="cav" route="A2S-A2:SSS" depart="348.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:SSS" depart="348.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:SSS" depart="349.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:SSR" depart="349.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:SSL" depart="349.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:L" depart="350.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:SSRRLS" depart="350.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:SRRS" depart="351.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:SSS" depart="351.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:SR" depart="351.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:SLSS" depart="351.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.95" type="cav" route="C1E-C1:SSS" depart="351.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.89" type="cav" route="C0E-C0:SSS" depart="351.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:L" depart="352.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:SSRS" depart="352.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:RLSLSS" depart="353.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:LSL" depart="353.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:SSRS" depart="353.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:SSS" depart="354.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:RS" depart="354.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:RR" depart="354.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:SSS" depart="354.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:SLS" depart="355.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:L" depart="355.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:SSRL" depart="356.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:SLLS" depart="356.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:RLSS" depart="356.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:LL" depart="356.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:LS" depart="357.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.104" type="cav" route="A2S-A2:RSS" depart="357.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:LS" depart="357.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.81" type="cav" route="A0W-A0:L" depart="357.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:SRS" depart="358.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:SSRS" depart="358.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.84" type="cav" route="B2S-B2:SRS" depart="359.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.85" type="cav" route="B2S-B2:RLLRLS" depart="359.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.105" type="cav" route="A2S-A2:SL" depart="359.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.106" type="cav" route="A2S-A2:L" depart="359.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:SL" depart="359.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:SRLS" depart="359.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.86" type="cav" route="B2S-B2:LRL" depart="360.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSS" depart="360.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:SSS" depart="360.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:RLLSRL" depart="360.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.107" type="cav" route="A2S-A2:RSS" depart="361.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.90" type="cav" route="C0E-C0:R" depart="361.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.87" type="cav" route="B2S-B2:SRLLR" depart="362.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:SSS" depart="363.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:LS" depart="363.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.96" type="cav" route="C1E-C1:LS" depart="363.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:SLLR" depart="363.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:RSR" depart="364.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.97" type="cav" route="C2E-C2:L" depart="364.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.98" type="cav" route="C2E-C2:L" depart="364.12" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:R" depart="365.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:SSLSR" depart="365.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:SLRS" depart="366.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:SSRSL" depart="366.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.99" type="cav" route="C2E-C2:SSL" depart="366.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:RSS" depart="367.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.100" type="cav" route="C2E-C2:RSS" depart="367.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.108" type="cav" route="A2S-A2:SL" depart="367.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.82" type="cav" route="A0W-A0:SSS" depart="368.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.109" type="cav" route="A2S-A2:SRSLS" depart="369.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.97" type="cav" route="C1E-C1:RR" depart="369.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.91" type="cav" route="C0E-C0:SSR" depart="370.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.98" type="cav" route="C1E-C1:SSS" depart="370.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.99" type="cav" route="C1E-C1:SSS" depart="370.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.88" type="cav" route="B2S-B2:SSS" depart="370.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:RS" depart="370.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.100" type="cav" route="C1E-C1:SRS" depart="370.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.92" type="cav" route="C0E-C0:LSL" depart="371.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.89" type="cav" route="B2S-B2:SRS" depart="371.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:SSS" depart="372.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:LL" depart="372.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.101" type="cav" route="C2E-C2:RSS" depart="372.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.101" type="cav" route="C1E-C1:SSRS" depart="373.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.93" type="cav" route="C0E-C0:LSS" depart="373.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:LS" depart="373.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:LSRSRL" depart="374.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:LL" depart="374.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:SSLSS" depart="375.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:SLRL" depart="375.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:SSS" depart="375.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:SR" depart="375.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.83" type="cav" route="A0W-A0:SSS" depart="375.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:SSL" depart="376.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:SSS" depart="376.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.94" type="cav" route="C0E-C0:R" depart="376.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.84" type="cav" route="A0W-A0:RR" depart="377.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.85" type="cav" route="A0W-A0:SSL" depart="377.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:L" depart="377.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:L" depart="377.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.90" type="cav" route="B2S-B2:RS" depart="377.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.102" type="cav" route="C1E-C1:SSLLR" depart="377.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:SSLS" depart="378.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.103" type="cav" route="C1E-C1:SSLS" depart="378.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.95" type="cav" route="C0E-C0:SSS" depart="379.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.96" type="cav" route="C0E-C0:R" depart="379.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:RS" depart="380.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:SSR" depart="380.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.86" type="cav" route="A0W-A0:RSLSS" depart="380.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:SSS" depart="380.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.91" type="cav" route="B2S-B2:RLSLLRRS" depart="380.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:RS" depart="380.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.104" type="cav" route="C1E-C1:SSRS" depart="380.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:SLSLS" depart="380.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:SSS" depart="381.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.92" type="cav" route="B2S-B2:SLRS" depart="381.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:RSS" depart="381.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.87" type="cav" route="A0W-A0:SSS" depart="381.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.93" type="cav" route="B2S-B2:SSS" depart="381.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.110" type="cav" route="A2S-A2:SL" depart="381.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.88" type="cav" route="A0W-A0:RR" depart="382.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:SSS" depart="382.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:L" depart="382.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.89" type="cav" route="A0W-A0:SSRSL" depart="383.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.102" type="cav" route="C2E-C2:SSRSS" depart="383.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.103" type="cav" route="C2E-C2:SL" depart="383.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:LL" depart="383.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.90" type="cav" route="A0W-A0:SRRS" depart="383.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.104" type="cav" route="C2E-C2:SRSS" depart="383.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:SSS" depart="384.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.97" type="cav" route="C0E-C0:SSR" depart="384.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:SSLSS" depart="384.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:R" depart="384.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.94" type="cav" route="B2S-B2:SSLS" depart="385.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:SR" depart="385.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:LL" depart="385.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:SSS" depart="385.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.91" type="cav" route="A0W-A0:RLSS" depart="386.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.105" type="cav" route="C1E-C1:LS" depart="386.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.92" type="cav" route="A0W-A0:RSLR" depart="387.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.95" type="cav" route="B2S-B2:SSS" depart="387.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.96" type="cav" route="B2S-B2:SLS" depart="387.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.106" type="cav" route="C1E-C1:SLS" depart="387.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:SLSS" depart="388.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.93" type="cav" route="A0W-A0:RR" depart="388.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.98" type="cav" route="C0E-C0:SR" depart="388.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.92" type="cav" route="A0N-A0:LSL" depart="388.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:LRSS" depart="389.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.93" type="cav" route="A0N-A0:SSLSLSS" depart="389.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SRSS" depart="389.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.94" type="cav" route="A0W-A0:L" depart="389.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:SSS" depart="390.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.99" type="cav" route="C0E-C0:SR" depart="390.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:RSLSS" depart="390.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.105" type="cav" route="C2E-C2:L" depart="390.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:SSS" depart="390.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:R" depart="391.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.106" type="cav" route="C2E-C2:L" depart="391.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:SSS" depart="391.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:SSS" depart="391.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:LS" depart="391.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.95" type="cav" route="A0W-A0:SL" depart="392.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.97" type="cav" route="B2S-B2:LS" depart="392.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.94" type="cav" route="A0N-A0:SSLSS" depart="392.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.96" type="cav" route="A0W-A0:RSR" depart="393.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.107" type="cav" route="C2E-C2:L" depart="393.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:SSR" depart="393.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.100" type="cav" route="C0E-C0:R" depart="394.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:SRS" depart="394.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.108" type="cav" route="C2E-C2:SL" depart="394.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.101" type="cav" route="C0E-C0:SSS" depart="395.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.95" type="cav" route="A0N-A0:R" depart="395.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.97" type="cav" route="A0W-A0:RSS" depart="395.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.96" type="cav" route="A0N-A0:R" depart="395.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.107" type="cav" route="C1E-C1:LRRLS" depart="395.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:LRLS" depart="395.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.108" type="cav" route="C1E-C1:RR" depart="396.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.111" type="cav" route="A2S-A2:RSLSS" depart="396.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.109" type="cav" route="C2E-C2:SSS" depart="396.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:SRS" depart="397.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.110" type="cav" route="C2E-C2:RSS" depart="397.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.97" type="cav" route="A0N-A0:R" depart="397.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:SRSS" depart="397.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:L" depart="398.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.98" type="cav" route="B2S-B2:SRRS" depart="399.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.98" type="cav" route="A0N-A0:R" depart="399.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.99" type="cav" route="A0N-A0:LL" depart="399.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:SSS" depart="400.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:SLSRRSS" depart="400.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.100" type="cav" route="A0N-A0:LRSS" depart="400.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.98" type="cav" route="A0W-A0:RSS" depart="400.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.111" type="cav" route="C2E-C2:RR" depart="401.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.112" type="cav" route="C2E-C2:L" depart="401.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:SR" depart="402.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.99" type="cav" route="A0W-A0:SL" depart="402.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.109" type="cav" route="C1E-C1:SSS" depart="402.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:SSS" depart="402.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.112" type="cav" route="A2S-A2:SSS" depart="402.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.100" type="cav" route="A0W-A0:SSS" depart="402.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.99" type="cav" route="B2S-B2:RS" depart="403.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.102" type="cav" route="C0E-C0:R" depart="404.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.110" type="cav" route="C1E-C1:SSS" depart="404.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.113" type="cav" route="A2S-A2:SSS" depart="404.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:SR" depart="404.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.114" type="cav" route="A2S-A2:SRRS" depart="404.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.111" type="cav" route="C1E-C1:RS" depart="404.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:SSS" depart="405.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.101" type="cav" route="A0N-A0:SSLLSS" depart="405.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.101" type="cav" route="A0W-A0:RLSLLR" depart="405.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:SLS" depart="405.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.102" type="cav" route="A0N-A0:SSLLSRL" depart="405.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:SR" depart="406.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.103" type="cav" route="A0N-A0:SSS" depart="406.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.103" type="cav" route="C0E-C0:SR" depart="407.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:RLLSS" depart="407.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:SSLR" depart="407.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.115" type="cav" route="A2S-A2:SL" depart="407.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.112" type="cav" route="C1E-C1:RR" depart="408.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:RSS" depart="409.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.100" type="cav" route="B2S-B2:SSS" depart="409.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.113" type="cav" route="C2E-C2:SSL" depart="410.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.104" type="cav" route="A0N-A0:SR" depart="410.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:SL" depart="410.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.90" type="cav" route="A1W-A1:RR" depart="410.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.102" type="cav" route="A0W-A0:SL" depart="410.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:SSR" depart="411.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:LSS" depart="411.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:SSS" depart="411.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.104" type="cav" route="C0E-C0:SSS" depart="411.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.114" type="cav" route="C2E-C2:SL" depart="411.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.91" type="cav" route="A1W-A1:SLRRSL" depart="412.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.103" type="cav" route="A0W-A0:SRSS" depart="412.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.91" type="cav" route="B0N-B0:SRS" depart="413.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:SSS" depart="413.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.101" type="cav" route="B2S-B2:RS" depart="413.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.113" type="cav" route="C1E-C1:SRLS" depart="413.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.105" type="cav" route="A0N-A0:SSS" depart="413.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.106" type="cav" route="A0N-A0:R" depart="413.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:SL" depart="414.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.114" type="cav" route="C1E-C1:LL" depart="414.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.107" type="cav" route="A0N-A0:SR" depart="414.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.116" type="cav" route="A2S-A2:SSS" depart="415.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.92" type="cav" route="A1W-A1:SSS" depart="416.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.105" type="cav" route="C0E-C0:R" depart="416.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:L" depart="417.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.102" type="cav" route="B2S-B2:RS" depart="417.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.103" type="cav" route="B2S-B2:LS" depart="418.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.93" type="cav" route="A1W-A1:SSS" depart="418.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:L" depart="419.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.108" type="cav" route="A0N-A0:R" depart="419.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.92" type="cav" route="B0N-B0:SSS" depart="419.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.93" type="cav" route="B0N-B0:RLSS" depart="419.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:SSS" depart="420.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.115" type="cav" route="C1E-C1:SSS" depart="420.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.106" type="cav" route="C0E-C0:SSLR" depart="421.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.116" type="cav" route="C1E-C1:SSS" depart="421.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.94" type="cav" route="B0N-B0:SRS" depart="422.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:LSS" depart="422.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.104" type="cav" route="A0W-A0:SL" depart="422.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.95" type="cav" route="B0N-B0:SRS" depart="422.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.107" type="cav" route="C0E-C0:SSR" depart="423.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:SSS" depart="423.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.108" type="cav" route="C0E-C0:SSS" depart="423.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:SSR" depart="423.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.109" type="cav" route="C0E-C0:SSLR" depart="423.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.96" type="cav" route="C2S-C2:SSR" depart="423.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.110" type="cav" route="C0E-C0:SSS" depart="425.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:LSS" depart="426.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:SSS" depart="426.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.96" type="cav" route="B0N-B0:LS" depart="427.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.117" type="cav" route="A2S-A2:SSS" depart="427.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:SSR" depart="427.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:R" depart="427.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.118" type="cav" route="A2S-A2:RSS" depart="427.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.104" type="cav" route="B2S-B2:SSS" depart="427.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.119" type="cav" route="A2S-A2:L" depart="427.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.115" type="cav" route="C2E-C2:RLLS" depart="427.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.106" type="cav" route="C0N-C0:SSL" depart="428.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.117" type="cav" route="C1E-C1:RS" depart="428.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:R" depart="429.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:SSS" depart="429.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.97" type="cav" route="C2S-C2:SSS" depart="429.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.109" type="cav" route="A0N-A0:SR" depart="430.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.116" type="cav" route="C2E-C2:SSL" depart="432.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.97" type="cav" route="B0N-B0:RS" depart="432.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.98" type="cav" route="C2S-C2:SLSRS" depart="432.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.105" type="cav" route="A0W-A0:SSS" depart="433.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.94" type="cav" route="A1W-A1:RLSLSS" depart="433.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.99" type="cav" route="C2S-C2:SLSS" depart="434.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:R" depart="435.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.105" type="cav" route="B2S-B2:SLS" depart="435.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.120" type="cav" route="A2S-A2:SSS" depart="435.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.107" type="cav" route="C0N-C0:L" depart="435.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.100" type="cav" route="C2S-C2:SLRS" depart="435.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.98" type="cav" route="B0N-B0:SSS" depart="435.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:R" depart="435.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.110" type="cav" route="A0N-A0:R" depart="436.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.108" type="cav" route="C0N-C0:RSR" depart="436.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.121" type="cav" route="A2S-A2:SSS" depart="436.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.99" type="cav" route="B0N-B0:RS" depart="436.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.117" type="cav" route="C2E-C2:RR" depart="437.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.100" type="cav" route="B0N-B0:LS" depart="437.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:SLSS" depart="437.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.122" type="cav" route="A2S-A2:L" depart="438.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.123" type="cav" route="A2S-A2:SSRL" depart="438.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:SSS" depart="439.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:SSS" depart="439.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.101" type="cav" route="B0N-B0:SLS" depart="440.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.101" type="cav" route="C2S-C2:SSS" depart="440.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.118" type="cav" route="C1E-C1:SSRS" depart="440.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.95" type="cav" route="A1W-A1:SLLS" depart="441.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.102" type="cav" route="B0N-B0:SSS" depart="441.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.124" type="cav" route="A2S-A2:SSS" depart="441.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.111" type="cav" route="C0E-C0:SLRS" depart="442.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.106" type="cav" route="A0W-A0:SRSS" depart="443.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.96" type="cav" route="A1W-A1:SLS" depart="443.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.125" type="cav" route="A2S-A2:L" depart="443.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.97" type="cav" route="A1W-A1:LS" depart="443.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.102" type="cav" route="C2S-C2:SLLS" depart="444.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.106" type="cav" route="B2S-B2:LS" depart="444.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.103" type="cav" route="B0N-B0:SSS" depart="444.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.107" type="cav" route="A0W-A0:SSL" depart="445.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.111" type="cav" route="A0N-A0:SR" depart="446.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.126" type="cav" route="A2S-A2:SRSRRL" depart="446.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.109" type="cav" route="C0N-C0:L" depart="447.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.112" type="cav" route="C0E-C0:SSLSR" depart="447.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.107" type="cav" route="B2S-B2:SSS" depart="447.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.108" type="cav" route="A0W-A0:L" depart="447.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.109" type="cav" route="A0W-A0:RSS" depart="447.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.110" type="cav" route="C0N-C0:SRSRL" depart="448.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.103" type="cav" route="C2S-C2:R" depart="448.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.98" type="cav" route="A1W-A1:LRSS" depart="448.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.118" type="cav" route="C2E-C2:SSRRSS" depart="449.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.99" type="cav" route="A1W-A1:LS" depart="449.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.110" type="cav" route="A0W-A0:SSS" depart="449.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.100" type="cav" route="A1W-A1:SSRS" depart="449.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.112" type="cav" route="A0N-A0:SSR" depart="449.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:LL" depart="449.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.111" type="cav" route="A0W-A0:L" depart="450.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.113" type="cav" route="A0N-A0:SSS" depart="450.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.101" type="cav" route="A1W-A1:SLS" depart="450.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.104" type="cav" route="B0N-B0:SSS" depart="451.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.113" type="cav" route="C0E-C0:SR" depart="451.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.119" type="cav" route="C2E-C2:L" depart="451.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.104" type="cav" route="C2S-C2:LL" depart="451.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.127" type="cav" route="A2S-A2:L" depart="451.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.111" type="cav" route="C0N-C0:RSS" depart="453.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.102" type="cav" route="A1W-A1:SSRRL" depart="453.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.114" type="cav" route="A0N-A0:SR" depart="453.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.128" type="cav" route="A2S-A2:SRSS" depart="453.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.103" type="cav" route="A1W-A1:SRRS" depart="454.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.119" type="cav" route="C1E-C1:SSLS" depart="454.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.112" type="cav" route="C0N-C0:SSRSS" depart="455.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.113" type="cav" route="C0N-C0:SSL" depart="455.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.115" type="cav" route="A0N-A0:SSS" depart="456.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.120" type="cav" route="C1E-C1:LL" depart="456.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.129" type="cav" route="A2S-A2:SL" depart="456.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.105" type="cav" route="B0N-B0:RS" depart="456.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.108" type="cav" route="B2S-B2:LRL" depart="457.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.114" type="cav" route="C0E-C0:R" depart="457.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.109" type="cav" route="B2S-B2:RLSS" depart="457.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.104" type="cav" route="A1W-A1:SSS" depart="458.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.112" type="cav" route="A0W-A0:SL" depart="458.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.113" type="cav" route="A0W-A0:SRSS" depart="459.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.105" type="cav" route="A1W-A1:SSS" depart="459.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.110" type="cav" route="B2S-B2:SSS" depart="459.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.105" type="cav" route="C2S-C2:SLLRRL" depart="459.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.121" type="cav" route="C1E-C1:SSS" depart="459.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.130" type="cav" route="A2S-A2:SRSRS" depart="460.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.111" type="cav" route="B2S-B2:RLSS" depart="460.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.114" type="cav" route="A0W-A0:L" depart="460.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.120" type="cav" route="C2E-C2:RSS" depart="460.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.116" type="cav" route="A0N-A0:R" depart="460.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.106" type="cav" route="C2S-C2:R" depart="460.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.107" type="cav" route="C2S-C2:SSS" depart="461.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.112" type="cav" route="B2S-B2:SLRS" depart="461.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.122" type="cav" route="C1E-C1:SLLS" depart="462.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.123" type="cav" route="C1E-C1:LS" depart="462.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:SLSLLR" depart="463.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.131" type="cav" route="A2S-A2:SSL" depart="463.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:SSLR" depart="463.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.121" type="cav" route="C2E-C2:SSS" depart="463.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.106" type="cav" route="A1W-A1:SSS" depart="463.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.115" type="cav" route="A0W-A0:SSRSRSS" depart="464.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:R" depart="464.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.132" type="cav" route="A2S-A2:L" depart="464.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.114" type="cav" route="C0N-C0:SSS" depart="464.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.116" type="cav" route="A0W-A0:SSS" depart="465.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.117" type="cav" route="A0W-A0:RR" depart="465.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.106" type="cav" route="B0N-B0:LRSS" depart="465.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.133" type="cav" route="A2S-A2:L" depart="466.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.107" type="cav" route="A1W-A1:RS" depart="466.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.118" type="cav" route="A0W-A0:SSRSL" depart="466.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:SSR" depart="467.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.107" type="cav" route="B0N-B0:SSS" depart="467.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.119" type="cav" route="A0W-A0:SSRSS" depart="469.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.120" type="cav" route="A0W-A0:RSR" depart="469.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.122" type="cav" route="C2E-C2:RR" depart="469.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.113" type="cav" route="B2S-B2:SSRS" depart="470.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.117" type="cav" route="A0N-A0:SR" depart="470.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.108" type="cav" route="B0N-B0:SSS" depart="471.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.108" type="cav" route="A1W-A1:SLLS" depart="471.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.123" type="cav" route="C2E-C2:SSS" depart="472.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.124" type="cav" route="C2E-C2:SRSRS" depart="472.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.125" type="cav" route="C2E-C2:SL" depart="472.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.126" type="cav" route="C2E-C2:SRSS" depart="472.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.118" type="cav" route="A0N-A0:SLRS" depart="473.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.108" type="cav" route="C2S-C2:SLRS" depart="474.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.115" type="cav" route="C0N-C0:RSS" depart="475.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.127" type="cav" route="C2E-C2:SSL" depart="475.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.128" type="cav" route="C2E-C2:SL" depart="475.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.116" type="cav" route="C0N-C0:RSR" depart="475.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.117" type="cav" route="C0N-C0:SSS" depart="475.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.124" type="cav" route="C1E-C1:LL" depart="476.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.115" type="cav" route="C0E-C0:LSRSL" depart="476.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:SSLR" depart="476.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.108" type="cav" route="A2W-A2:SSS" depart="476.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.134" type="cav" route="A2S-A2:L" depart="477.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.118" type="cav" route="C0N-C0:SSL" depart="477.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.114" type="cav" route="B2S-B2:SSS" depart="478.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.119" type="cav" route="A0N-A0:SLRS" depart="478.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.129" type="cav" route="C2E-C2:RSLSR" depart="479.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.115" type="cav" route="B2S-B2:SSS" depart="479.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.121" type="cav" route="A0W-A0:SSRRSS" depart="479.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.119" type="cav" route="C0N-C0:SSL" depart="479.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.120" type="cav" route="A0N-A0:R" depart="480.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.116" type="cav" route="B2S-B2:RS" depart="480.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.109" type="cav" route="A1W-A1:SSS" depart="482.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.116" type="cav" route="C0E-C0:LRSRL" depart="482.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.120" type="cav" route="C0N-C0:RLSRRSL" depart="482.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.109" type="cav" route="B0N-B0:SRS" depart="482.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.121" type="cav" route="A0N-A0:LSS" depart="483.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.117" type="cav" route="C0E-C0:R" depart="484.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.125" type="cav" route="C1E-C1:RR" depart="484.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.117" type="cav" route="B2S-B2:SSRS" depart="484.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.118" type="cav" route="C0E-C0:LRSS" depart="484.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.110" type="cav" route="B0N-B0:SSS" depart="484.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.119" type="cav" route="C0E-C0:SLSS" depart="485.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.111" type="cav" route="B0N-B0:LS" depart="485.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.126" type="cav" route="C1E-C1:LS" depart="486.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.121" type="cav" route="C0N-C0:SSS" depart="486.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.120" type="cav" route="C0E-C0:SSS" depart="486.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.109" type="cav" route="C2S-C2:LRSS" depart="486.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.122" type="cav" route="C0N-C0:SSS" depart="486.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.130" type="cav" route="C2E-C2:SSRSS" depart="487.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.123" type="cav" route="C0N-C0:SL" depart="487.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.110" type="cav" route="C2S-C2:SSS" depart="487.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.122" type="cav" route="A0N-A0:R" depart="487.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.118" type="cav" route="B2S-B2:RLR" depart="488.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.110" type="cav" route="A1W-A1:SRLS" depart="488.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.111" type="cav" route="C2S-C2:SSS" depart="489.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.127" type="cav" route="C1E-C1:SLS" depart="489.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.131" type="cav" route="C2E-C2:L" depart="490.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.112" type="cav" route="C2S-C2:SR" depart="490.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.124" type="cav" route="C0N-C0:SL" depart="490.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.111" type="cav" route="A1W-A1:LL" depart="491.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.113" type="cav" route="C2S-C2:SR" depart="491.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.114" type="cav" route="C2S-C2:R" depart="491.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.112" type="cav" route="B0N-B0:SSS" depart="491.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.122" type="cav" route="A0W-A0:SRSLS" depart="492.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.109" type="cav" route="A2W-A2:LL" depart="492.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.112" type="cav" route="A1W-A1:RS" depart="493.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.110" type="cav" route="A2W-A2:SLLS" depart="493.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.135" type="cav" route="A2S-A2:SSS" depart="493.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.119" type="cav" route="B2S-B2:SSRRSS" depart="493.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.113" type="cav" route="A1W-A1:SSLS" depart="495.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.115" type="cav" route="C2S-C2:SR" depart="495.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.120" type="cav" route="B2S-B2:SSS" depart="495.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.136" type="cav" route="A2S-A2:SSS" depart="496.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.114" type="cav" route="A1W-A1:RS" depart="497.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.115" type="cav" route="A1W-A1:SLLS" depart="497.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.116" type="cav" route="C2S-C2:LSRSS" depart="497.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.117" type="cav" route="C2S-C2:SSLLSS" depart="498.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.137" type="cav" route="A2S-A2:RSR" depart="498.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.128" type="cav" route="C1E-C1:LS" depart="499.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.125" type="cav" route="C0N-C0:SSRSS" depart="499.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.123" type="cav" route="A0N-A0:R" depart="499.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.126" type="cav" route="C0N-C0:RLLS" depart="500.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.127" type="cav" route="C0N-C0:RR" depart="500.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.121" type="cav" route="C0E-C0:LSS" depart="500.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.122" type="cav" route="C0E-C0:SR" depart="500.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.138" type="cav" route="A2S-A2:SSL" depart="500.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.113" type="cav" route="B0N-B0:RS" depart="500.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.139" type="cav" route="A2S-A2:RLSS" depart="501.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.114" type="cav" route="B0N-B0:SSLLSS" depart="501.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.129" type="cav" route="C1E-C1:SSRS" depart="501.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.111" type="cav" route="A2W-A2:SLSS" depart="503.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.124" type="cav" route="A0N-A0:SSR" depart="503.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.118" type="cav" route="C2S-C2:SSS" depart="503.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.123" type="cav" route="A0W-A0:SSL" depart="503.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.132" type="cav" route="C2E-C2:L" depart="503.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.116" type="cav" route="A1W-A1:RS" depart="503.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.117" type="cav" route="A1W-A1:LL" depart="504.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.121" type="cav" route="B2S-B2:LL" depart="504.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.125" type="cav" route="A0N-A0:R" depart="504.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.124" type="cav" route="A0W-A0:SSS" depart="505.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.118" type="cav" route="A1W-A1:SSS" depart="505.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.128" type="cav" route="C0N-C0:SSS" depart="506.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.140" type="cav" route="A2S-A2:L" depart="506.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.123" type="cav" route="C0E-C0:R" depart="506.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.119" type="cav" route="C2S-C2:LSRSS" depart="506.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.115" type="cav" route="B0N-B0:SSRS" depart="506.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.130" type="cav" route="C1E-C1:SSS" depart="506.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.126" type="cav" route="A0N-A0:SSS" depart="507.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.119" type="cav" route="A1W-A1:SSS" depart="507.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.127" type="cav" route="A0N-A0:LRSLLSS" depart="507.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.120" type="cav" route="A1W-A1:LL" depart="507.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.121" type="cav" route="A1W-A1:SSLLSR" depart="508.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.125" type="cav" route="A0W-A0:SSS" depart="509.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.112" type="cav" route="A2W-A2:SSS" depart="509.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.128" type="cav" route="A0N-A0:R" depart="509.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.124" type="cav" route="C0E-C0:SSLLSS" depart="510.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.131" type="cav" route="C1E-C1:SSS" depart="510.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.113" type="cav" route="A2W-A2:SR" depart="510.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.126" type="cav" route="A0W-A0:RSS" depart="510.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.116" type="cav" route="B0N-B0:LS" depart="510.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.129" type="cav" route="A0N-A0:SLSRRSS" depart="511.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.132" type="cav" route="C1E-C1:LS" depart="511.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.133" type="cav" route="C2E-C2:RSLSS" depart="511.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.127" type="cav" route="A0W-A0:L" depart="511.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.133" type="cav" route="C1E-C1:SSRL" depart="511.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.128" type="cav" route="A0W-A0:SSS" depart="511.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.134" type="cav" route="C2E-C2:SSRSRL" depart="511.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.122" type="cav" route="B2S-B2:RLSS" depart="513.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.141" type="cav" route="A2S-A2:SSS" depart="513.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.135" type="cav" route="C2E-C2:RLSS" depart="513.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.136" type="cav" route="C2E-C2:SL" depart="513.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.142" type="cav" route="A2S-A2:SSS" depart="513.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.143" type="cav" route="A2S-A2:L" depart="514.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.129" type="cav" route="A0W-A0:L" depart="514.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.117" type="cav" route="B0N-B0:RLSS" depart="514.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.114" type="cav" route="A2W-A2:SSS" depart="514.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.120" type="cav" route="C2S-C2:SLSS" depart="515.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.137" type="cav" route="C2E-C2:SL" depart="515.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.130" type="cav" route="A0N-A0:LSL" depart="516.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.121" type="cav" route="C2S-C2:SR" depart="516.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.129" type="cav" route="C0N-C0:L" depart="516.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.122" type="cav" route="A1W-A1:LS" depart="516.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.118" type="cav" route="B0N-B0:LS" depart="517.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.144" type="cav" route="A2S-A2:SSS" depart="517.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.123" type="cav" route="A1W-A1:SSS" depart="517.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.125" type="cav" route="C0E-C0:SSS" depart="517.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.119" type="cav" route="B0N-B0:RS" depart="518.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.126" type="cav" route="C0E-C0:SLSS" depart="519.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.120" type="cav" route="B0N-B0:SSLS" depart="519.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.121" type="cav" route="B0N-B0:RS" depart="519.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.122" type="cav" route="B0N-B0:SRS" depart="519.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.131" type="cav" route="A0N-A0:SSR" depart="520.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.134" type="cav" route="C1E-C1:SSRS" depart="520.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.123" type="cav" route="B2S-B2:SLS" depart="521.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.115" type="cav" route="A2W-A2:SSLSLR" depart="521.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.130" type="cav" route="C0N-C0:L" depart="521.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.116" type="cav" route="A2W-A2:SSR" depart="521.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.130" type="cav" route="A0W-A0:L" depart="521.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.135" type="cav" route="C1E-C1:SSLS" depart="521.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.138" type="cav" route="C2E-C2:RR" depart="522.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.124" type="cav" route="B2S-B2:RS" depart="522.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.117" type="cav" route="A2W-A2:R" depart="522.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.125" type="cav" route="B2S-B2:SSS" depart="523.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.127" type="cav" route="C0E-C0:R" depart="523.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.123" type="cav" route="B0N-B0:LRSS" depart="523.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.131" type="cav" route="C0N-C0:SSS" depart="524.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.136" type="cav" route="C1E-C1:SSRS" depart="524.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.132" type="cav" route="C0N-C0:SRLRS" depart="524.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.126" type="cav" route="B2S-B2:SLS" depart="524.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.128" type="cav" route="C0E-C0:LRSLS" depart="524.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.124" type="cav" route="B0N-B0:RS" depart="525.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.124" type="cav" route="A1W-A1:RS" depart="525.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.132" type="cav" route="A0N-A0:SSR" depart="525.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.125" type="cav" route="A1W-A1:RS" depart="525.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.137" type="cav" route="C1E-C1:SSS" depart="525.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.127" type="cav" route="B2S-B2:RS" depart="525.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.128" type="cav" route="B2S-B2:SSLLSS" depart="526.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.139" type="cav" route="C2E-C2:SSS" depart="526.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.129" type="cav" route="B2S-B2:RLSS" depart="526.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.126" type="cav" route="A1W-A1:RS" depart="526.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.125" type="cav" route="B0N-B0:SRLS" depart="528.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.126" type="cav" route="B0N-B0:LS" depart="528.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.122" type="cav" route="C2S-C2:R" depart="528.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.131" type="cav" route="A0W-A0:SSS" depart="528.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.123" type="cav" route="C2S-C2:R" depart="528.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.138" type="cav" route="C1E-C1:SSLLSS" depart="529.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.129" type="cav" route="C0E-C0:SLSS" depart="529.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.130" type="cav" route="B2S-B2:SSS" depart="529.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.133" type="cav" route="A0N-A0:LSS" depart="529.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.127" type="cav" route="A1W-A1:SSLLSS" depart="530.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.132" type="cav" route="A0W-A0:RLLRS" depart="530.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.145" type="cav" route="A2S-A2:SSS" depart="530.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.128" type="cav" route="A1W-A1:LL" depart="530.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.133" type="cav" route="C0N-C0:RSR" depart="530.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.118" type="cav" route="A2W-A2:SLRS" depart="530.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.139" type="cav" route="C1E-C1:RS" depart="531.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.127" type="cav" route="B0N-B0:SRRS" depart="532.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.130" type="cav" route="C0E-C0:LSS" depart="532.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.134" type="cav" route="C0N-C0:L" depart="532.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.124" type="cav" route="C2S-C2:SSLR" depart="532.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.129" type="cav" route="A1W-A1:SRLLSLR" depart="532.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.146" type="cav" route="A2S-A2:RSS" depart="532.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.140" type="cav" route="C1E-C1:SSS" depart="532.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.141" type="cav" route="C1E-C1:SSLR" depart="532.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.133" type="cav" route="A0W-A0:SSS" depart="532.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.134" type="cav" route="A0W-A0:SL" depart="533.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.131" type="cav" route="B2S-B2:RR" depart="533.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.132" type="cav" route="B2S-B2:SSLS" depart="533.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.128" type="cav" route="B0N-B0:RS" depart="534.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.140" type="cav" route="C2E-C2:L" depart="534.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.125" type="cav" route="C2S-C2:SSS" depart="534.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.129" type="cav" route="B0N-B0:LS" depart="535.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.147" type="cav" route="A2S-A2:SSS" depart="535.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.130" type="cav" route="A1W-A1:SRS" depart="535.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.141" type="cav" route="C2E-C2:RLLRS" depart="536.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.142" type="cav" route="C1E-C1:SRLS" depart="536.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.119" type="cav" route="A2W-A2:R" depart="537.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.131" type="cav" route="C0E-C0:LL" depart="537.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.148" type="cav" route="A2S-A2:SRRS" depart="537.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.130" type="cav" route="B0N-B0:SSS" depart="537.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.135" type="cav" route="A0W-A0:SSS" depart="537.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.149" type="cav" route="A2S-A2:L" depart="538.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.132" type="cav" route="C0E-C0:SSR" depart="538.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.133" type="cav" route="C0E-C0:LRSS" depart="539.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.143" type="cav" route="C1E-C1:SRS" depart="539.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.126" type="cav" route="C2S-C2:SSLSLSS" depart="539.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.127" type="cav" route="C2S-C2:R" depart="539.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.120" type="cav" route="A2W-A2:SSS" depart="539.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.133" type="cav" route="B2S-B2:SLS" depart="540.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.150" type="cav" route="A2S-A2:SSS" depart="541.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.131" type="cav" route="B0N-B0:SSS" depart="542.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.135" type="cav" route="C0N-C0:RLSRS" depart="543.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.151" type="cav" route="A2S-A2:L" depart="544.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.131" type="cav" route="A1W-A1:SSRS" depart="544.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.134" type="cav" route="C0E-C0:SSS" depart="544.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.134" type="cav" route="B2S-B2:RS" depart="545.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.152" type="cav" route="A2S-A2:SSS" depart="545.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.136" type="cav" route="A0W-A0:L" depart="545.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.134" type="cav" route="A0N-A0:SR" depart="546.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.144" type="cav" route="C1E-C1:SSS" depart="546.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.132" type="cav" route="B0N-B0:RS" depart="547.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.128" type="cav" route="C2S-C2:SLRS" depart="547.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.136" type="cav" route="C0N-C0:SSL" depart="547.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.153" type="cav" route="A2S-A2:L" depart="548.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.133" type="cav" route="B0N-B0:RS" depart="548.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.132" type="cav" route="A1W-A1:SSS" depart="548.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.121" type="cav" route="A2W-A2:SR" depart="549.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.134" type="cav" route="B0N-B0:LS" depart="550.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.145" type="cav" route="C1E-C1:RS" depart="550.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.135" type="cav" route="B2S-B2:SLRRSRSL" depart="550.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.137" type="cav" route="C0N-C0:SL" depart="550.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.136" type="cav" route="B2S-B2:SRS" depart="550.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.135" type="cav" route="C0E-C0:SSR" depart="550.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.122" type="cav" route="A2W-A2:LL" depart="551.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.129" type="cav" route="C2S-C2:SSS" depart="551.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.133" type="cav" route="A1W-A1:SSRL" depart="552.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.135" type="cav" route="B0N-B0:SSRS" depart="552.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.135" type="cav" route="A0N-A0:LSRSL" depart="552.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.136" type="cav" route="A0N-A0:SSR" depart="552.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.134" type="cav" route="A1W-A1:SSS" depart="552.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.138" type="cav" route="C0N-C0:L" depart="553.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.137" type="cav" route="A0N-A0:SR" depart="554.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.154" type="cav" route="A2S-A2:SRLS" depart="554.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.137" type="cav" route="A0W-A0:RR" depart="555.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.139" type="cav" route="C0N-C0:RR" depart="555.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.142" type="cav" route="C2E-C2:SSS" depart="555.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.137" type="cav" route="B2S-B2:SRS" depart="555.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.143" type="cav" route="C2E-C2:SRSS" depart="555.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.138" type="cav" route="A0N-A0:SLRS" depart="556.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.136" type="cav" route="C0E-C0:R" depart="556.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.123" type="cav" route="A2W-A2:R" depart="557.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.138" type="cav" route="B2S-B2:RLSS" depart="557.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.135" type="cav" route="A1W-A1:SSS" depart="557.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.130" type="cav" route="C2S-C2:SSS" depart="557.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.136" type="cav" route="A1W-A1:SSS" depart="557.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.144" type="cav" route="C2E-C2:SSRSS" depart="558.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.124" type="cav" route="A2W-A2:SSS" depart="558.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.136" type="cav" route="B0N-B0:SSS" depart="559.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.138" type="cav" route="A0W-A0:SRLLR" depart="559.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.131" type="cav" route="C2S-C2:SR" depart="559.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.140" type="cav" route="C0N-C0:L" depart="560.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.141" type="cav" route="C0N-C0:SRSLS" depart="560.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.139" type="cav" route="B2S-B2:RS" depart="560.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.145" type="cav" route="C2E-C2:RR" depart="560.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.137" type="cav" route="A1W-A1:LS" depart="560.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.140" type="cav" route="B2S-B2:RR" depart="561.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.137" type="cav" route="C0E-C0:SSR" depart="561.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.139" type="cav" route="A0N-A0:SSS" depart="562.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.125" type="cav" route="A2W-A2:LSRRSLS" depart="562.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.137" type="cav" route="B0N-B0:SSS" depart="562.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.132" type="cav" route="C2S-C2:SSS" depart="563.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.139" type="cav" route="A0W-A0:L" depart="563.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.146" type="cav" route="C2E-C2:RSLLSS" depart="563.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.147" type="cav" route="C2E-C2:SRSS" depart="564.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.126" type="cav" route="A2W-A2:R" depart="564.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.148" type="cav" route="C2E-C2:RSLSS" depart="565.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.142" type="cav" route="C0N-C0:RSS" depart="566.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.138" type="cav" route="B0N-B0:LS" depart="567.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.127" type="cav" route="A2W-A2:SSS" depart="567.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.138" type="cav" route="C0E-C0:SSS" depart="567.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.139" type="cav" route="C0E-C0:SR" depart="567.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.140" type="cav" route="C0E-C0:LSL" depart="567.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.146" type="cav" route="C1E-C1:SRS" depart="567.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.139" type="cav" route="B0N-B0:LS" depart="568.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.138" type="cav" route="A1W-A1:SSS" depart="569.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.155" type="cav" route="A2S-A2:SSS" depart="569.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.139" type="cav" route="A1W-A1:SLS" depart="569.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.140" type="cav" route="B0N-B0:SRLR" depart="569.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.140" type="cav" route="A1W-A1:SRS" depart="569.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.140" type="cav" route="A0W-A0:L" depart="570.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.147" type="cav" route="C1E-C1:SRLLR" depart="572.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.149" type="cav" route="C2E-C2:L" depart="572.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.141" type="cav" route="B0N-B0:SSS" depart="572.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.156" type="cav" route="A2S-A2:SRSS" depart="572.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.143" type="cav" route="C0N-C0:L" depart="573.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.157" type="cav" route="A2S-A2:RSS" depart="573.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.140" type="cav" route="A0N-A0:SSS" depart="573.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.141" type="cav" route="A0W-A0:L" depart="573.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.141" type="cav" route="A0N-A0:SSLR" depart="573.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.141" type="cav" route="A1W-A1:SSS" depart="573.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.142" type="cav" route="A0N-A0:SSS" depart="574.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.142" type="cav" route="A0W-A0:SRRLS" depart="574.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.142" type="cav" route="A1W-A1:LS" depart="575.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.150" type="cav" route="C2E-C2:SL" depart="575.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.128" type="cav" route="A2W-A2:SLSS" depart="575.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.144" type="cav" route="C0N-C0:L" depart="575.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.148" type="cav" route="C1E-C1:LS" depart="576.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.145" type="cav" route="C0N-C0:SSRL" depart="576.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.151" type="cav" route="C2E-C2:L" depart="577.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.152" type="cav" route="C2E-C2:L" depart="577.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.129" type="cav" route="A2W-A2:SLSRS" depart="578.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.142" type="cav" route="B0N-B0:SLLS" depart="578.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.143" type="cav" route="A1W-A1:RR" depart="579.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.143" type="cav" route="A0W-A0:SL" depart="579.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.143" type="cav" route="B0N-B0:SSLS" depart="579.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.144" type="cav" route="B0N-B0:SSS" depart="579.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.130" type="cav" route="A2W-A2:SR" depart="580.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.141" type="cav" route="C0E-C0:LSS" depart="580.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.133" type="cav" route="C2S-C2:R" depart="580.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.142" type="cav" route="C0E-C0:R" depart="580.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.145" type="cav" route="B0N-B0:LS" depart="580.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.134" type="cav" route="C2S-C2:SLSRS" depart="581.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.158" type="cav" route="A2S-A2:L" depart="581.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.131" type="cav" route="A2W-A2:SLSLS" depart="581.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.144" type="cav" route="A1W-A1:RLLRS" depart="581.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.153" type="cav" route="C2E-C2:SRSRL" depart="582.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.141" type="cav" route="B2S-B2:SLLS" depart="582.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.159" type="cav" route="A2S-A2:RSS" depart="582.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.145" type="cav" route="A1W-A1:SSS" depart="583.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.142" type="cav" route="B2S-B2:RLSS" depart="584.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.135" type="cav" route="C2S-C2:SSR" depart="584.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.149" type="cav" route="C1E-C1:LRSRRLS" depart="584.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.136" type="cav" route="C2S-C2:SSS" depart="584.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.144" type="cav" route="A0W-A0:SRSS" depart="585.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.154" type="cav" route="C2E-C2:SSS" depart="585.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.146" type="cav" route="C0N-C0:SSS" depart="586.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.145" type="cav" route="A0W-A0:RR" depart="586.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.150" type="cav" route="C1E-C1:SSLS" depart="587.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.151" type="cav" route="C1E-C1:SSS" depart="587.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.132" type="cav" route="A2W-A2:LRLRS" depart="587.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.137" type="cav" route="C2S-C2:SR" depart="588.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.146" type="cav" route="B0N-B0:LRSS" depart="588.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.152" type="cav" route="C1E-C1:SSLS" depart="589.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.160" type="cav" route="A2S-A2:L" depart="589.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.146" type="cav" route="A1W-A1:RS" depart="590.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.143" type="cav" route="C0E-C0:SLSLS" depart="590.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.143" type="cav" route="B2S-B2:SLS" depart="590.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.133" type="cav" route="A2W-A2:SSR" depart="590.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.153" type="cav" route="C1E-C1:LS" depart="591.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.144" type="cav" route="C0E-C0:SSLSS" depart="591.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.161" type="cav" route="A2S-A2:SL" depart="591.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.147" type="cav" route="C0N-C0:SL" depart="592.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.147" type="cav" route="B0N-B0:RLSR" depart="592.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.146" type="cav" route="A0W-A0:L" depart="593.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.134" type="cav" route="A2W-A2:LSRSL" depart="593.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.162" type="cav" route="A2S-A2:SSL" depart="593.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.147" type="cav" route="A0W-A0:SSS" depart="593.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.148" type="cav" route="A0W-A0:RSS" depart="593.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.147" type="cav" route="A1W-A1:SSS" depart="593.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.143" type="cav" route="A0N-A0:R" depart="594.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.163" type="cav" route="A2S-A2:SSRRLS" depart="594.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.144" type="cav" route="A0N-A0:LL" depart="594.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.144" type="cav" route="B2S-B2:SLLS" depart="594.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.135" type="cav" route="A2W-A2:LL" depart="594.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.155" type="cav" route="C2E-C2:L" depart="595.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.164" type="cav" route="A2S-A2:RSR" depart="595.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.148" type="cav" route="A1W-A1:LL" depart="596.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.145" type="cav" route="C0E-C0:SR" depart="596.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.146" type="cav" route="C0E-C0:R" depart="596.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.145" type="cav" route="B2S-B2:LS" depart="597.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.149" type="cav" route="A1W-A1:SLRS" depart="597.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.148" type="cav" route="B0N-B0:SLS" depart="597.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.154" type="cav" route="C1E-C1:SLS" depart="598.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.149" type="cav" route="B0N-B0:SLRS" depart="598.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.148" type="cav" route="C0N-C0:SSRSL" depart="598.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.146" type="cav" route="B2S-B2:SSS" depart="599.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.155" type="cav" route="C1E-C1:RS" depart="599.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.150" type="cav" route="A1W-A1:LS" depart="599.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.149" type="cav" route="A0W-A0:SSS" depart="599.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.145" type="cav" route="A0N-A0:LSL" depart="599.78" departLane="2" departPos="base" departSpeed="max" />
</routes>