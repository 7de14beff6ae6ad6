<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRLS" edges="A0N-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:LRRLS" edges="A0N-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0N-A0:LRRS" edges="A0N-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0N-A0:LRSRS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0N-A0:LSRSL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SLRLS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SLRRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:SLSRL" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A0N-A0:SLSRS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLLSRS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:SSLSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLLS" edges="A0W-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0W-A0:RLRS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:RLSLS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:RLSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A0W-A0:RSLSR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0W-A0:SRLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSRL" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRRSLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SSRSL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRSL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:LRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLR" edges="A1W-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLR" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLR" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:SRLS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:SRRL" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="A1W-A1:SRRS" edges="A1W-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SRS" edges="A1W-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:SSLLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A1W-A1:SSLR" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="A1W-A1:SSLS" edges="A1W-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SSRRSS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A1W-A1:SSRS" edges="A1W-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A1W-A1:SSS" edges="A1W-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:L" edges="A2S-A2 A2-A2W" />
  <route id="A2S-A2:RLLRS" edges="A2S-A2 A2-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="A2S-A2:RLRS" edges="A2S-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:RLSLS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSLLSS" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2S-A2:SRLRL" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSRRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SRSRS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:LRLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:LRRS" edges="A2W-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSRRSS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2W-A2:LSRSL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A2W-A2:LSRSS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLLSRL" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:SSLLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRRLS" edges="B0N-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="B0N-B0:LRSL" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLLSS" edges="B0N-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:RLR" edges="B0N-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="B0N-B0:RLSLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:RLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B0N-B0:SSLLSR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="B0N-B0:SSRRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRL" edges="B2S-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="B2S-B2:LRRSS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:LRSS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLRS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="B2S-B2:RLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRRSS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLR" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0E" />
  <route id="B2S-B2:SRLS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLLSR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SSLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRRLR" edges="C0E-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSRL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0E-C0:LSRSS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRLS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SLRRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C0E-C0:SSLSLSR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLRS" edges="C0N-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSLLSS" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C0N-C0:RSLR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0N-C0:RSLSS" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SRRS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SRSLR" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C0N-C0:SRSLS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:SRSRL" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0N-C0:SSRRLS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSRSRSL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C0N-C0:SSRSRSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRL" edges="C1E-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C1E-C1:LRRSRS" edges="C1E-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:LRSS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLR" edges="C1E-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C1E-C1:RLSLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLLS" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SLRS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRL" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C1E-C1:SRRS" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:SSRRSL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="C1E-C1:SSRRSS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLSLS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:RLSS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSLSLSR" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLLR" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C2E-C2:SRRLS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SRRS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SRSLLR" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C2E-C2:SRSLS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C2E-C2:SRSRS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSRSL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRRS" edges="C2S-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LRSLR" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C2S-C2:LRSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSL" edges="C2S-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2S-C2:LSRRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:SLSLLR" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C2S-C2:SLSLS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SLSRS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLLRRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SSLLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSLSR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C2S-C2:SSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:SSS" depart="0.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:SSR" depart="0.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SLS" depart="1.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:SR" depart="2.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SRS" depart="4.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:SRS" depart="5.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:SSS" depart="6.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:RR" depart="6.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:LS" depart="6.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:SL" depart="6.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:SSS" depart="7.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:SR" depart="8.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:SSS" depart="8.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:SL" depart="8.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:SLLS" depart="8.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:SSS" depart="9.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:SL" depart="9.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:SSS" depart="10.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:SRS" depart="12.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:SSRSS" depart="14.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:SSLR" depart="14.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:SL" depart="14.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:SSS" depart="15.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:SSS" depart="15.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:SSS" depart="15.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:SSLR" depart="16.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:LRSS" depart="16.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:LS" depart="17.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:RS" depart="17.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:RS" depart="18.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:SSR" depart="19.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:SL" depart="19.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:SSS" depart="19.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:L" depart="20.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:SRRS" depart="20.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SSL" depart="20.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:SSS" depart="20.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:RSR" depart="21.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:SSS" depart="22.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:SSS" depart="22.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:SLSLS" depart="23.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:SSRSS" depart="23.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SLRS" depart="25.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:SSS" depart="25.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:SSS" depart="25.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:L" depart="27.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:SSL" depart="27.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:SSRRSLS" depart="27.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:SSRL" depart="28.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:SSR" depart="28.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:SSLR" depart="31.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:R" depart="32.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:SRS" depart="32.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:R" depart="33.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:SSS" depart="33.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:SSR" depart="34.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:LSL" depart="34.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:LRSS" depart="34.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:LSS" depart="35.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:SSL" depart="36.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:L" depart="36.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:LRSRS" depart="36.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:LSS" depart="37.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:SLS" depart="38.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:LRLS" depart="38.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:LS" depart="38.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:R" depart="38.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:SLS" depart="39.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:SSS" depart="39.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:SSS" depart="40.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:SSR" depart="40.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:SSLR" depart="40.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SSS" depart="40.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:SSR" depart="43.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:SSR" depart="43.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:RSLLSS" depart="43.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:SRRS" depart="44.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:SSR" depart="44.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:SR" depart="44.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:SSS" depart="45.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:RLSR" depart="45.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:RS" depart="45.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SRRS" depart="46.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:RR" depart="46.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:LRSS" depart="47.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:L" depart="47.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:LL" depart="50.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:SLRRSS" depart="50.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:RLSS" depart="51.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:SLSS" depart="51.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:SSS" depart="51.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:SSS" depart="52.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:R" depart="52.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:SLSS" depart="52.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:RSR" depart="53.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:LSS" depart="53.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:SSLS" depart="54.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:R" depart="54.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:SSRL" depart="54.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:SSLS" depart="55.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:SSS" depart="56.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:L" depart="57.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:SRS" depart="57.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:RS" depart="57.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:SSLR" depart="57.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:SSS" depart="57.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:SSS" depart="58.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:SSS" depart="59.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:SR" depart="59.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:SLS" depart="59.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:SSS" depart="60.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:SSS" depart="60.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:SSR" depart="60.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:LL" depart="60.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:RSR" depart="61.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:R" depart="61.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:SLS" depart="61.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:SL" depart="61.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:SSLSS" depart="63.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:R" depart="63.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:SRSLR" depart="64.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:SRS" depart="64.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:RS" depart="64.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:SRS" depart="65.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:SRS" depart="65.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:SRS" depart="65.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:SL" depart="65.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:SSS" depart="65.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:LSL" depart="66.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:R" depart="66.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:LSS" depart="67.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:LSS" depart="67.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:SSS" depart="67.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:SL" depart="68.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:SSS" depart="68.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:RSR" depart="68.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:SSLS" depart="69.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:SR" depart="69.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:SSL" depart="69.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:SSS" depart="70.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:RS" depart="70.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:RS" depart="71.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:LS" depart="71.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:SLS" depart="71.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:SLS" depart="72.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:SSS" depart="72.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:LS" depart="72.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:LS" depart="72.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:RSLSS" depart="73.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:SL" depart="73.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:R" depart="74.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:SL" depart="74.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:LL" depart="77.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:LRLS" depart="77.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:LSS" depart="78.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:SR" depart="78.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:SL" depart="79.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:RSS" depart="79.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:SLSLS" depart="80.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:SRS" depart="80.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:RSR" depart="80.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:L" depart="81.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:SSS" depart="81.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:SSS" depart="83.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:RLSLS" depart="83.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:SSS" depart="83.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:R" depart="83.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:SL" depart="84.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:L" depart="84.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:R" depart="84.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:L" depart="85.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:SR" depart="85.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:L" depart="87.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:SSS" depart="87.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:RSS" depart="87.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:R" depart="88.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:L" depart="88.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:SL" depart="90.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:SRRL" depart="90.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:SR" depart="91.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:SSS" depart="91.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:SSLS" depart="92.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:SRRL" depart="92.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:LSS" depart="93.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:SR" depart="93.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:LSS" depart="94.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:SRS" depart="94.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:LRRSS" depart="94.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:SR" depart="95.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:SL" depart="96.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:SR" depart="96.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:SSS" depart="97.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:L" depart="97.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:SLSS" depart="99.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:SSS" depart="100.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:RSR" depart="100.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:SSS" depart="100.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:L" depart="101.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:SSS" depart="101.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:SRRS" depart="102.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SLLS" depart="102.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:SSRS" depart="102.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:SSRS" depart="103.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:SLSS" depart="103.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:SSS" depart="103.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:SSS" depart="105.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:RR" depart="105.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:SLLS" depart="106.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:LSS" depart="107.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:L" depart="108.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:LRL" depart="109.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:SSLR" depart="110.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:SSS" depart="110.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:SSLR" depart="111.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:SR" depart="111.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:SLS" depart="111.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:RS" depart="111.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:L" depart="112.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:SRSS" depart="112.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:LRL" depart="112.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:SSS" depart="112.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:L" depart="113.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:SL" depart="113.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:SR" depart="113.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:LL" depart="114.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:SSS" depart="114.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:SLSS" depart="114.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:SSS" depart="114.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:SSS" depart="115.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:SSS" depart="116.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:SL" depart="116.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:SSS" depart="116.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:SSLLR" depart="116.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:SSS" depart="116.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:LS" depart="118.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:RR" depart="119.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:LS" depart="119.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:SSRS" depart="121.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:L" depart="121.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:SSS" depart="122.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:RLSS" depart="122.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:SSL" depart="123.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:LSL" depart="123.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:LS" depart="124.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:LS" depart="124.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:SL" depart="124.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:SSRS" depart="125.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:SR" depart="125.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:RS" depart="125.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:SSL" depart="126.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:L" depart="127.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:R" depart="127.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:SRS" depart="127.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:SR" depart="127.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:RS" depart="129.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:SSS" depart="130.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:L" depart="130.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:SSL" depart="132.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:R" depart="132.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:SLSRL" depart="133.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:SLLS" depart="134.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:RS" depart="134.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:RLSLSS" depart="135.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:L" depart="135.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:RLSS" depart="136.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:SLSRS" depart="136.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:SL" depart="136.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:SSR" depart="137.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:SSS" depart="137.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:RSS" depart="138.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:SSS" depart="138.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:SRRS" depart="138.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:LL" depart="138.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:SRLS" depart="139.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:LSL" depart="139.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:LRRS" depart="139.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:SSS" depart="139.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:SSS" depart="140.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:RSLR" depart="141.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:SSS" depart="141.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:SLS" depart="141.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:SSS" depart="144.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:SRS" depart="144.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:SSLSLSS" depart="144.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:SRLS" depart="144.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:SRSS" depart="145.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:RLR" depart="145.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:RS" depart="145.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:SSLLR" depart="146.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:RS" depart="146.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SLS" depart="147.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:SSLS" depart="147.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:SSS" depart="147.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:LS" depart="148.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:RSLLSS" depart="148.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:SRS" depart="149.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:RSS" depart="149.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:SSLS" depart="150.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:RS" depart="150.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:R" depart="150.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:R" depart="150.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:L" depart="150.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:SSS" depart="151.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:RS" depart="153.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:LS" depart="153.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:SSS" depart="153.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:RR" depart="153.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:SSS" depart="154.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:RS" depart="154.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:SSLSLSR" depart="154.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:SSLLRRS" depart="154.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:L" depart="154.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:RSS" depart="155.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:SRS" depart="155.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:SSR" depart="158.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:SSS" depart="158.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:SRLS" depart="158.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:L" depart="159.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:LL" depart="159.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:SSRRSS" depart="160.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:SL" depart="160.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:R" depart="160.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:SLS" depart="160.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:SSRSL" depart="160.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:SSRL" depart="161.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:SSLLSS" depart="161.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:SSS" depart="163.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:RSS" depart="163.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:SSR" depart="163.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:SSL" depart="164.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:SSLSS" depart="164.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:SSR" depart="164.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:SR" depart="165.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:SLLS" depart="165.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:RLLRS" depart="165.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:SSR" depart="165.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:SSL" depart="165.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:SLRS" depart="165.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:LL" depart="167.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:SSS" depart="168.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:LS" depart="169.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:LS" depart="170.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:LS" depart="170.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:SSS" depart="170.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:SSS" depart="171.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:SLS" depart="173.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:RSS" depart="173.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:L" depart="174.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:SSS" depart="174.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:LS" depart="174.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:L" depart="175.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:SLS" depart="175.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:L" depart="176.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:SSS" depart="176.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:SLS" depart="177.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:SLLS" depart="178.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:SRSS" depart="178.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:SL" depart="178.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:SL" depart="179.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:LL" depart="179.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:L" depart="179.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:LSS" depart="179.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:SSS" depart="180.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SSS" depart="180.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:SLSLLR" depart="180.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:RSS" depart="181.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:LSRL" depart="181.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:SSLR" depart="181.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:LS" depart="182.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:SSL" depart="182.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:SRS" depart="183.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:SRSS" depart="183.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:SR" depart="183.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:SSS" depart="183.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:RLSLS" depart="183.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:SSS" depart="184.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:L" depart="184.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:SSRRSS" depart="186.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:SRLR" depart="187.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:LL" depart="187.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:RSS" depart="187.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:RLR" depart="187.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:RS" depart="188.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SSRSRSL" depart="188.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:RS" depart="189.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:R" depart="189.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:SSS" depart="190.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:LRRS" depart="190.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:SSS" depart="191.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:SR" depart="191.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:LRRS" depart="192.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:SRS" depart="192.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:SSS" depart="193.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:L" depart="193.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:SR" depart="194.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:SSLR" depart="194.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:SLLS" depart="195.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SRRS" depart="195.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:SSLSS" depart="195.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:SSS" depart="195.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:SSS" depart="196.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:R" depart="197.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:SSS" depart="198.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:LL" depart="198.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:SLLS" depart="199.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:SSS" depart="200.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:SSLSR" depart="200.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:SSS" depart="200.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:SSR" depart="201.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:L" depart="201.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:SSS" depart="201.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:SRRS" depart="202.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:SLSS" depart="203.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:SSRS" depart="203.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:LL" depart="205.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:RSS" depart="205.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:SSS" depart="205.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:RLSS" depart="205.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:SRS" depart="207.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:SLS" depart="207.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:LSRSS" depart="207.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:R" depart="209.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:SRRS" depart="209.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:SSR" depart="209.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:L" depart="209.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:RS" depart="209.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:LS" depart="210.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:SRS" depart="210.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:LRRLS" depart="210.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:SLRS" depart="211.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:RSR" depart="211.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:R" depart="211.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:SSS" depart="212.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:RS" depart="212.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:SSS" depart="214.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:SRSRRL" depart="215.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:SSRSS" depart="216.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:SRRS" depart="216.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:L" depart="218.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SSL" depart="220.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:SL" depart="220.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:SSS" depart="221.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:LRL" depart="221.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:SR" depart="223.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:SSS" depart="223.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:SL" depart="223.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:SL" depart="224.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:LSS" depart="224.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:R" depart="226.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:R" depart="226.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:L" depart="226.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:SSS" depart="227.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:RLRS" depart="227.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:SSL" depart="227.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:RR" depart="228.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:SLLS" depart="229.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:R" depart="229.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:L" depart="229.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:RS" depart="229.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:SRRS" depart="229.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:SSS" depart="230.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:SL" depart="230.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SL" depart="231.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:LSS" depart="232.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:LS" depart="233.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:SSR" depart="233.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:RR" depart="233.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:SSS" depart="233.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:SLS" depart="233.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:SSR" depart="233.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:LSS" depart="235.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:LSRSL" depart="235.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:RS" depart="235.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:L" depart="235.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:L" depart="235.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:RSS" depart="237.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:LRRLR" depart="237.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:SRSRS" depart="237.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:SLRS" depart="238.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:SSS" depart="239.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:SLLS" depart="240.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:SSS" depart="240.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:RLSLS" depart="241.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:SSS" depart="241.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:R" depart="241.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:SSLSS" depart="242.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:SSS" depart="242.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:SL" depart="242.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:SR" depart="243.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:SSS" depart="243.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:SL" depart="244.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:SSRS" depart="244.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:SSS" depart="245.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:SSS" depart="245.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:RS" depart="245.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:SSR" depart="246.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:LSS" depart="246.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:SSS" depart="247.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SRLRL" depart="249.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:SR" depart="250.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:RLSS" depart="251.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:SR" depart="252.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:RSS" depart="254.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:SSS" depart="254.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:SSRS" depart="254.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:R" depart="255.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:SLSRS" depart="255.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:L" depart="255.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:SRLS" depart="255.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:SSLR" depart="257.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:LSRRSS" depart="257.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:SSS" depart="257.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:SSRS" depart="258.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:SSLSR" depart="258.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:SSS" depart="258.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:LSS" depart="258.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:L" depart="259.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:SSL" depart="259.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:SSS" depart="259.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:SRRS" depart="259.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:RLSS" depart="260.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:LL" depart="261.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:RSS" depart="262.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:SSS" depart="262.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:SSS" depart="263.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:SR" depart="264.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:SSS" depart="265.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:SSRS" depart="265.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:RS" depart="265.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:R" depart="266.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:SSRS" depart="266.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:LSRSS" depart="267.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:SRS" depart="267.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:SR" depart="267.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:LL" depart="267.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:SSS" depart="268.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:SR" depart="269.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:R" depart="269.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SRSS" depart="271.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:SSS" depart="271.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:R" depart="271.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:LSS" depart="271.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:RR" depart="271.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:SSS" depart="272.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:R" depart="273.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:SSS" depart="273.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:SLRRS" depart="274.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:SSLS" depart="274.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:RS" depart="275.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:SSS" depart="276.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:SSS" depart="276.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:SRS" depart="277.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:RLSS" depart="277.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SSRRSS" depart="277.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:LRSLR" depart="278.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:LS" depart="278.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:SSLR" depart="279.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:R" depart="279.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:R" depart="279.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:SSS" depart="280.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:SSRSRSL" depart="280.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:L" depart="281.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:LS" depart="281.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SSS" depart="281.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:SSS" depart="282.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:LS" depart="282.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SSS" depart="283.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:LS" depart="283.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:L" depart="284.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:LSS" depart="285.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:RR" depart="285.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:SL" depart="286.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:LSRSS" depart="289.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SSS" depart="289.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:SLLR" depart="290.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:SSL" depart="290.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:SSS" depart="290.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:SSS" depart="291.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:SSL" depart="291.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:R" depart="291.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:SSLLSRS" depart="292.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:SR" depart="292.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:L" depart="293.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:SSRSS" depart="294.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:SSS" depart="294.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:SSLR" depart="295.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:RR" depart="295.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:SSS" depart="295.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SLRS" depart="297.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:R" depart="298.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:SRSS" depart="298.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:RLSR" depart="299.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:R" depart="300.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:LS" depart="300.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:L" depart="300.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:RR" depart="302.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:SSR" depart="303.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:SSR" depart="303.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:R" depart="303.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:SL" depart="303.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:R" depart="303.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:LL" depart="304.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:SSS" depart="304.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:SSS" depart="305.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SRLS" depart="305.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:RS" depart="305.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:LL" depart="306.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:RSS" depart="307.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:SSR" depart="307.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:SSS" depart="307.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:SRLS" depart="307.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:RR" depart="308.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:LSS" depart="308.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:LRSL" depart="309.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:SSS" depart="309.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:RLLSS" depart="310.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:SSR" depart="311.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:LSS" depart="311.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:SRSLS" depart="312.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:RSR" depart="312.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:RR" depart="312.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:RLSS" depart="312.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:L" depart="313.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:LRSL" depart="313.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:SR" depart="314.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:SSS" depart="315.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:SSS" depart="315.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:RSS" depart="315.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:SLSS" depart="315.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:SRLLS" depart="315.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:SSS" depart="316.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:SSLLSS" depart="316.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:SR" depart="316.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:SSLS" depart="316.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:SSLS" depart="317.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:RS" depart="317.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:SSS" depart="317.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:LSL" depart="318.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:SSS" depart="318.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:L" depart="319.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:RR" depart="320.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:R" depart="321.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:SL" depart="321.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:SSR" depart="321.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:SLRS" depart="321.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:SRSS" depart="322.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:L" depart="323.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:R" depart="323.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:RLSS" depart="323.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:LL" depart="324.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:SRRS" depart="324.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:RSR" depart="325.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:L" depart="325.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:SSRSRSRL" depart="325.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:R" depart="326.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:SSS" depart="326.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:SR" depart="328.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SR" depart="329.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:R" depart="329.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:SLS" depart="330.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:SSS" depart="331.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:SSR" depart="332.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:SR" depart="332.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SRRS" depart="333.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:R" depart="333.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:SL" depart="334.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:RLLRS" depart="334.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:LRSS" depart="334.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:SR" depart="335.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:SSS" depart="335.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:SSS" depart="337.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:SSS" depart="337.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:SSLLSR" depart="338.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:L" depart="340.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:SR" depart="340.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:SRRLS" depart="341.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:SSS" depart="342.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:L" depart="342.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:SLSS" depart="344.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:SSS" depart="345.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:SL" depart="346.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:RS" depart="346.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:L" depart="346.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:SRS" depart="347.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:LS" depart="347.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SSL" depart="347.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:L" depart="348.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:SSS" depart="348.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:L" depart="350.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:SSS" depart="350.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:SLLS" depart="351.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:RLR" depart="351.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:SLS" depart="351.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:SSS" depart="351.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:SSS" depart="352.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:L" depart="352.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:SLSS" depart="354.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:SRRS" depart="355.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:SSRL" depart="356.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSL" depart="356.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:LSS" depart="357.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:RR" depart="357.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:SL" depart="357.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:RS" depart="358.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SRS" depart="359.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:LL" depart="359.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:SRSS" depart="359.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:SRSRS" depart="359.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:SSLSLR" depart="359.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:SSL" depart="360.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:LL" depart="360.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:SSLS" depart="361.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SSR" depart="361.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:SSS" depart="363.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:RLLSS" depart="363.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:SSLR" depart="363.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:SSS" depart="363.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:SRSRS" depart="365.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:LS" depart="365.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:SRS" depart="366.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:SSS" depart="366.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSS" depart="367.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:R" depart="368.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:SRRS" depart="368.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:SRLS" depart="368.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:SSS" depart="369.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:SSRS" depart="369.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:SSS" depart="369.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:SSRSS" depart="369.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:R" depart="370.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SSRRSS" depart="371.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:LRRLS" depart="371.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:SSS" depart="372.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:SSS" depart="372.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:RLSS" depart="372.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:SSS" depart="372.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:SSS" depart="373.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:SSRSS" depart="373.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:SSS" depart="373.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:SSLS" depart="375.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:SSRS" depart="375.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:SLS" depart="376.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:LS" depart="376.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:R" depart="377.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:SL" depart="377.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:SL" depart="378.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:LSS" depart="378.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:LS" depart="378.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:SSR" depart="379.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:LSL" depart="379.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:RSS" depart="380.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:SSLR" depart="380.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:SSS" depart="381.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:LS" depart="382.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:L" depart="382.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:SSS" depart="384.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:SSS" depart="384.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:SSS" depart="384.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:SSS" depart="384.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SSR" depart="385.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:L" depart="385.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:LSS" depart="385.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:RS" depart="385.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:SLS" depart="386.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:L" depart="386.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:LRL" depart="386.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:LS" depart="389.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:SSS" depart="389.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:SRSS" depart="389.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:SSRSS" depart="389.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:SSLSLSS" depart="390.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:L" depart="390.12" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:SSS" depart="390.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:L" depart="390.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:R" depart="390.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:RLSLSS" depart="391.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:SRSS" depart="391.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:SSS" depart="391.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:RS" depart="391.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:SSS" depart="393.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:SRSS" depart="394.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:LSS" depart="395.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:LS" depart="396.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:SRS" depart="397.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:RLR" depart="398.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:LL" depart="399.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:RSLR" depart="399.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:SSS" depart="399.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:SSS" depart="401.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:SLRS" depart="401.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:SLSS" depart="401.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:L" depart="401.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:SRRS" depart="402.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:LRLLS" depart="403.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:SSRRL" depart="403.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:SSS" depart="405.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:SSLLR" depart="405.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:SSRRSS" depart="405.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:LS" depart="405.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:R" depart="405.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:LSL" depart="406.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:RSR" depart="407.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:LRLS" depart="408.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:LS" depart="408.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:L" depart="408.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:LS" depart="409.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:SSS" depart="409.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:SR" depart="410.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:SR" depart="411.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:SSR" depart="412.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:LL" depart="412.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:SSS" depart="413.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:SSS" depart="413.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:SR" depart="413.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:LRRS" depart="414.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:SLSS" depart="415.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:SLRRS" depart="415.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:SSS" depart="415.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:RS" depart="416.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:SR" depart="416.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:SR" depart="416.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:SRSS" depart="416.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:R" depart="417.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:SLRLS" depart="418.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:L" depart="419.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:RSS" depart="419.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:SL" depart="420.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:SSS" depart="420.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:RS" depart="420.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:SRRS" depart="421.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:SSR" depart="422.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:LRRS" depart="422.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:R" depart="423.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:L" depart="424.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:R" depart="424.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:L" depart="424.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:LSS" depart="425.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:RS" depart="425.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:R" depart="426.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:SL" depart="426.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:R" depart="427.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:LSS" depart="428.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:RSR" depart="430.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:R" depart="431.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:SSS" depart="431.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:RLLS" depart="432.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:SSRRSS" depart="434.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:LSS" depart="434.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:SSS" depart="436.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:SRLLS" depart="436.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:SSS" depart="437.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:SR" depart="437.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:SSLR" depart="437.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SSS" depart="437.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:L" depart="437.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:SSLR" depart="438.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:SR" depart="438.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:L" depart="438.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:SSS" depart="439.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:SLS" depart="440.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:SLRS" depart="441.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:SL" depart="443.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:L" depart="444.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:L" depart="444.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:SLLS" depart="444.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:SL" depart="444.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:SR" depart="445.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:LRRSRS" depart="445.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:SSR" depart="445.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:RLSS" depart="446.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:LSRL" depart="446.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:SSS" depart="446.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:SLS" depart="447.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:SSS" depart="448.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SSS" depart="449.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:LL" depart="450.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:SRSLLR" depart="450.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:SSLLSS" depart="450.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:R" depart="451.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:RS" depart="451.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:RSS" depart="452.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:SSS" depart="452.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:SR" depart="452.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:SL" depart="452.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:SSL" depart="453.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:RLSS" depart="453.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:SSS" depart="454.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:RLRS" depart="454.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:SSS" depart="454.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:SSR" depart="455.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:SRS" depart="455.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:L" depart="455.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:SRLS" depart="455.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:SSS" depart="456.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:SSS" depart="456.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:SSLS" depart="456.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:SLS" depart="456.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:SSLSS" depart="456.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:RR" depart="457.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:L" depart="457.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:RS" depart="457.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:SRSRL" depart="458.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:SRSRS" depart="458.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:R" depart="458.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:SLLR" depart="459.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:LL" depart="459.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:SL" depart="461.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:LL" depart="462.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:RSS" depart="462.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:SSL" depart="462.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:R" depart="463.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:SSLLSRL" depart="463.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:SRS" depart="464.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:SSLSS" depart="464.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:SL" depart="464.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:LL" depart="465.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:SLS" depart="465.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:SR" depart="466.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:SSS" depart="466.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.90" type="cav" route="A1W-A1:SSS" depart="467.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:SR" depart="467.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:SSS" depart="468.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:SSS" depart="468.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:R" depart="468.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.91" type="cav" route="A1W-A1:SSS" depart="468.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.92" type="cav" route="A1W-A1:SRS" depart="469.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:SSS" depart="470.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:SSRSS" depart="472.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:SRLS" depart="472.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:SLSS" depart="472.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:RR" depart="472.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:SRS" depart="472.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:L" depart="473.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.93" type="cav" route="A1W-A1:SRS" depart="473.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:R" depart="473.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:RR" depart="473.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:LSS" depart="474.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:R" depart="475.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:LSRSL" depart="476.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:LL" depart="476.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:SSLS" depart="476.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:RS" depart="477.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:RR" depart="477.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:L" depart="478.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:LRLS" depart="478.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:R" depart="479.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSS" depart="480.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:SSS" depart="480.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:LSS" depart="480.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:SSS" depart="481.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:SSS" depart="481.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:R" depart="481.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.94" type="cav" route="A1W-A1:SSS" depart="483.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:SSRRLS" depart="484.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.108" type="cav" route="A2W-A2:SLRS" depart="484.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:SSS" depart="484.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:RS" depart="485.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:SLLS" depart="485.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:SLS" depart="486.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.109" type="cav" route="A2W-A2:SR" depart="487.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:SL" depart="488.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:SRLLR" depart="488.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:LL" depart="490.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:LSS" depart="490.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:LSS" depart="490.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:RSS" depart="490.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:SRSS" depart="491.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:RS" depart="491.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:RSLLSS" depart="491.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:RS" depart="491.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:SR" depart="492.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:SSRRSS" depart="492.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:RLRS" depart="493.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:SSS" depart="493.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:R" depart="493.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.95" type="cav" route="A1W-A1:LL" depart="494.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:RR" depart="494.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:R" depart="495.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:SSS" depart="495.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:SSS" depart="495.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.110" type="cav" route="A2W-A2:SSS" depart="495.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.96" type="cav" route="A1W-A1:RR" depart="496.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:RS" depart="497.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:SRSS" depart="498.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.111" type="cav" route="A2W-A2:R" depart="500.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.112" type="cav" route="A2W-A2:SSS" depart="500.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:SSL" depart="500.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.97" type="cav" route="A1W-A1:SRLR" depart="500.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.98" type="cav" route="A1W-A1:SSS" depart="501.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.113" type="cav" route="A2W-A2:LL" depart="501.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:LS" depart="501.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:L" depart="503.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SR" depart="503.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:SSS" depart="504.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:SSS" depart="504.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:L" depart="505.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:SSS" depart="505.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:SL" depart="505.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:SSL" depart="505.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:LL" depart="506.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.114" type="cav" route="A2W-A2:LL" depart="506.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:SSLS" depart="507.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.99" type="cav" route="A1W-A1:SSS" depart="507.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:SSS" depart="509.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:SSS" depart="509.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:SSS" depart="510.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:RS" depart="510.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.115" type="cav" route="A2W-A2:SLLS" depart="511.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:SRRLS" depart="511.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:SRRS" depart="511.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.116" type="cav" route="A2W-A2:SSS" depart="511.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:SRS" depart="512.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.117" type="cav" route="A2W-A2:LSS" depart="512.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.118" type="cav" route="A2W-A2:SSS" depart="512.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:SSS" depart="512.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:LS" depart="513.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:SRSRL" depart="513.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:SL" depart="513.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SSL" depart="515.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.119" type="cav" route="A2W-A2:SLSS" depart="516.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.120" type="cav" route="A2W-A2:R" depart="516.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.121" type="cav" route="A2W-A2:SSS" depart="517.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:SRS" depart="517.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:R" depart="517.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:RSS" depart="517.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:SSLS" depart="518.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:L" depart="518.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.122" type="cav" route="A2W-A2:SSR" depart="518.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:LS" depart="519.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.123" type="cav" route="A2W-A2:LL" depart="519.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.100" type="cav" route="A1W-A1:SRLS" depart="519.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:SLLS" depart="520.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:SRSS" depart="520.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:L" depart="521.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:SLS" depart="521.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:R" depart="522.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:SSS" depart="522.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:RS" depart="523.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.124" type="cav" route="A2W-A2:SR" depart="523.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.82" type="cav" route="C0E-C0:SR" depart="524.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.83" type="cav" route="C0E-C0:LL" depart="524.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:RLSS" depart="525.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:LL" depart="525.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:SLSRL" depart="527.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:SLRLS" depart="527.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:SSS" depart="528.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:SSRL" depart="528.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.84" type="cav" route="C0E-C0:LSRL" depart="528.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:R" depart="529.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:SSRS" depart="530.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:R" depart="530.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:LL" depart="531.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:SSS" depart="531.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:SL" depart="533.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:SL" depart="533.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:SSLLR" depart="534.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.101" type="cav" route="A1W-A1:RS" depart="534.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:R" depart="534.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:L" depart="534.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:LRSS" depart="534.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:LS" depart="535.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:RS" depart="536.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:L" depart="536.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:RSS" depart="537.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:SRS" depart="537.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:LSS" depart="537.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:LRSS" depart="538.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:R" depart="538.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:SSS" depart="538.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:LS" depart="540.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.102" type="cav" route="A1W-A1:SSS" depart="540.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:RSLSR" depart="541.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:RSS" depart="542.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:RSS" depart="542.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:SSS" depart="543.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:SSS" depart="543.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:SRSS" depart="544.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:RSLSLSR" depart="545.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.103" type="cav" route="A1W-A1:SSS" depart="546.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:SL" depart="547.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:L" depart="547.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:R" depart="547.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:SSS" depart="548.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:SRSLS" depart="548.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.125" type="cav" route="A2W-A2:SLSLS" depart="550.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.85" type="cav" route="C0E-C0:R" depart="550.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:SRLLS" depart="550.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:SSL" depart="551.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:SSS" depart="551.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:L" depart="551.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.86" type="cav" route="C0E-C0:R" depart="551.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:LS" depart="553.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.87" type="cav" route="C0E-C0:SSS" depart="554.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.88" type="cav" route="C0E-C0:R" depart="556.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.104" type="cav" route="A1W-A1:SSS" depart="557.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.126" type="cav" route="A2W-A2:SSLSS" depart="557.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:SR" depart="557.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:R" depart="557.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:R" depart="558.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:SSLLSR" depart="559.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:SSS" depart="560.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:L" depart="561.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.105" type="cav" route="A1W-A1:LRSS" depart="561.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:L" depart="562.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:SSS" depart="562.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:L" depart="562.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.89" type="cav" route="C0E-C0:SSS" depart="562.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:SRRS" depart="562.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:SSRRSL" depart="562.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:SSS" depart="563.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:SSRL" depart="563.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.106" type="cav" route="A1W-A1:SLLS" depart="563.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:RSR" depart="564.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:SSS" depart="565.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:RS" depart="565.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.127" type="cav" route="A2W-A2:SLSLS" depart="565.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:SSS" depart="565.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:SL" depart="566.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.90" type="cav" route="C1E-C1:RS" depart="566.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.91" type="cav" route="C1E-C1:RS" depart="567.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:SSS" depart="568.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.92" type="cav" route="C1E-C1:SSS" depart="568.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:SSL" depart="568.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:RR" depart="569.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.128" type="cav" route="A2W-A2:SSS" depart="569.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:L" depart="570.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.107" type="cav" route="A1W-A1:SSRS" depart="570.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:LS" depart="571.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:SR" depart="572.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.97" type="cav" route="C2E-C2:SSS" depart="572.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.93" type="cav" route="C1E-C1:LL" depart="573.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:LSRRSS" depart="574.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:RSS" depart="574.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:SSS" depart="576.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SSRSS" depart="576.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:L" depart="577.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:SSR" depart="577.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:SSL" depart="577.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.94" type="cav" route="C1E-C1:SSRL" depart="577.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.95" type="cav" route="C1E-C1:LS" depart="577.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:SSR" depart="577.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:LS" depart="578.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:SLSRS" depart="578.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.108" type="cav" route="A1W-A1:LRSS" depart="579.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:SSL" depart="579.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:SSLS" depart="580.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.129" type="cav" route="A2W-A2:SLSS" depart="581.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:R" depart="581.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.109" type="cav" route="A1W-A1:RS" depart="581.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:R" depart="581.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:L" depart="581.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:SL" depart="581.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.90" type="cav" route="C0E-C0:LRSS" depart="582.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.92" type="cav" route="A0N-A0:SSLSLSS" depart="582.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.98" type="cav" route="C2E-C2:SRSS" depart="583.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.93" type="cav" route="A0N-A0:LSS" depart="584.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.130" type="cav" route="A2W-A2:SSR" depart="584.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.96" type="cav" route="C1E-C1:RS" depart="585.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.91" type="cav" route="C0E-C0:LSS" depart="586.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:L" depart="587.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.92" type="cav" route="C0E-C0:SSS" depart="587.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.131" type="cav" route="A2W-A2:R" depart="587.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:L" depart="589.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.94" type="cav" route="A0N-A0:SSS" depart="589.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:SSS" depart="589.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.106" type="cav" route="C0N-C0:L" depart="589.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:SSL" depart="589.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.99" type="cav" route="C2E-C2:L" depart="590.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.93" type="cav" route="C0E-C0:SSS" depart="590.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:LSS" depart="590.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.132" type="cav" route="A2W-A2:R" depart="590.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.110" type="cav" route="A1W-A1:SRLS" depart="591.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:SRRS" depart="591.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.111" type="cav" route="A1W-A1:RS" depart="591.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.112" type="cav" route="A1W-A1:SLS" depart="592.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.133" type="cav" route="A2W-A2:SSR" depart="592.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:RSS" depart="592.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:R" depart="593.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.95" type="cav" route="A0N-A0:LRRLS" depart="593.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.100" type="cav" route="C2E-C2:L" depart="593.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.96" type="cav" route="A0N-A0:R" depart="593.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:LS" depart="593.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.97" type="cav" route="C1E-C1:RR" depart="594.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.91" type="cav" route="B0N-B0:RS" depart="596.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.97" type="cav" route="A0N-A0:LSS" depart="596.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.107" type="cav" route="C0N-C0:SSS" depart="596.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.92" type="cav" route="B0N-B0:SRS" depart="597.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:R" depart="598.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.98" type="cav" route="A0N-A0:SSR" depart="598.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.99" type="cav" route="A0N-A0:SR" depart="598.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.93" type="cav" route="B0N-B0:SSLS" depart="599.80" departLane="1" departPos="base" departSpeed="max" />
</routes>