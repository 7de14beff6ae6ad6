<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="hdv" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="yellow" />
  <vType id="cav" carFollowModel="IDM" accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="15.0" length="5.0" minGap="2.5" tau="1.0" speedFactor="1" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" lcSpeedGain="0" lcKeepRight="0" color="cyan" />
  <route id="A0N-A0:LL" edges="A0N-A0 A0-B0 B0-B0N" />
  <route id="A0N-A0:LRLLS" edges="A0N-A0 A0-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:LRSLR" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:LRSRS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0N-A0:LRSS" edges="A0N-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:LSL" edges="A0N-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0N-A0:LSRL" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A0N-A0:LSRSS" edges="A0N-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:LSS" edges="A0N-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A0N-A0:R" edges="A0N-A0 A0-A0W" />
  <route id="A0N-A0:SLLRRSS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SLLS" edges="A0N-A0 A0-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SLRS" edges="A0N-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0N-A0:SLSLLR" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A0N-A0:SLSLS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SLSRRL" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A0N-A0:SLSRS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A0N-A0:SLSS" edges="A0N-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SR" edges="A0N-A0 A0-A1 A1-A1W" />
  <route id="A0N-A0:SSLLRS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A0N-A0:SSLLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A0N-A0:SSLR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0N-A0:SSLSLSLR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="A0N-A0:SSLSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A0N-A0:SSLSR" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0N-A0:SSLSS" edges="A0N-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0N-A0:SSR" edges="A0N-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0N-A0:SSS" edges="A0N-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:L" edges="A0W-A0 A0-A0N" />
  <route id="A0W-A0:RLRS" edges="A0W-A0 A0-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:RLSRL" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:RLSRRSS" edges="A0W-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:RR" edges="A0W-A0 A0-A1 A1-A1W" />
  <route id="A0W-A0:RSLR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A0W-A0:RSLSLLRS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="A0W-A0:RSLSR" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A0W-A0:RSLSS" edges="A0W-A0 A0-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:RSR" edges="A0W-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:RSS" edges="A0W-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SL" edges="A0W-A0 A0-B0 B0-B0N" />
  <route id="A0W-A0:SRLS" edges="A0W-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A0W-A0:SRRLR" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="A0W-A0:SRRLS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SRRS" edges="A0W-A0 A0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SRSLR" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A0W-A0:SRSLS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:SRSRS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SRSS" edges="A0W-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSL" edges="A0W-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A0W-A0:SSRRLLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A0W-A0:SSRRLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="A0W-A0:SSRRSLS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="A0W-A0:SSRRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="A0W-A0:SSRSL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="A0W-A0:SSRSRL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A0W-A0:SSRSRSL" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="A0W-A0:SSRSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="A0W-A0:SSRSS" edges="A0W-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="A0W-A0:SSS" edges="A0W-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LL" edges="A1W-A1 A1-A0 A0-A0W" />
  <route id="A1W-A1:LRL" edges="A1W-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A1W-A1:LRRSLR" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:LRRSS" edges="A1W-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A1W-A1:LRSL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0N" />
  <route id="A1W-A1:LRSRL" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A1W-A1:LRSS" edges="A1W-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:LS" edges="A1W-A1 A1-A0 A0-A0N" />
  <route id="A1W-A1:RLLSLR" edges="A1W-A1 A1-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="A1W-A1:RLR" edges="A1W-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="A1W-A1:RLSLR" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A1W-A1:RLSS" edges="A1W-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A1W-A1:RR" edges="A1W-A1 A1-A2 A2-A2W" />
  <route id="A1W-A1:RS" edges="A1W-A1 A1-A2 A2-A2S" />
  <route id="A1W-A1:SLLS" edges="A1W-A1 A1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A1W-A1:SLRS" edges="A1W-A1 A1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A1W-A1:SLS" edges="A1W-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A1W-A1:SRLLR" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A1W-A1:SRLLSS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A1W-A1:SRLR" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="A1W-A1:SRLS" edges="A1W-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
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
  <route id="A2S-A2:RLRRS" edges="A2S-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:RLSLS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2S-A2:RLSS" edges="A2S-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:RR" edges="A2S-A2 A2-B2 B2-B2S" />
  <route id="A2S-A2:RSLR" edges="A2S-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2S-A2:RSR" edges="A2S-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2S-A2:RSS" edges="A2S-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SL" edges="A2S-A2 A2-A1 A1-A1W" />
  <route id="A2S-A2:SRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2S-A2:SRRLLR" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2S-A2:SRRLS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="A2S-A2:SRRS" edges="A2S-A2 A2-A1 A1-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SRSRL" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="A2S-A2:SRSRS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2S-A2:SRSS" edges="A2S-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSL" edges="A2S-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2S-A2:SSRL" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A2S-A2:SSRRLS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2S-A2:SSRRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="A2S-A2:SSRSRL" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="A2S-A2:SSRSRSRL" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="A2S-A2:SSRSS" edges="A2S-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2S-A2:SSS" edges="A2S-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:LL" edges="A2W-A2 A2-A1 A1-A1W" />
  <route id="A2W-A2:LRLS" edges="A2W-A2 A2-A1 A1-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:LRSLS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:LRSRS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:LRSS" edges="A2W-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:LSL" edges="A2W-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="A2W-A2:LSRL" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="A2W-A2:LSRRLS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:LSRSS" edges="A2W-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:LSS" edges="A2W-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:R" edges="A2W-A2 A2-A2S" />
  <route id="A2W-A2:SLLS" edges="A2W-A2 A2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="A2W-A2:SLRRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="A2W-A2:SLRS" edges="A2W-A2 A2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SLSLLR" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="A2W-A2:SLSLS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="A2W-A2:SLSRS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="A2W-A2:SLSS" edges="A2W-A2 A2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SR" edges="A2W-A2 A2-B2 B2-B2S" />
  <route id="A2W-A2:SSLLRS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="A2W-A2:SSLLSRS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="A2W-A2:SSLR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="A2W-A2:SSLSLSLLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="A2W-A2:SSLSR" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="A2W-A2:SSLSS" edges="A2W-A2 A2-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="A2W-A2:SSR" edges="A2W-A2 A2-B2 B2-C2 C2-C2S" />
  <route id="A2W-A2:SSS" edges="A2W-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:LL" edges="B0N-B0 B0-C0 C0-C0N" />
  <route id="B0N-B0:LRRSS" edges="B0N-B0 B0-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:LRSL" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:LRSS" edges="B0N-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B0N-B0:LS" edges="B0N-B0 B0-C0 C0-C0E" />
  <route id="B0N-B0:RLSR" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="B0N-B0:RLSS" edges="B0N-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:RR" edges="B0N-B0 B0-A0 A0-A0N" />
  <route id="B0N-B0:RS" edges="B0N-B0 B0-A0 A0-A0W" />
  <route id="B0N-B0:SLLS" edges="B0N-B0 B0-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SLRL" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B0N-B0:SLRRSL" edges="B0N-B0 B0-B1 B1-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="B0N-B0:SLS" edges="B0N-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="B0N-B0:SRLLSS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SRLR" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="B0N-B0:SRLS" edges="B0N-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B0N-B0:SRRS" edges="B0N-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SRS" edges="B0N-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="B0N-B0:SSLLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C1E" />
  <route id="B0N-B0:SSLLSS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B0N-B0:SSLR" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="B0N-B0:SSLS" edges="B0N-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="B0N-B0:SSRL" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2S" />
  <route id="B0N-B0:SSRRSS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="B0N-B0:SSRS" edges="B0N-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="B0N-B0:SSS" edges="B0N-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="B2S-B2:LL" edges="B2S-B2 B2-A2 A2-A2S" />
  <route id="B2S-B2:LRRSRS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:LRRSS" edges="B2S-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:LRSL" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="B2S-B2:LRSRSRRRS" edges="B2S-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="B2S-B2:LS" edges="B2S-B2 B2-A2 A2-A2W" />
  <route id="B2S-B2:RLLSS" edges="B2S-B2 B2-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:RLSS" edges="B2S-B2 B2-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:RR" edges="B2S-B2 B2-C2 C2-C2S" />
  <route id="B2S-B2:RS" edges="B2S-B2 B2-C2 C2-C2E" />
  <route id="B2S-B2:SLLS" edges="B2S-B2 B2-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SLRS" edges="B2S-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="B2S-B2:SLS" edges="B2S-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="B2S-B2:SRLLSS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SRLS" edges="B2S-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="B2S-B2:SRRL" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2E" />
  <route id="B2S-B2:SRRS" edges="B2S-B2 B2-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SRS" edges="B2S-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="B2S-B2:SSLLSR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2W" />
  <route id="B2S-B2:SSLLSS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="B2S-B2:SSLR" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="B2S-B2:SSLS" edges="B2S-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="B2S-B2:SSRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="B2S-B2:SSRRL" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C1E" />
  <route id="B2S-B2:SSRRSS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="B2S-B2:SSRS" edges="B2S-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="B2S-B2:SSS" edges="B2S-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LL" edges="C0E-C0 C0-C1 C1-C1E" />
  <route id="C0E-C0:LRLS" edges="C0E-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:LRRLR" edges="C0E-C0 C0-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:LRRS" edges="C0E-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0E-C0:LRSLR" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C0E-C0:LRSRL" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0E-C0:LRSRS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:LRSS" edges="C0E-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:LSL" edges="C0E-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0E-C0:LSRL" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0E-C0:LSRRSLS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C0E-C0:LSRSS" edges="C0E-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:LSS" edges="C0E-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:R" edges="C0E-C0 C0-C0N" />
  <route id="C0E-C0:SLLRS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SLLS" edges="C0E-C0 C0-B0 B0-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SLRRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0E-C0:SLRS" edges="C0E-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0E-C0:SLSLR" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C0E-C0:SLSLS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0E-C0:SLSRS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SLSS" edges="C0E-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0E-C0:SR" edges="C0E-C0 C0-B0 B0-B0N" />
  <route id="C0E-C0:SSLLRRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0E-C0:SSLLSRS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C2 C2-C2S" />
  <route id="C0E-C0:SSLLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C0E-C0:SSLR" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0E-C0:SSLSS" edges="C0E-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C0E-C0:SSR" edges="C0E-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0E-C0:SSS" edges="C0E-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:L" edges="C0N-C0 C0-C0E" />
  <route id="C0N-C0:RLRLS" edges="C0N-C0 C0-B0 B0-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C0N-C0:RLRS" edges="C0N-C0 C0-B0 B0-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:RLSLS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0N-C0:RLSRRL" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C0N-C0:RLSS" edges="C0N-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:RR" edges="C0N-C0 C0-B0 B0-B0N" />
  <route id="C0N-C0:RSLR" edges="C0N-C0 C0-B0 B0-A0 A0-A1 A1-A1W" />
  <route id="C0N-C0:RSR" edges="C0N-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C0N-C0:RSS" edges="C0N-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C0N-C0:SL" edges="C0N-C0 C0-C1 C1-C1E" />
  <route id="C0N-C0:SRLLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C0N-C0:SRLRS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SRLS" edges="C0N-C0 C0-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C0N-C0:SRRS" edges="C0N-C0 C0-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SRSRL" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C0N-C0:SRSRS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C0N-C0:SRSS" edges="C0N-C0 C0-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C0N-C0:SSL" edges="C0N-C0 C0-C1 C1-C2 C2-C2E" />
  <route id="C0N-C0:SSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C0N-C0:SSRRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C0N-C0:SSRSRL" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C0N-C0:SSRSS" edges="C0N-C0 C0-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C0N-C0:SSS" edges="C0N-C0 C0-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:LL" edges="C1E-C1 C1-C2 C2-C2E" />
  <route id="C1E-C1:LRL" edges="C1E-C1 C1-C2 C2-B2 B2-B2S" />
  <route id="C1E-C1:LRSL" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C1E-C1:LRSS" edges="C1E-C1 C1-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:LS" edges="C1E-C1 C1-C2 C2-C2S" />
  <route id="C1E-C1:RLLSS" edges="C1E-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:RLR" edges="C1E-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C1E-C1:RLSR" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:RLSS" edges="C1E-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:RR" edges="C1E-C1 C1-C0 C0-C0E" />
  <route id="C1E-C1:RS" edges="C1E-C1 C1-C0 C0-C0N" />
  <route id="C1E-C1:SLLR" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2S" />
  <route id="C1E-C1:SLLS" edges="C1E-C1 C1-B1 B1-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SLRRL" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C1E-C1:SLRS" edges="C1E-C1 C1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C1E-C1:SLS" edges="C1E-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C1E-C1:SRLR" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C1E-C1:SRLS" edges="C1E-C1 C1-B1 B1-B0 B0-A0 A0-A0W" />
  <route id="C1E-C1:SRRS" edges="C1E-C1 C1-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SRS" edges="C1E-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C1E-C1:SSLLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C1E-C1:SSLLSS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-B2 B2-C2 C2-C2E" />
  <route id="C1E-C1:SSLR" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C1E-C1:SSLS" edges="C1E-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C1E-C1:SSRL" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C1E-C1:SSRRSS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C1E-C1:SSRS" edges="C1E-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C1E-C1:SSS" edges="C1E-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:L" edges="C2E-C2 C2-C2S" />
  <route id="C2E-C2:RLSLS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2S" />
  <route id="C2E-C2:RLSS" edges="C2E-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:RR" edges="C2E-C2 C2-C1 C1-C1E" />
  <route id="C2E-C2:RSLLSS" edges="C2E-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-B2S" />
  <route id="C2E-C2:RSR" edges="C2E-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2E-C2:RSS" edges="C2E-C2 C2-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SL" edges="C2E-C2 C2-B2 B2-B2S" />
  <route id="C2E-C2:SRLRL" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-A0W" />
  <route id="C2E-C2:SRLRRSS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRLRS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SRLS" edges="C2E-C2 C2-B2 B2-B1 B1-A1 A1-A1W" />
  <route id="C2E-C2:SRRLS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SRRS" edges="C2E-C2 C2-B2 B2-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SRSLR" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-A0 A0-A0N" />
  <route id="C2E-C2:SRSRS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-C0 C0-C0E" />
  <route id="C2E-C2:SRSS" edges="C2E-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2E-C2:SSL" edges="C2E-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2E-C2:SSRRSLS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C0 C0-C0N" />
  <route id="C2E-C2:SSRRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2E-C2:SSRSL" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0W" />
  <route id="C2E-C2:SSRSS" edges="C2E-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2E-C2:SSS" edges="C2E-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:LL" edges="C2S-C2 C2-B2 B2-B2S" />
  <route id="C2S-C2:LRSS" edges="C2S-C2 C2-B2 B2-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:LSL" edges="C2S-C2 C2-B2 B2-A2 A2-A2S" />
  <route id="C2S-C2:LSRL" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A1W" />
  <route id="C2S-C2:LSRRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-B1 B1-C1 C1-C1E" />
  <route id="C2S-C2:LSRSRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-B0 B0-C0 C0-C0E" />
  <route id="C2S-C2:LSRSS" edges="C2S-C2 C2-B2 B2-A2 A2-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:LSS" edges="C2S-C2 C2-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:R" edges="C2S-C2 C2-C2E" />
  <route id="C2S-C2:SLLS" edges="C2S-C2 C2-C1 C1-B1 B1-B2 B2-B2S" />
  <route id="C2S-C2:SLRRL" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-C0 C0-C0N" />
  <route id="C2S-C2:SLRS" edges="C2S-C2 C2-C1 C1-B1 B1-B0 B0-B0N" />
  <route id="C2S-C2:SLSLR" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A2 A2-A2W" />
  <route id="C2S-C2:SLSRRL" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-B0 B0-B0N" />
  <route id="C2S-C2:SLSRS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SLSS" edges="C2S-C2 C2-C1 C1-B1 B1-A1 A1-A1W" />
  <route id="C2S-C2:SR" edges="C2S-C2 C2-C1 C1-C1E" />
  <route id="C2S-C2:SSLLRRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-A1 A1-A0 A0-A0N" />
  <route id="C2S-C2:SSLLSRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:SSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-B0N" />
  <route id="C2S-C2:SSLSLLRRS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-B1 B1-B2 B2-A2 A2-A2W" />
  <route id="C2S-C2:SSLSLSLR" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-B2 B2-B2S" />
  <route id="C2S-C2:SSLSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A1 A1-A2 A2-A2S" />
  <route id="C2S-C2:SSLSS" edges="C2S-C2 C2-C1 C1-C0 C0-B0 B0-A0 A0-A0W" />
  <route id="C2S-C2:SSR" edges="C2S-C2 C2-C1 C1-C0 C0-C0E" />
  <route id="C2S-C2:SSS" edges="C2S-C2 C2-C1 C1-C0 C0-C0N" />
  <vehicle id="A0N-A0.0" type="cav" route="A0N-A0:LSS" depart="0.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.1" type="cav" route="A0N-A0:R" depart="0.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.0" type="cav" route="C2S-C2:SSLR" depart="1.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.0" type="cav" route="B0N-B0:LS" depart="1.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.0" type="cav" route="B2S-B2:SSS" depart="2.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.1" type="cav" route="B2S-B2:SLS" depart="2.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.2" type="cav" route="A0N-A0:SR" depart="2.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.0" type="cav" route="C2E-C2:RSS" depart="3.03" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.0" type="cav" route="C1E-C1:LS" depart="3.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.1" type="cav" route="C2S-C2:LSS" depart="4.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.0" type="cav" route="C0E-C0:R" depart="4.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.2" type="cav" route="C2S-C2:LSL" depart="4.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.0" type="cav" route="A2S-A2:SRSRS" depart="4.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.0" type="cav" route="C0N-C0:RSR" depart="4.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.0" type="cav" route="A2W-A2:R" depart="5.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.1" type="cav" route="B0N-B0:SSS" depart="5.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.1" type="cav" route="C0N-C0:SSS" depart="5.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.1" type="cav" route="A2W-A2:R" depart="5.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.1" type="cav" route="C0E-C0:SLRS" depart="6.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.2" type="cav" route="C0N-C0:RSS" depart="6.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.2" type="cav" route="C0E-C0:SSS" depart="6.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.1" type="cav" route="C1E-C1:SSLS" depart="7.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.1" type="cav" route="A2S-A2:SRLS" depart="7.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.3" type="cav" route="C0N-C0:SSS" depart="8.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.2" type="cav" route="C1E-C1:SLLR" depart="8.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.1" type="cav" route="C2E-C2:SSS" depart="9.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.3" type="cav" route="C2S-C2:SSLSS" depart="9.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.2" type="cav" route="C2E-C2:RLSLS" depart="9.04" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.4" type="cav" route="C0N-C0:SL" depart="9.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.3" type="cav" route="C2E-C2:L" depart="9.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.2" type="cav" route="A2S-A2:L" depart="10.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.2" type="cav" route="A2W-A2:SSS" depart="11.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.0" type="cav" route="A1W-A1:RS" depart="12.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.3" type="cav" route="A2W-A2:SR" depart="12.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.2" type="cav" route="B0N-B0:RLSR" depart="12.96" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.4" type="cav" route="C2E-C2:SSS" depart="13.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.5" type="cav" route="C0N-C0:SRRS" depart="13.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.6" type="cav" route="C0N-C0:SL" depart="14.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.4" type="cav" route="A2W-A2:R" depart="14.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.3" type="cav" route="A0N-A0:SSLR" depart="14.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.3" type="cav" route="A2S-A2:L" depart="14.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.7" type="cav" route="C0N-C0:L" depart="14.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.0" type="cav" route="A0W-A0:SSS" depart="14.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.3" type="cav" route="B0N-B0:SSS" depart="14.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.4" type="cav" route="B0N-B0:SRS" depart="14.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.1" type="cav" route="A0W-A0:SSL" depart="15.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.5" type="cav" route="B0N-B0:LS" depart="16.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.8" type="cav" route="C0N-C0:RLSLS" depart="16.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.6" type="cav" route="B0N-B0:SRLR" depart="16.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.3" type="cav" route="C0E-C0:SR" depart="16.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.9" type="cav" route="C0N-C0:L" depart="16.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.10" type="cav" route="C0N-C0:SSS" depart="18.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.4" type="cav" route="A0N-A0:LSS" depart="18.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.5" type="cav" route="C2E-C2:SSS" depart="18.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.4" type="cav" route="A2S-A2:SSS" depart="18.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.2" type="cav" route="B2S-B2:SSS" depart="20.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.5" type="cav" route="A0N-A0:SSLLSS" depart="20.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.11" type="cav" route="C0N-C0:RSS" depart="20.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.12" type="cav" route="C0N-C0:SSS" depart="21.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.5" type="cav" route="A2S-A2:SL" depart="21.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.3" type="cav" route="B2S-B2:SRS" depart="21.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.6" type="cav" route="A0N-A0:SR" depart="21.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.4" type="cav" route="B2S-B2:SLS" depart="21.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.5" type="cav" route="A2W-A2:SSS" depart="22.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.13" type="cav" route="C0N-C0:RLRS" depart="22.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.1" type="cav" route="A1W-A1:SRRS" depart="22.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.2" type="cav" route="A0W-A0:RSS" depart="22.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.7" type="cav" route="A0N-A0:SSS" depart="22.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.2" type="cav" route="A1W-A1:SSLLSS" depart="23.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.3" type="cav" route="A1W-A1:SRS" depart="23.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.7" type="cav" route="B0N-B0:SSRL" depart="24.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.14" type="cav" route="C0N-C0:RSS" depart="24.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.8" type="cav" route="A0N-A0:LSS" depart="24.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.9" type="cav" route="A0N-A0:SSS" depart="24.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.4" type="cav" route="A1W-A1:SRLLSS" depart="25.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.10" type="cav" route="A0N-A0:SR" depart="25.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.6" type="cav" route="A2W-A2:SSS" depart="26.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.6" type="cav" route="A2S-A2:RSS" depart="26.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.4" type="cav" route="C0E-C0:SR" depart="26.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.3" type="cav" route="C1E-C1:SLS" depart="27.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.7" type="cav" route="A2W-A2:SSS" depart="27.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.11" type="cav" route="A0N-A0:SSLR" depart="27.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.8" type="cav" route="B0N-B0:SSS" depart="28.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.6" type="cav" route="C2E-C2:SRLS" depart="28.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.9" type="cav" route="B0N-B0:RS" depart="28.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.5" type="cav" route="A1W-A1:LL" depart="28.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.5" type="cav" route="C0E-C0:LSL" depart="28.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.7" type="cav" route="A2S-A2:RR" depart="28.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.5" type="cav" route="B2S-B2:SSS" depart="29.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.4" type="cav" route="C2S-C2:SSS" depart="29.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.4" type="cav" route="C1E-C1:SSRRSS" depart="29.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.6" type="cav" route="A1W-A1:SSS" depart="30.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.15" type="cav" route="C0N-C0:L" depart="30.57" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.7" type="cav" route="C2E-C2:SSRSS" depart="31.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.6" type="cav" route="B2S-B2:RS" depart="31.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.5" type="cav" route="C2S-C2:SSLLRRS" depart="33.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.8" type="cav" route="C2E-C2:L" depart="34.36" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.3" type="cav" route="A0W-A0:SRSS" depart="34.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.7" type="cav" route="A1W-A1:RLR" depart="35.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.8" type="cav" route="A2S-A2:L" depart="35.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.4" type="cav" route="A0W-A0:SRSLS" depart="36.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.5" type="cav" route="A0W-A0:SRLS" depart="37.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.9" type="cav" route="C2E-C2:SSS" depart="37.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.9" type="cav" route="A2S-A2:SL" depart="37.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.10" type="cav" route="C2E-C2:SL" depart="37.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.8" type="cav" route="A2W-A2:LRSLS" depart="38.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.10" type="cav" route="A2S-A2:L" depart="38.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.11" type="cav" route="A2S-A2:SL" depart="38.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.5" type="cav" route="C1E-C1:RR" depart="39.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.10" type="cav" route="B0N-B0:LRSS" depart="39.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.12" type="cav" route="A0N-A0:SLSS" depart="39.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.11" type="cav" route="C2E-C2:SSS" depart="40.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.9" type="cav" route="A2W-A2:SR" depart="40.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.6" type="cav" route="C0E-C0:LRSRL" depart="41.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.7" type="cav" route="C0E-C0:R" depart="41.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.12" type="cav" route="A2S-A2:SRSRL" depart="41.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.6" type="cav" route="C2S-C2:LSS" depart="42.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.6" type="cav" route="C1E-C1:SSS" depart="42.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.6" type="cav" route="A0W-A0:SL" depart="42.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.13" type="cav" route="A2S-A2:RSLR" depart="42.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.11" type="cav" route="B0N-B0:SSLR" depart="43.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.7" type="cav" route="C2S-C2:SR" depart="44.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.13" type="cav" route="A0N-A0:R" depart="44.22" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.12" type="cav" route="C2E-C2:RSS" depart="44.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.14" type="cav" route="A0N-A0:R" depart="44.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.7" type="cav" route="C1E-C1:SLS" depart="44.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.15" type="cav" route="A0N-A0:SSR" depart="45.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.8" type="cav" route="C0E-C0:SR" depart="45.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.7" type="cav" route="B2S-B2:SSS" depart="45.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.16" type="cav" route="C0N-C0:RR" depart="45.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.9" type="cav" route="C0E-C0:LL" depart="46.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.17" type="cav" route="C0N-C0:RR" depart="46.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.8" type="cav" route="C1E-C1:SSS" depart="46.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.10" type="cav" route="C0E-C0:SSR" depart="46.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.16" type="cav" route="A0N-A0:LSS" depart="46.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.10" type="cav" route="A2W-A2:LSS" depart="47.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.17" type="cav" route="A0N-A0:R" depart="47.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.14" type="cav" route="A2S-A2:SSS" depart="47.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.11" type="cav" route="A2W-A2:SSR" depart="47.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.9" type="cav" route="C1E-C1:SSS" depart="47.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.8" type="cav" route="C2S-C2:SSS" depart="47.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.11" type="cav" route="C0E-C0:R" depart="47.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.18" type="cav" route="A0N-A0:SSR" depart="48.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.15" type="cav" route="A2S-A2:SSS" depart="48.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.12" type="cav" route="B0N-B0:LS" depart="48.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.8" type="cav" route="A1W-A1:SLS" depart="48.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.19" type="cav" route="A0N-A0:R" depart="48.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.13" type="cav" route="B0N-B0:SSS" depart="49.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.9" type="cav" route="C2S-C2:R" depart="49.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.16" type="cav" route="A2S-A2:SSRRLS" depart="49.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.14" type="cav" route="B0N-B0:LS" depart="49.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.8" type="cav" route="B2S-B2:SSS" depart="50.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.17" type="cav" route="A2S-A2:RSLR" depart="50.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.13" type="cav" route="C2E-C2:SSRSS" depart="51.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.9" type="cav" route="B2S-B2:RS" depart="51.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.10" type="cav" route="B2S-B2:SRRS" depart="51.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.12" type="cav" route="A2W-A2:LSL" depart="51.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.20" type="cav" route="A0N-A0:SSR" depart="51.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.13" type="cav" route="A2W-A2:SSLSS" depart="51.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.7" type="cav" route="A0W-A0:SL" depart="51.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.18" type="cav" route="A2S-A2:SL" depart="52.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.10" type="cav" route="C2S-C2:SSLSS" depart="52.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.11" type="cav" route="C2S-C2:R" depart="53.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.11" type="cav" route="B2S-B2:SLS" depart="53.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.12" type="cav" route="C2S-C2:R" depart="54.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.12" type="cav" route="C0E-C0:SSS" depart="54.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.13" type="cav" route="C2S-C2:SSR" depart="54.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.14" type="cav" route="A2W-A2:LRSRS" depart="54.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.14" type="cav" route="C2E-C2:SRSRS" depart="54.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.12" type="cav" route="B2S-B2:SLS" depart="54.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.10" type="cav" route="C1E-C1:SSRS" depart="55.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.14" type="cav" route="C2S-C2:SSLSLLRRS" depart="56.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.9" type="cav" route="A1W-A1:SSLS" depart="56.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.15" type="cav" route="C2E-C2:RSS" depart="56.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.13" type="cav" route="B2S-B2:SRRL" depart="57.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.15" type="cav" route="A2W-A2:SSLSR" depart="57.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.18" type="cav" route="C0N-C0:SRSS" depart="57.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.15" type="cav" route="B0N-B0:RR" depart="57.82" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.8" type="cav" route="A0W-A0:SRRLR" depart="58.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.19" type="cav" route="C0N-C0:SSS" depart="58.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.16" type="cav" route="A2W-A2:SSS" depart="59.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.16" type="cav" route="B0N-B0:LRSS" depart="60.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.16" type="cav" route="C2E-C2:SSRSS" depart="60.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.9" type="cav" route="A0W-A0:RLSRL" depart="60.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.17" type="cav" route="C2E-C2:SL" depart="60.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.21" type="cav" route="A0N-A0:LSL" depart="60.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.10" type="cav" route="A1W-A1:SRRS" depart="60.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.17" type="cav" route="A2W-A2:LSS" depart="61.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.18" type="cav" route="A2W-A2:SR" depart="61.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.14" type="cav" route="B2S-B2:SLS" depart="61.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.13" type="cav" route="C0E-C0:SSS" depart="62.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.14" type="cav" route="C0E-C0:SR" depart="62.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.18" type="cav" route="C2E-C2:SSL" depart="62.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.15" type="cav" route="B2S-B2:SSS" depart="63.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.17" type="cav" route="B0N-B0:SSS" depart="63.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.15" type="cav" route="C0E-C0:LSL" depart="63.76" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.19" type="cav" route="A2W-A2:SSLR" depart="64.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.11" type="cav" route="C1E-C1:RS" depart="64.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.11" type="cav" route="A1W-A1:SSLS" depart="64.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.12" type="cav" route="A1W-A1:SSS" depart="65.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.10" type="cav" route="A0W-A0:SRSS" depart="65.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.15" type="cav" route="C2S-C2:SLSS" depart="65.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.19" type="cav" route="C2E-C2:RSS" depart="65.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.16" type="cav" route="C0E-C0:SLRS" depart="65.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.19" type="cav" route="A2S-A2:SSS" depart="66.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.22" type="cav" route="A0N-A0:SLLRRSS" depart="66.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.17" type="cav" route="C0E-C0:SSS" depart="67.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.20" type="cav" route="C2E-C2:L" depart="67.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.11" type="cav" route="A0W-A0:SL" depart="68.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.20" type="cav" route="C0N-C0:L" depart="68.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.16" type="cav" route="B2S-B2:SLRS" depart="68.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.18" type="cav" route="C0E-C0:SSS" depart="69.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.12" type="cav" route="A0W-A0:SL" depart="69.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.18" type="cav" route="B0N-B0:SSS" depart="69.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.13" type="cav" route="A0W-A0:L" depart="69.68" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.19" type="cav" route="B0N-B0:SRS" depart="69.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.21" type="cav" route="C2E-C2:L" depart="70.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.13" type="cav" route="A1W-A1:RS" depart="70.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.20" type="cav" route="B0N-B0:RLSR" depart="70.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.12" type="cav" route="C1E-C1:LL" depart="70.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.23" type="cav" route="A0N-A0:SLSS" depart="71.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.22" type="cav" route="C2E-C2:RSLLSS" depart="71.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.14" type="cav" route="A1W-A1:SSS" depart="71.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.16" type="cav" route="C2S-C2:LSL" depart="71.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.20" type="cav" route="A2S-A2:L" depart="71.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.17" type="cav" route="B2S-B2:RR" depart="72.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.21" type="cav" route="C0N-C0:SL" depart="72.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.24" type="cav" route="A0N-A0:SSR" depart="72.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.25" type="cav" route="A0N-A0:LRLLS" depart="73.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.20" type="cav" route="A2W-A2:R" depart="73.05" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.19" type="cav" route="C0E-C0:R" depart="73.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.21" type="cav" route="B0N-B0:LL" depart="73.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.15" type="cav" route="A1W-A1:SSS" depart="74.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.13" type="cav" route="C1E-C1:LS" depart="74.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.20" type="cav" route="C0E-C0:SSLSS" depart="75.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.26" type="cav" route="A0N-A0:SSS" depart="75.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.23" type="cav" route="C2E-C2:SSRSS" depart="75.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.27" type="cav" route="A0N-A0:SLSLS" depart="75.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.21" type="cav" route="A2W-A2:R" depart="76.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.21" type="cav" route="C0E-C0:SSR" depart="76.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.22" type="cav" route="A2W-A2:SSR" depart="76.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.22" type="cav" route="C0N-C0:SL" depart="76.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.18" type="cav" route="B2S-B2:LL" depart="76.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.17" type="cav" route="C2S-C2:SSR" depart="76.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.23" type="cav" route="A2W-A2:SSR" depart="77.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.23" type="cav" route="C0N-C0:SSS" depart="77.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.22" type="cav" route="B0N-B0:SSS" depart="77.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.24" type="cav" route="C2E-C2:SSS" depart="77.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.21" type="cav" route="A2S-A2:RLRRS" depart="77.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.22" type="cav" route="C0E-C0:SSS" depart="77.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.18" type="cav" route="C2S-C2:SLRS" depart="78.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.19" type="cav" route="C2S-C2:R" depart="78.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.14" type="cav" route="C1E-C1:SSRS" depart="78.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.16" type="cav" route="A1W-A1:RLSLR" depart="78.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.22" type="cav" route="A2S-A2:L" depart="78.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.17" type="cav" route="A1W-A1:SSS" depart="79.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.25" type="cav" route="C2E-C2:SSS" depart="79.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.28" type="cav" route="A0N-A0:SSR" depart="79.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.23" type="cav" route="C0E-C0:LL" depart="80.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.24" type="cav" route="C0N-C0:L" depart="80.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.15" type="cav" route="C1E-C1:SRS" depart="81.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.24" type="cav" route="C0E-C0:R" depart="81.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.23" type="cav" route="A2S-A2:L" depart="82.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.16" type="cav" route="C1E-C1:SSRS" depart="82.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.17" type="cav" route="C1E-C1:LL" depart="82.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.19" type="cav" route="B2S-B2:SSS" depart="82.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.14" type="cav" route="A0W-A0:SSRRLLS" depart="83.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.24" type="cav" route="A2W-A2:LSS" depart="83.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.15" type="cav" route="A0W-A0:SSS" depart="83.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.29" type="cav" route="A0N-A0:SSLSS" depart="84.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.25" type="cav" route="A2W-A2:R" depart="84.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.25" type="cav" route="C0E-C0:R" depart="84.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.24" type="cav" route="A2S-A2:RSLR" depart="84.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.18" type="cav" route="A1W-A1:SSS" depart="85.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.26" type="cav" route="A2W-A2:SLSRS" depart="85.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.16" type="cav" route="A0W-A0:SSS" depart="86.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.19" type="cav" route="A1W-A1:LRSRL" depart="86.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.25" type="cav" route="C0N-C0:SRLS" depart="86.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.17" type="cav" route="A0W-A0:L" depart="87.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.20" type="cav" route="A1W-A1:SSLR" depart="87.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.27" type="cav" route="A2W-A2:SSLLSRS" depart="87.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.26" type="cav" route="C0N-C0:SRSS" depart="89.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.25" type="cav" route="A2S-A2:SSL" depart="89.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.28" type="cav" route="A2W-A2:R" depart="89.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.26" type="cav" route="A2S-A2:SSS" depart="91.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.30" type="cav" route="A0N-A0:SSS" depart="91.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.20" type="cav" route="C2S-C2:R" depart="91.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.29" type="cav" route="A2W-A2:R" depart="92.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.27" type="cav" route="C0N-C0:SRLLS" depart="92.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.30" type="cav" route="A2W-A2:LSS" depart="92.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.28" type="cav" route="C0N-C0:SL" depart="93.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.29" type="cav" route="C0N-C0:SSRL" depart="93.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.26" type="cav" route="C2E-C2:SSL" depart="93.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.18" type="cav" route="C1E-C1:LS" depart="94.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.27" type="cav" route="C2E-C2:RR" depart="94.79" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.20" type="cav" route="B2S-B2:SSS" depart="95.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.28" type="cav" route="C2E-C2:SSS" depart="95.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.29" type="cav" route="C2E-C2:SRLRS" depart="95.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.21" type="cav" route="A1W-A1:SRS" depart="95.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.27" type="cav" route="A2S-A2:SL" depart="95.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.31" type="cav" route="A2W-A2:LSS" depart="95.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.18" type="cav" route="A0W-A0:SRSS" depart="95.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.21" type="cav" route="C2S-C2:SSS" depart="95.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.19" type="cav" route="C1E-C1:SLLS" depart="96.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.23" type="cav" route="B0N-B0:SSS" depart="96.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.32" type="cav" route="A2W-A2:R" depart="96.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.19" type="cav" route="A0W-A0:L" depart="96.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.31" type="cav" route="A0N-A0:LSS" depart="96.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.20" type="cav" route="A0W-A0:SL" depart="97.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.21" type="cav" route="B2S-B2:LS" depart="97.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.24" type="cav" route="B0N-B0:SSS" depart="97.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.20" type="cav" route="C1E-C1:RLSS" depart="97.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.22" type="cav" route="C2S-C2:LSL" depart="97.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.30" type="cav" route="C0N-C0:L" depart="99.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.23" type="cav" route="C2S-C2:R" depart="99.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.30" type="cav" route="C2E-C2:SL" depart="99.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.28" type="cav" route="A2S-A2:SRRLS" depart="99.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.24" type="cav" route="C2S-C2:SSR" depart="100.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.32" type="cav" route="A0N-A0:SLSS" depart="101.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.21" type="cav" route="C1E-C1:RS" depart="102.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.29" type="cav" route="A2S-A2:L" depart="103.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.26" type="cav" route="C0E-C0:SSLLSRS" depart="103.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.25" type="cav" route="C2S-C2:R" depart="103.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.22" type="cav" route="B2S-B2:SRRS" depart="104.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.31" type="cav" route="C0N-C0:SRSS" depart="104.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.31" type="cav" route="C2E-C2:SSS" depart="104.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.27" type="cav" route="C0E-C0:R" depart="104.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.32" type="cav" route="C0N-C0:L" depart="104.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.32" type="cav" route="C2E-C2:SSL" depart="104.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.33" type="cav" route="A0N-A0:LL" depart="105.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.33" type="cav" route="C0N-C0:SL" depart="105.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.34" type="cav" route="C0N-C0:RSS" depart="106.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.22" type="cav" route="C1E-C1:LS" depart="106.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.25" type="cav" route="B0N-B0:LL" depart="107.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.30" type="cav" route="A2S-A2:RSR" depart="107.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.33" type="cav" route="A2W-A2:SSS" depart="107.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.34" type="cav" route="A2W-A2:SR" depart="107.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.22" type="cav" route="A1W-A1:RS" depart="107.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.21" type="cav" route="A0W-A0:RSLSR" depart="107.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.22" type="cav" route="A0W-A0:RSS" depart="107.81" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.34" type="cav" route="A0N-A0:LRSLR" depart="107.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.33" type="cav" route="C2E-C2:L" depart="108.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.23" type="cav" route="A1W-A1:RS" depart="108.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.35" type="cav" route="A0N-A0:LSL" depart="108.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.26" type="cav" route="C2S-C2:SSLSS" depart="108.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.36" type="cav" route="A0N-A0:R" depart="109.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.23" type="cav" route="A0W-A0:L" depart="109.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.24" type="cav" route="A1W-A1:SSS" depart="109.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.26" type="cav" route="B0N-B0:SSLS" depart="109.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.34" type="cav" route="C2E-C2:L" depart="110.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.37" type="cav" route="A0N-A0:SSS" depart="110.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.25" type="cav" route="A1W-A1:LS" depart="110.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.24" type="cav" route="A0W-A0:SSRSS" depart="111.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.38" type="cav" route="A0N-A0:LRSRS" depart="111.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.25" type="cav" route="A0W-A0:RR" depart="111.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.39" type="cav" route="A0N-A0:SSR" depart="112.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.35" type="cav" route="C0N-C0:SSL" depart="112.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.23" type="cav" route="B2S-B2:SSRRSS" depart="113.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.27" type="cav" route="B0N-B0:SSLS" depart="113.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.26" type="cav" route="A1W-A1:SLS" depart="113.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.27" type="cav" route="A1W-A1:SLS" depart="113.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.31" type="cav" route="A2S-A2:RR" depart="113.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.28" type="cav" route="C0E-C0:LRSS" depart="114.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.28" type="cav" route="A1W-A1:SRLLR" depart="114.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.36" type="cav" route="C0N-C0:RSS" depart="115.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.40" type="cav" route="A0N-A0:LSS" depart="115.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.24" type="cav" route="B2S-B2:LL" depart="115.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.27" type="cav" route="C2S-C2:R" depart="116.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.28" type="cav" route="B0N-B0:SRS" depart="116.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.35" type="cav" route="C2E-C2:SRSS" depart="116.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.29" type="cav" route="B0N-B0:SSLS" depart="116.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.23" type="cav" route="C1E-C1:RS" depart="116.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.25" type="cav" route="B2S-B2:LL" depart="116.83" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.29" type="cav" route="C0E-C0:SSR" depart="116.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.36" type="cav" route="C2E-C2:SSS" depart="117.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.37" type="cav" route="C0N-C0:SSRSS" depart="117.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.35" type="cav" route="A2W-A2:SSLR" depart="117.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.28" type="cav" route="C2S-C2:SSS" depart="117.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.32" type="cav" route="A2S-A2:SRRS" depart="118.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.24" type="cav" route="C1E-C1:SSRL" depart="118.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.33" type="cav" route="A2S-A2:SRSS" depart="118.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.25" type="cav" route="C1E-C1:RS" depart="119.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.26" type="cav" route="A0W-A0:RSLSLLRS" depart="120.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.26" type="cav" route="C1E-C1:SSLLSS" depart="120.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.41" type="cav" route="A0N-A0:SR" depart="122.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.26" type="cav" route="B2S-B2:SLS" depart="122.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.30" type="cav" route="B0N-B0:RS" depart="122.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.29" type="cav" route="C2S-C2:LSRSRSS" depart="122.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.34" type="cav" route="A2S-A2:SSS" depart="122.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.35" type="cav" route="A2S-A2:L" depart="123.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.36" type="cav" route="A2S-A2:SSL" depart="123.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.37" type="cav" route="A2S-A2:SL" depart="123.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.31" type="cav" route="B0N-B0:SSS" depart="123.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.29" type="cav" route="A1W-A1:RLR" depart="124.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.27" type="cav" route="C1E-C1:SLRRL" depart="124.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.42" type="cav" route="A0N-A0:SSS" depart="124.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.43" type="cav" route="A0N-A0:SSLSLSLR" depart="125.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.27" type="cav" route="A0W-A0:SL" depart="125.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.36" type="cav" route="A2W-A2:SSS" depart="126.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.38" type="cav" route="A2S-A2:RR" depart="127.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.39" type="cav" route="A2S-A2:SSS" depart="127.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.30" type="cav" route="C2S-C2:LSL" depart="127.91" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.30" type="cav" route="A1W-A1:SRS" depart="127.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.37" type="cav" route="C2E-C2:SL" depart="128.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.40" type="cav" route="A2S-A2:SRRLLR" depart="128.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.38" type="cav" route="C2E-C2:L" depart="129.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.28" type="cav" route="C1E-C1:LS" depart="129.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.29" type="cav" route="C1E-C1:RLR" depart="129.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.27" type="cav" route="B2S-B2:SSRS" depart="130.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.30" type="cav" route="C0E-C0:SLSRS" depart="130.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.44" type="cav" route="A0N-A0:SSS" depart="131.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.28" type="cav" route="B2S-B2:SSRRL" depart="131.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.39" type="cav" route="C2E-C2:SL" depart="131.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.41" type="cav" route="A2S-A2:SSS" depart="131.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.38" type="cav" route="C0N-C0:SL" depart="131.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.30" type="cav" route="C1E-C1:RS" depart="131.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.45" type="cav" route="A0N-A0:SSLSS" depart="132.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.31" type="cav" route="C0E-C0:LRSLR" depart="133.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.31" type="cav" route="A1W-A1:SSLS" depart="133.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.31" type="cav" route="C2S-C2:LSRSS" depart="133.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.39" type="cav" route="C0N-C0:SRSS" depart="133.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.40" type="cav" route="C2E-C2:L" depart="133.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.32" type="cav" route="A1W-A1:SSS" depart="134.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.33" type="cav" route="A1W-A1:SSS" depart="134.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.32" type="cav" route="B0N-B0:SSS" depart="134.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.32" type="cav" route="C0E-C0:SR" depart="134.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.28" type="cav" route="A0W-A0:RSS" depart="135.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.33" type="cav" route="B0N-B0:SSLS" depart="135.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.40" type="cav" route="C0N-C0:RSS" depart="135.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.37" type="cav" route="A2W-A2:SR" depart="135.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.29" type="cav" route="A0W-A0:SRSLS" depart="136.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.42" type="cav" route="A2S-A2:L" depart="136.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.30" type="cav" route="A0W-A0:SSRSS" depart="136.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.32" type="cav" route="C2S-C2:LSRL" depart="136.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.43" type="cav" route="A2S-A2:SSRRLS" depart="136.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.31" type="cav" route="C1E-C1:SSS" depart="136.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.34" type="cav" route="A1W-A1:SSLLSS" depart="136.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.32" type="cav" route="C1E-C1:SSS" depart="137.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.34" type="cav" route="B0N-B0:SSLS" depart="137.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.44" type="cav" route="A2S-A2:RSS" depart="138.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.31" type="cav" route="A0W-A0:RR" depart="138.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.41" type="cav" route="C2E-C2:SL" depart="139.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.33" type="cav" route="C2S-C2:R" depart="139.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.38" type="cav" route="A2W-A2:SLRS" depart="139.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.35" type="cav" route="B0N-B0:RS" depart="139.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.36" type="cav" route="B0N-B0:SSRRSS" depart="139.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.45" type="cav" route="A2S-A2:SSS" depart="140.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.33" type="cav" route="C1E-C1:SSS" depart="140.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.46" type="cav" route="A2S-A2:RLSS" depart="140.65" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.29" type="cav" route="B2S-B2:RS" depart="140.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.37" type="cav" route="B0N-B0:SSLS" depart="141.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.35" type="cav" route="A1W-A1:RS" depart="141.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.34" type="cav" route="C1E-C1:SRS" depart="142.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.41" type="cav" route="C0N-C0:L" depart="142.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.35" type="cav" route="C1E-C1:LRSS" depart="142.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.47" type="cav" route="A2S-A2:RSS" depart="143.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.36" type="cav" route="A1W-A1:SSLS" depart="143.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.39" type="cav" route="A2W-A2:R" depart="143.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.33" type="cav" route="C0E-C0:SSS" depart="144.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.34" type="cav" route="C0E-C0:R" depart="144.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.34" type="cav" route="C2S-C2:R" depart="144.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.46" type="cav" route="A0N-A0:SSS" depart="145.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.48" type="cav" route="A2S-A2:SSL" depart="145.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.40" type="cav" route="A2W-A2:LSS" depart="145.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.36" type="cav" route="C1E-C1:SSLR" depart="145.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.41" type="cav" route="A2W-A2:SR" depart="145.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.32" type="cav" route="A0W-A0:RSR" depart="146.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.42" type="cav" route="A2W-A2:LSL" depart="147.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.33" type="cav" route="A0W-A0:SRSLS" depart="147.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.43" type="cav" route="A2W-A2:LL" depart="147.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.30" type="cav" route="B2S-B2:SLS" depart="148.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.37" type="cav" route="C1E-C1:SLRS" depart="148.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.34" type="cav" route="A0W-A0:SSRRSLS" depart="149.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.38" type="cav" route="B0N-B0:SSLS" depart="149.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.37" type="cav" route="A1W-A1:SRLS" depart="150.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.35" type="cav" route="A0W-A0:SSL" depart="150.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.42" type="cav" route="C2E-C2:RR" depart="150.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.49" type="cav" route="A2S-A2:L" depart="151.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.38" type="cav" route="A1W-A1:LRSS" depart="151.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.35" type="cav" route="C2S-C2:SR" depart="151.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.36" type="cav" route="C2S-C2:LSS" depart="152.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.31" type="cav" route="B2S-B2:LS" depart="152.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.39" type="cav" route="A1W-A1:SSS" depart="153.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.39" type="cav" route="B0N-B0:RLSS" depart="153.29" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.35" type="cav" route="C0E-C0:SSLSS" depart="153.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.36" type="cav" route="A0W-A0:L" depart="154.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.40" type="cav" route="B0N-B0:LS" depart="154.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.36" type="cav" route="C0E-C0:SLSS" depart="154.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.38" type="cav" route="C1E-C1:LS" depart="154.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.43" type="cav" route="C2E-C2:SSS" depart="155.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.37" type="cav" route="C2S-C2:LL" depart="155.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.44" type="cav" route="A2W-A2:SLSRS" depart="156.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.37" type="cav" route="A0W-A0:RSLSS" depart="156.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.44" type="cav" route="C2E-C2:SSS" depart="157.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.37" type="cav" route="C0E-C0:SSS" depart="157.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.42" type="cav" route="C0N-C0:SSL" depart="158.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.32" type="cav" route="B2S-B2:RR" depart="158.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.47" type="cav" route="A0N-A0:SSLSS" depart="158.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.43" type="cav" route="C0N-C0:RSR" depart="159.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.45" type="cav" route="A2W-A2:SSS" depart="159.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.38" type="cav" route="C2S-C2:R" depart="160.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.38" type="cav" route="A0W-A0:RSS" depart="160.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.44" type="cav" route="C0N-C0:SL" depart="160.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.33" type="cav" route="B2S-B2:LL" depart="161.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.39" type="cav" route="C1E-C1:SRLS" depart="161.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.50" type="cav" route="A2S-A2:RSR" depart="162.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.39" type="cav" route="A0W-A0:SSS" depart="162.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.34" type="cav" route="B2S-B2:SSLS" depart="162.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.51" type="cav" route="A2S-A2:SRRS" depart="162.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.45" type="cav" route="C2E-C2:RSS" depart="163.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.41" type="cav" route="B0N-B0:RR" depart="164.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.52" type="cav" route="A2S-A2:SL" depart="164.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.40" type="cav" route="A1W-A1:LL" depart="164.84" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.41" type="cav" route="A1W-A1:SLRS" depart="165.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.53" type="cav" route="A2S-A2:L" depart="165.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.45" type="cav" route="C0N-C0:RSS" depart="166.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.38" type="cav" route="C0E-C0:SLLRS" depart="166.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.42" type="cav" route="B0N-B0:RS" depart="167.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.43" type="cav" route="B0N-B0:SRLS" depart="167.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.46" type="cav" route="A2W-A2:SSS" depart="167.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.46" type="cav" route="C2E-C2:L" depart="168.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.40" type="cav" route="A0W-A0:SL" depart="168.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.41" type="cav" route="A0W-A0:L" depart="168.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.47" type="cav" route="C2E-C2:SRRS" depart="168.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.35" type="cav" route="B2S-B2:SRS" depart="169.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.42" type="cav" route="A0W-A0:SL" depart="169.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.44" type="cav" route="B0N-B0:RS" depart="169.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.39" type="cav" route="C2S-C2:SSS" depart="170.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.47" type="cav" route="A2W-A2:SR" depart="170.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.40" type="cav" route="C2S-C2:LRSS" depart="170.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.48" type="cav" route="A2W-A2:R" depart="170.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.43" type="cav" route="A0W-A0:SRSS" depart="172.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.48" type="cav" route="C2E-C2:SRSLR" depart="172.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.49" type="cav" route="C2E-C2:SSS" depart="173.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.42" type="cav" route="A1W-A1:LRSL" depart="173.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.46" type="cav" route="C0N-C0:L" depart="173.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.49" type="cav" route="A2W-A2:LRSS" depart="174.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.40" type="cav" route="C1E-C1:LS" depart="174.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.41" type="cav" route="C1E-C1:SSRS" depart="174.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.47" type="cav" route="C0N-C0:L" depart="174.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.36" type="cav" route="B2S-B2:RS" depart="175.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.48" type="cav" route="C0N-C0:RSS" depart="175.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.45" type="cav" route="B0N-B0:RS" depart="175.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.39" type="cav" route="C0E-C0:SSS" depart="175.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.41" type="cav" route="C2S-C2:SSR" depart="175.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.42" type="cav" route="C2S-C2:R" depart="176.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.48" type="cav" route="A0N-A0:SR" depart="176.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.50" type="cav" route="A2W-A2:SSS" depart="176.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.42" type="cav" route="C1E-C1:SLLS" depart="176.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.44" type="cav" route="A0W-A0:SRRLS" depart="176.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.49" type="cav" route="C0N-C0:SSRSS" depart="176.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.45" type="cav" route="A0W-A0:L" depart="176.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.40" type="cav" route="C0E-C0:LSRL" depart="177.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.54" type="cav" route="A2S-A2:SSL" depart="178.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.50" type="cav" route="C0N-C0:SSL" depart="179.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.51" type="cav" route="C0N-C0:L" depart="179.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.46" type="cav" route="A0W-A0:SSRSRSL" depart="179.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.41" type="cav" route="C0E-C0:SLSS" depart="179.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.49" type="cav" route="A0N-A0:LSS" depart="180.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.47" type="cav" route="A0W-A0:SSS" depart="180.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.42" type="cav" route="C0E-C0:SR" depart="180.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.50" type="cav" route="A0N-A0:SR" depart="180.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.55" type="cav" route="A2S-A2:RSR" depart="181.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.37" type="cav" route="B2S-B2:RS" depart="181.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.46" type="cav" route="B0N-B0:LL" depart="181.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.43" type="cav" route="A1W-A1:SSS" depart="181.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.38" type="cav" route="B2S-B2:RS" depart="181.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.43" type="cav" route="C0E-C0:SR" depart="182.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.48" type="cav" route="A0W-A0:RSS" depart="182.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.51" type="cav" route="A0N-A0:LSS" depart="183.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.44" type="cav" route="C0E-C0:SSLLSS" depart="183.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.47" type="cav" route="B0N-B0:SLS" depart="184.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.49" type="cav" route="A0W-A0:SSL" depart="185.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.51" type="cav" route="A2W-A2:R" depart="185.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.52" type="cav" route="A0N-A0:SSS" depart="185.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.45" type="cav" route="C0E-C0:SSS" depart="185.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.43" type="cav" route="C1E-C1:SLS" depart="186.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.50" type="cav" route="C2E-C2:SL" depart="186.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.52" type="cav" route="A2W-A2:LSS" depart="187.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.56" type="cav" route="A2S-A2:L" depart="187.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.43" type="cav" route="C2S-C2:SSS" depart="188.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.53" type="cav" route="A0N-A0:LSL" depart="188.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.44" type="cav" route="C2S-C2:R" depart="188.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.54" type="cav" route="A0N-A0:SR" depart="188.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.44" type="cav" route="C1E-C1:SRS" depart="188.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.44" type="cav" route="A1W-A1:SSLS" depart="189.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.57" type="cav" route="A2S-A2:SL" depart="189.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.45" type="cav" route="A1W-A1:LRRSLR" depart="189.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.55" type="cav" route="A0N-A0:SSR" depart="189.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.52" type="cav" route="C0N-C0:SRSS" depart="189.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.46" type="cav" route="C0E-C0:SSS" depart="189.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.47" type="cav" route="C0E-C0:SSLSS" depart="190.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.48" type="cav" route="B0N-B0:SSS" depart="190.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.56" type="cav" route="A0N-A0:LL" depart="190.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.57" type="cav" route="A0N-A0:R" depart="190.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.53" type="cav" route="C0N-C0:SSS" depart="190.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.45" type="cav" route="C1E-C1:SSLR" depart="191.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.48" type="cav" route="C0E-C0:LL" depart="191.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.53" type="cav" route="A2W-A2:LSS" depart="191.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.39" type="cav" route="B2S-B2:SLS" depart="191.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.50" type="cav" route="A0W-A0:SL" depart="192.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.54" type="cav" route="A2W-A2:SLRRS" depart="193.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.51" type="cav" route="A0W-A0:L" depart="193.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.51" type="cav" route="C2E-C2:L" depart="194.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.52" type="cav" route="A0W-A0:RLRS" depart="194.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.58" type="cav" route="A0N-A0:SR" depart="194.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.45" type="cav" route="C2S-C2:R" depart="195.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.46" type="cav" route="A1W-A1:LS" depart="195.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.55" type="cav" route="A2W-A2:SSS" depart="195.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.40" type="cav" route="B2S-B2:SSS" depart="195.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.58" type="cav" route="A2S-A2:SRLS" depart="198.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.49" type="cav" route="C0E-C0:R" depart="198.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.59" type="cav" route="A2S-A2:SSS" depart="198.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.59" type="cav" route="A0N-A0:SR" depart="199.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.56" type="cav" route="A2W-A2:SR" depart="200.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.46" type="cav" route="C1E-C1:SSS" depart="202.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.57" type="cav" route="A2W-A2:SSS" depart="202.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.52" type="cav" route="C2E-C2:L" depart="202.61" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.60" type="cav" route="A2S-A2:RR" depart="203.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.47" type="cav" route="C1E-C1:LL" depart="203.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.41" type="cav" route="B2S-B2:SSS" depart="204.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.50" type="cav" route="C0E-C0:SR" depart="204.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.46" type="cav" route="C2S-C2:SLSS" depart="204.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.53" type="cav" route="A0W-A0:SSL" depart="204.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.58" type="cav" route="A2W-A2:SSS" depart="205.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.48" type="cav" route="C1E-C1:SSS" depart="205.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.54" type="cav" route="C0N-C0:L" depart="205.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.60" type="cav" route="A0N-A0:SSS" depart="205.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.54" type="cav" route="A0W-A0:L" depart="205.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.49" type="cav" route="C1E-C1:SSS" depart="206.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.50" type="cav" route="C1E-C1:SSRS" depart="206.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.51" type="cav" route="C0E-C0:SR" depart="207.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.59" type="cav" route="A2W-A2:SSR" depart="208.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.47" type="cav" route="A1W-A1:SRRS" depart="208.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.42" type="cav" route="B2S-B2:SSS" depart="208.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.47" type="cav" route="C2S-C2:SLSS" depart="209.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.52" type="cav" route="C0E-C0:LRLS" depart="209.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.53" type="cav" route="C0E-C0:LSL" depart="209.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.54" type="cav" route="C0E-C0:LL" depart="209.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.53" type="cav" route="C2E-C2:SSS" depart="210.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.61" type="cav" route="A2S-A2:L" depart="210.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.51" type="cav" route="C1E-C1:SRRS" depart="211.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.48" type="cav" route="A1W-A1:LL" depart="211.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.55" type="cav" route="A0W-A0:SSL" depart="212.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.48" type="cav" route="C2S-C2:SSS" depart="212.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.62" type="cav" route="A2S-A2:SSRL" depart="213.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.43" type="cav" route="B2S-B2:SLLS" depart="213.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.49" type="cav" route="C2S-C2:SSS" depart="215.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.55" type="cav" route="C0E-C0:SSS" depart="215.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.52" type="cav" route="C1E-C1:SLS" depart="216.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.56" type="cav" route="C0E-C0:SSS" depart="216.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.57" type="cav" route="C0E-C0:SSR" depart="216.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.50" type="cav" route="C2S-C2:SLSS" depart="217.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.44" type="cav" route="B2S-B2:LS" depart="217.64" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.45" type="cav" route="B2S-B2:SRS" depart="217.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.49" type="cav" route="A1W-A1:RS" depart="217.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.58" type="cav" route="C0E-C0:SSLR" depart="218.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.46" type="cav" route="B2S-B2:SRS" depart="218.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.50" type="cav" route="A1W-A1:SRS" depart="219.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.53" type="cav" route="C1E-C1:SLS" depart="219.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.51" type="cav" route="A1W-A1:SSS" depart="219.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.61" type="cav" route="A0N-A0:SSR" depart="219.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.47" type="cav" route="B2S-B2:SSS" depart="220.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.63" type="cav" route="A2S-A2:L" depart="221.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.62" type="cav" route="A0N-A0:R" depart="221.17" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.64" type="cav" route="A2S-A2:RR" depart="221.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.65" type="cav" route="A2S-A2:SSRSS" depart="221.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.59" type="cav" route="C0E-C0:LL" depart="222.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.60" type="cav" route="A2W-A2:LSL" depart="223.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.49" type="cav" route="B0N-B0:SRS" depart="223.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.54" type="cav" route="C2E-C2:SSS" depart="223.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.60" type="cav" route="C0E-C0:SSLLRRS" depart="223.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.63" type="cav" route="A0N-A0:SLSRRL" depart="223.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.61" type="cav" route="A2W-A2:SSR" depart="224.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.56" type="cav" route="A0W-A0:SSS" depart="225.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.55" type="cav" route="C2E-C2:SRSS" depart="225.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.62" type="cav" route="A2W-A2:LRSS" depart="225.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.57" type="cav" route="A0W-A0:SL" depart="225.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.54" type="cav" route="C1E-C1:SLS" depart="225.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.64" type="cav" route="A0N-A0:LSRL" depart="225.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.50" type="cav" route="B0N-B0:RS" depart="226.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.52" type="cav" route="A1W-A1:SSS" depart="226.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.51" type="cav" route="C2S-C2:R" depart="227.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.55" type="cav" route="C1E-C1:RR" depart="227.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.58" type="cav" route="A0W-A0:SRSS" depart="228.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.65" type="cav" route="A0N-A0:SSS" depart="228.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.52" type="cav" route="C2S-C2:LL" depart="228.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.66" type="cav" route="A0N-A0:SSLLSS" depart="228.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.48" type="cav" route="B2S-B2:SLS" depart="228.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.56" type="cav" route="C1E-C1:SSS" depart="229.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.53" type="cav" route="C2S-C2:SSS" depart="229.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.53" type="cav" route="A1W-A1:LRRSS" depart="229.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.67" type="cav" route="A0N-A0:R" depart="229.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.54" type="cav" route="C2S-C2:R" depart="229.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.51" type="cav" route="B0N-B0:RS" depart="230.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.66" type="cav" route="A2S-A2:SL" depart="230.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.49" type="cav" route="B2S-B2:LL" depart="230.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.61" type="cav" route="C0E-C0:SLSS" depart="231.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.68" type="cav" route="A0N-A0:SR" depart="231.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.55" type="cav" route="C0N-C0:RR" depart="231.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.56" type="cav" route="C0N-C0:SL" depart="231.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.57" type="cav" route="C0N-C0:SSS" depart="231.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.52" type="cav" route="B0N-B0:SSLLR" depart="232.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.53" type="cav" route="B0N-B0:SSS" depart="232.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.50" type="cav" route="B2S-B2:SSS" depart="232.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.54" type="cav" route="A1W-A1:RS" depart="232.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.55" type="cav" route="C2S-C2:SR" depart="232.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.54" type="cav" route="B0N-B0:LL" depart="233.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.57" type="cav" route="C1E-C1:LS" depart="233.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.67" type="cav" route="A2S-A2:RSS" depart="234.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.68" type="cav" route="A2S-A2:L" depart="234.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.63" type="cav" route="A2W-A2:LSS" depart="234.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.56" type="cav" route="C2S-C2:LSS" depart="234.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.58" type="cav" route="C1E-C1:RS" depart="234.74" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.51" type="cav" route="B2S-B2:RS" depart="234.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.55" type="cav" route="B0N-B0:LS" depart="235.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.52" type="cav" route="B2S-B2:SSS" depart="235.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.56" type="cav" route="C2E-C2:SSS" depart="235.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.59" type="cav" route="A0W-A0:L" depart="235.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.53" type="cav" route="B2S-B2:RR" depart="236.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.55" type="cav" route="A1W-A1:LS" depart="236.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.54" type="cav" route="B2S-B2:SSS" depart="237.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.62" type="cav" route="C0E-C0:LSL" depart="237.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.69" type="cav" route="A2S-A2:SRRS" depart="237.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.56" type="cav" route="B0N-B0:SRLLSS" depart="238.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.57" type="cav" route="B0N-B0:SLS" depart="238.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.56" type="cav" route="A1W-A1:RS" depart="238.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.69" type="cav" route="A0N-A0:SSLSS" depart="239.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.57" type="cav" route="C2E-C2:SSS" depart="239.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.60" type="cav" route="A0W-A0:SSS" depart="239.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.63" type="cav" route="C0E-C0:LSL" depart="240.04" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.57" type="cav" route="C2S-C2:R" depart="240.12" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.58" type="cav" route="B0N-B0:SSLS" depart="240.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.58" type="cav" route="C0N-C0:SL" depart="241.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.59" type="cav" route="C0N-C0:SRSRS" depart="241.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.64" type="cav" route="C0E-C0:R" depart="242.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.55" type="cav" route="B2S-B2:SSRL" depart="242.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.57" type="cav" route="A1W-A1:SRS" depart="243.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.59" type="cav" route="C1E-C1:RLLSS" depart="243.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.65" type="cav" route="C0E-C0:SSS" depart="243.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.64" type="cav" route="A2W-A2:SR" depart="244.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.56" type="cav" route="B2S-B2:SRRL" depart="244.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.58" type="cav" route="C2E-C2:SL" depart="244.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.59" type="cav" route="C2E-C2:SSS" depart="244.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.58" type="cav" route="C2S-C2:SR" depart="244.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.57" type="cav" route="B2S-B2:SLLS" depart="245.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.65" type="cav" route="A2W-A2:R" depart="245.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.70" type="cav" route="A0N-A0:SR" depart="245.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.66" type="cav" route="A2W-A2:SSS" depart="245.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.70" type="cav" route="A2S-A2:SL" depart="245.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.58" type="cav" route="B2S-B2:LS" depart="246.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.61" type="cav" route="A0W-A0:L" depart="247.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.60" type="cav" route="C0N-C0:SSL" depart="247.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.58" type="cav" route="A1W-A1:LS" depart="247.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.59" type="cav" route="C2S-C2:SR" depart="248.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.62" type="cav" route="A0W-A0:RSS" depart="248.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.66" type="cav" route="C0E-C0:SLSLS" depart="249.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.67" type="cav" route="A2W-A2:LSL" depart="249.46" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.60" type="cav" route="C2S-C2:SSS" depart="249.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.59" type="cav" route="A1W-A1:LS" depart="250.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.59" type="cav" route="B2S-B2:SRS" depart="250.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.71" type="cav" route="A2S-A2:L" depart="250.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.61" type="cav" route="C2S-C2:SR" depart="250.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.72" type="cav" route="A2S-A2:RR" depart="251.37" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.60" type="cav" route="A1W-A1:SSLS" depart="253.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.61" type="cav" route="A1W-A1:SLS" depart="253.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.63" type="cav" route="A0W-A0:SRSS" depart="253.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.62" type="cav" route="A1W-A1:SRRS" depart="253.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.62" type="cav" route="C2S-C2:R" depart="254.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.63" type="cav" route="C2S-C2:SSS" depart="254.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.71" type="cav" route="A0N-A0:SSS" depart="255.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.64" type="cav" route="A0W-A0:L" depart="255.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.73" type="cav" route="A2S-A2:SSS" depart="255.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.63" type="cav" route="A1W-A1:RS" depart="255.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.72" type="cav" route="A0N-A0:SSLLRS" depart="256.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.60" type="cav" route="C1E-C1:RR" depart="256.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.68" type="cav" route="A2W-A2:LSRRLS" depart="257.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.60" type="cav" route="C2E-C2:SSRRSS" depart="257.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.69" type="cav" route="A2W-A2:R" depart="257.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.61" type="cav" route="C2E-C2:SSS" depart="257.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.62" type="cav" route="C2E-C2:SSRRSS" depart="257.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.65" type="cav" route="A0W-A0:SRRS" depart="257.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.74" type="cav" route="A2S-A2:RR" depart="258.15" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.70" type="cav" route="A2W-A2:SSR" depart="258.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.61" type="cav" route="C1E-C1:SSS" depart="259.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.71" type="cav" route="A2W-A2:SSS" depart="259.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.61" type="cav" route="C0N-C0:RLSS" depart="260.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.64" type="cav" route="C2S-C2:R" depart="260.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.66" type="cav" route="A0W-A0:SSRRLS" depart="261.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.62" type="cav" route="C1E-C1:SLS" depart="261.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.67" type="cav" route="A0W-A0:SL" depart="262.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.62" type="cav" route="C0N-C0:SSL" depart="262.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.63" type="cav" route="C0N-C0:RSS" depart="262.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.63" type="cav" route="C1E-C1:RS" depart="262.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.64" type="cav" route="C0N-C0:SSS" depart="263.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.67" type="cav" route="C0E-C0:LSL" depart="263.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.73" type="cav" route="A0N-A0:SLLS" depart="263.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.74" type="cav" route="A0N-A0:R" depart="263.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.68" type="cav" route="C0E-C0:R" depart="263.90" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.68" type="cav" route="A0W-A0:L" depart="263.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.69" type="cav" route="C0E-C0:R" depart="264.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.72" type="cav" route="A2W-A2:SSR" depart="265.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.69" type="cav" route="A0W-A0:SSL" depart="265.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.70" type="cav" route="C0E-C0:LRRS" depart="265.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.63" type="cav" route="C2E-C2:SSL" depart="265.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.64" type="cav" route="C1E-C1:RR" depart="265.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.65" type="cav" route="C0N-C0:SSS" depart="266.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.65" type="cav" route="C1E-C1:LRSS" depart="266.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.75" type="cav" route="A2S-A2:L" depart="267.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.66" type="cav" route="C1E-C1:SSS" depart="267.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.64" type="cav" route="A1W-A1:LS" depart="267.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.66" type="cav" route="C0N-C0:SSL" depart="267.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.67" type="cav" route="C0N-C0:SSS" depart="267.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.75" type="cav" route="A0N-A0:R" depart="268.11" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.76" type="cav" route="A0N-A0:R" depart="268.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.76" type="cav" route="A2S-A2:RLSLS" depart="268.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.77" type="cav" route="A0N-A0:SSS" depart="268.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.65" type="cav" route="A1W-A1:SRLS" depart="268.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.67" type="cav" route="C1E-C1:RS" depart="269.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.64" type="cav" route="C2E-C2:SL" depart="269.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.59" type="cav" route="B0N-B0:LRSL" depart="269.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.77" type="cav" route="A2S-A2:L" depart="269.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.65" type="cav" route="C2S-C2:LSRRSS" depart="269.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.60" type="cav" route="B0N-B0:SSS" depart="269.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.68" type="cav" route="C1E-C1:SRRS" depart="270.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.73" type="cav" route="A2W-A2:SSLSS" depart="270.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.68" type="cav" route="C0N-C0:SSL" depart="270.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.70" type="cav" route="A0W-A0:L" depart="271.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.66" type="cav" route="C2S-C2:LL" depart="271.29" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.61" type="cav" route="B0N-B0:SRS" depart="271.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.66" type="cav" route="A1W-A1:LS" depart="271.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.67" type="cav" route="C2S-C2:R" depart="272.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.68" type="cav" route="C2S-C2:SSS" depart="272.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.62" type="cav" route="B0N-B0:SSLLSS" depart="273.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.71" type="cav" route="A0W-A0:SSS" depart="273.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.67" type="cav" route="A1W-A1:SSRL" depart="273.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.72" type="cav" route="A0W-A0:SL" depart="273.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.65" type="cav" route="C2E-C2:RLSS" depart="273.57" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.74" type="cav" route="A2W-A2:R" depart="273.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.69" type="cav" route="C1E-C1:RS" depart="273.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.69" type="cav" route="C0N-C0:SL" depart="273.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.78" type="cav" route="A2S-A2:SSS" depart="274.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.75" type="cav" route="A2W-A2:SSS" depart="274.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.76" type="cav" route="A2W-A2:R" depart="275.18" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.70" type="cav" route="C1E-C1:RS" depart="275.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.69" type="cav" route="C2S-C2:SLSS" depart="275.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.60" type="cav" route="B2S-B2:RS" depart="275.83" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.71" type="cav" route="C1E-C1:LS" depart="276.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.70" type="cav" route="C0N-C0:SRSS" depart="277.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.71" type="cav" route="C0E-C0:R" depart="277.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.63" type="cav" route="B0N-B0:SRS" depart="277.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.72" type="cav" route="C0E-C0:SLRRS" depart="277.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.73" type="cav" route="C0E-C0:SR" depart="277.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.61" type="cav" route="B2S-B2:SRS" depart="278.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.78" type="cav" route="A0N-A0:SR" depart="279.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.79" type="cav" route="A2S-A2:RR" depart="279.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.66" type="cav" route="C2E-C2:SL" depart="279.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.68" type="cav" route="A1W-A1:SSS" depart="279.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.69" type="cav" route="A1W-A1:SLLS" depart="280.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.67" type="cav" route="C2E-C2:SSRSL" depart="280.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.71" type="cav" route="C0N-C0:SSS" depart="280.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.77" type="cav" route="A2W-A2:LRSS" depart="280.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.74" type="cav" route="C0E-C0:SSS" depart="280.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.75" type="cav" route="C0E-C0:SSS" depart="281.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.70" type="cav" route="A1W-A1:SLS" depart="282.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.68" type="cav" route="C2E-C2:SSS" depart="282.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.78" type="cav" route="A2W-A2:SSR" depart="282.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.71" type="cav" route="A1W-A1:SSS" depart="282.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.72" type="cav" route="A1W-A1:SRRS" depart="284.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.73" type="cav" route="A0W-A0:RSS" depart="284.43" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.64" type="cav" route="B0N-B0:SRS" depart="284.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.72" type="cav" route="C0N-C0:SSS" depart="284.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.79" type="cav" route="A0N-A0:R" depart="284.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.73" type="cav" route="C0N-C0:SSL" depart="284.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.70" type="cav" route="C2S-C2:SR" depart="284.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.79" type="cav" route="A2W-A2:SR" depart="285.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.72" type="cav" route="C1E-C1:SLLR" depart="285.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.80" type="cav" route="A0N-A0:R" depart="285.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.74" type="cav" route="C0N-C0:SRSS" depart="285.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.80" type="cav" route="A2S-A2:SSS" depart="286.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.71" type="cav" route="C2S-C2:SLLS" depart="286.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.80" type="cav" route="A2W-A2:SSR" depart="286.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.65" type="cav" route="B0N-B0:LL" depart="286.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.81" type="cav" route="A0N-A0:SSS" depart="286.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.62" type="cav" route="B2S-B2:RS" depart="287.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.75" type="cav" route="C0N-C0:L" depart="287.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.63" type="cav" route="B2S-B2:SSS" depart="287.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.76" type="cav" route="C0E-C0:SR" depart="287.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.76" type="cav" route="C0N-C0:RSS" depart="288.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.77" type="cav" route="C0N-C0:SL" depart="288.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.66" type="cav" route="B0N-B0:RS" depart="288.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.67" type="cav" route="B0N-B0:RS" depart="288.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.81" type="cav" route="A2S-A2:RSS" depart="289.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.64" type="cav" route="B2S-B2:SSS" depart="289.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.82" type="cav" route="A0N-A0:LSL" depart="289.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.72" type="cav" route="C2S-C2:LRSS" depart="289.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.69" type="cav" route="C2E-C2:SSL" depart="290.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.77" type="cav" route="C0E-C0:SR" depart="290.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.78" type="cav" route="C0N-C0:SSS" depart="290.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.68" type="cav" route="B0N-B0:LL" depart="290.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.74" type="cav" route="A0W-A0:L" depart="291.06" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.65" type="cav" route="B2S-B2:SRS" depart="292.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.73" type="cav" route="C1E-C1:LS" depart="292.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.78" type="cav" route="C0E-C0:R" depart="292.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.75" type="cav" route="A0W-A0:SSS" depart="292.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.82" type="cav" route="A2S-A2:SSS" depart="293.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.73" type="cav" route="A1W-A1:RR" depart="293.45" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.74" type="cav" route="C1E-C1:RS" depart="293.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.79" type="cav" route="C0N-C0:L" depart="294.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.83" type="cav" route="A0N-A0:SSS" depart="294.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.74" type="cav" route="A1W-A1:SSS" depart="295.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.70" type="cav" route="C2E-C2:L" depart="296.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.73" type="cav" route="C2S-C2:SSLR" depart="297.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.84" type="cav" route="A0N-A0:SR" depart="297.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.80" type="cav" route="C0N-C0:SRSS" depart="298.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.79" type="cav" route="C0E-C0:SLSS" depart="298.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.69" type="cav" route="B0N-B0:SSS" depart="300.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.83" type="cav" route="A2S-A2:SSRSS" depart="300.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.66" type="cav" route="B2S-B2:RS" depart="301.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.70" type="cav" route="B0N-B0:SSS" depart="301.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.84" type="cav" route="A2S-A2:SRSS" depart="301.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.85" type="cav" route="A0N-A0:SR" depart="302.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.80" type="cav" route="C0E-C0:SR" depart="302.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.81" type="cav" route="C0E-C0:SSS" depart="302.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.86" type="cav" route="A0N-A0:SLSS" depart="303.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.75" type="cav" route="C1E-C1:SRLS" depart="303.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.81" type="cav" route="A2W-A2:LL" depart="303.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.67" type="cav" route="B2S-B2:RS" depart="303.41" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.81" type="cav" route="C0N-C0:SSL" depart="303.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.85" type="cav" route="A2S-A2:SL" depart="303.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.82" type="cav" route="C0E-C0:SR" depart="304.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.68" type="cav" route="B2S-B2:RR" depart="304.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.69" type="cav" route="B2S-B2:SSRRSS" depart="305.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.82" type="cav" route="C0N-C0:RLSLS" depart="305.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.76" type="cav" route="C1E-C1:SSLLR" depart="306.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.83" type="cav" route="C0N-C0:SSL" depart="306.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.83" type="cav" route="C0E-C0:SSS" depart="306.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.76" type="cav" route="A0W-A0:SSRRSS" depart="307.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.82" type="cav" route="A2W-A2:R" depart="308.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.84" type="cav" route="C0E-C0:R" depart="308.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.87" type="cav" route="A0N-A0:SLSS" depart="308.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.75" type="cav" route="A1W-A1:SLRS" depart="308.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.85" type="cav" route="C0E-C0:SLLS" depart="309.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.86" type="cav" route="C0E-C0:R" depart="310.61" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.77" type="cav" route="C1E-C1:LRSS" depart="310.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.77" type="cav" route="A0W-A0:SSS" depart="310.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.83" type="cav" route="A2W-A2:R" depart="312.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.71" type="cav" route="B0N-B0:SRS" depart="313.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.88" type="cav" route="A0N-A0:LSS" depart="313.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.89" type="cav" route="A0N-A0:SSLR" depart="313.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.90" type="cav" route="A0N-A0:LSS" depart="313.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.91" type="cav" route="A0N-A0:R" depart="313.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.70" type="cav" route="B2S-B2:LS" depart="313.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.74" type="cav" route="C2S-C2:LL" depart="314.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.75" type="cav" route="C2S-C2:SSR" depart="314.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.78" type="cav" route="C1E-C1:SSS" depart="314.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.84" type="cav" route="A2W-A2:SLSLS" depart="314.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.76" type="cav" route="A1W-A1:RR" depart="315.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.77" type="cav" route="A1W-A1:SLS" depart="317.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.71" type="cav" route="C2E-C2:SL" depart="317.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.79" type="cav" route="C1E-C1:SLLS" depart="318.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.85" type="cav" route="A2W-A2:SSR" depart="318.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.71" type="cav" route="B2S-B2:SSLS" depart="319.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.86" type="cav" route="A2S-A2:SL" depart="319.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.92" type="cav" route="A0N-A0:LSS" depart="319.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.87" type="cav" route="C0E-C0:LSRRSLS" depart="320.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.72" type="cav" route="B2S-B2:LRSL" depart="320.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.80" type="cav" route="C1E-C1:SSS" depart="321.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.87" type="cav" route="A2S-A2:RSS" depart="321.72" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.93" type="cav" route="A0N-A0:SR" depart="321.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.88" type="cav" route="A2S-A2:RSS" depart="322.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.94" type="cav" route="A0N-A0:SSS" depart="322.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.86" type="cav" route="A2W-A2:R" depart="322.44" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.87" type="cav" route="A2W-A2:LSS" depart="323.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.78" type="cav" route="A0W-A0:SL" depart="323.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.84" type="cav" route="C0N-C0:SSRSRL" depart="324.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.88" type="cav" route="A2W-A2:SR" depart="326.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.81" type="cav" route="C1E-C1:LRSS" depart="327.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.85" type="cav" route="C0N-C0:SL" depart="327.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.89" type="cav" route="A2S-A2:L" depart="327.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.95" type="cav" route="A0N-A0:SSS" depart="328.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.90" type="cav" route="A2S-A2:SSRRSS" depart="328.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.78" type="cav" route="A1W-A1:SSRS" depart="329.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.82" type="cav" route="C1E-C1:SSS" depart="329.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.73" type="cav" route="B2S-B2:SRS" depart="329.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.72" type="cav" route="B0N-B0:RR" depart="329.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.76" type="cav" route="C2S-C2:LSS" depart="330.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.86" type="cav" route="C0N-C0:RSS" depart="330.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.89" type="cav" route="A2W-A2:SLSRS" depart="330.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.73" type="cav" route="B0N-B0:SSLR" depart="330.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.87" type="cav" route="C0N-C0:L" depart="331.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.91" type="cav" route="A2S-A2:SSS" depart="331.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.90" type="cav" route="A2W-A2:R" depart="332.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.88" type="cav" route="C0N-C0:RSLR" depart="332.32" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.96" type="cav" route="A0N-A0:LSS" depart="332.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.83" type="cav" route="C1E-C1:SSLLSS" depart="332.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.97" type="cav" route="A0N-A0:SLRS" depart="333.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.79" type="cav" route="A0W-A0:RSS" depart="333.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.98" type="cav" route="A0N-A0:SR" depart="334.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.74" type="cav" route="B0N-B0:SSLS" depart="334.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.91" type="cav" route="A2W-A2:R" depart="334.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.77" type="cav" route="C2S-C2:SR" depart="335.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.99" type="cav" route="A0N-A0:R" depart="335.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.89" type="cav" route="C0N-C0:SRSS" depart="335.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.92" type="cav" route="A2S-A2:L" depart="335.63" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.88" type="cav" route="C0E-C0:SSS" depart="335.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.92" type="cav" route="A2W-A2:LSS" depart="336.24" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.75" type="cav" route="B0N-B0:RS" depart="336.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.89" type="cav" route="C0E-C0:SSR" depart="336.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.93" type="cav" route="A2W-A2:R" depart="336.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.72" type="cav" route="C2E-C2:SRSS" depart="336.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.90" type="cav" route="C0N-C0:SSS" depart="337.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.80" type="cav" route="A0W-A0:SSS" depart="337.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.90" type="cav" route="C0E-C0:R" depart="337.58" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.76" type="cav" route="B0N-B0:LL" depart="338.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.78" type="cav" route="C2S-C2:SSS" depart="338.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.79" type="cav" route="C2S-C2:SSS" depart="338.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.91" type="cav" route="C0N-C0:L" depart="339.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.79" type="cav" route="A1W-A1:SSS" depart="339.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.80" type="cav" route="C2S-C2:LSS" depart="339.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.94" type="cav" route="A2W-A2:SSS" depart="339.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.81" type="cav" route="A0W-A0:RSS" depart="340.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.74" type="cav" route="B2S-B2:SLS" depart="340.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.93" type="cav" route="A2S-A2:RSS" depart="340.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.94" type="cav" route="A2S-A2:SSS" depart="340.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.73" type="cav" route="C2E-C2:L" depart="341.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.92" type="cav" route="C0N-C0:SL" depart="341.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.80" type="cav" route="A1W-A1:SRLS" depart="342.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.84" type="cav" route="C1E-C1:SRLR" depart="342.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.81" type="cav" route="A1W-A1:SSLS" depart="343.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.100" type="cav" route="A0N-A0:SSLSS" depart="343.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.91" type="cav" route="C0E-C0:R" depart="343.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.93" type="cav" route="C0N-C0:SSS" depart="344.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.92" type="cav" route="C0E-C0:LRLS" depart="344.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.74" type="cav" route="C2E-C2:SSL" depart="345.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.82" type="cav" route="A0W-A0:L" depart="345.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.82" type="cav" route="A1W-A1:SSS" depart="345.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.95" type="cav" route="A2S-A2:SSS" depart="345.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.93" type="cav" route="C0E-C0:LSS" depart="345.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.83" type="cav" route="A1W-A1:RS" depart="346.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.75" type="cav" route="C2E-C2:L" depart="346.52" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.95" type="cav" route="A2W-A2:SSS" depart="348.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.76" type="cav" route="C2E-C2:L" depart="348.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.85" type="cav" route="C1E-C1:LL" depart="349.50" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.81" type="cav" route="C2S-C2:LSS" depart="349.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.82" type="cav" route="C2S-C2:R" depart="349.93" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.77" type="cav" route="B0N-B0:LS" depart="350.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.84" type="cav" route="A1W-A1:RS" depart="351.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.83" type="cav" route="A0W-A0:SL" depart="351.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.86" type="cav" route="C1E-C1:SRRS" depart="351.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.101" type="cav" route="A0N-A0:SR" depart="351.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.84" type="cav" route="A0W-A0:SL" depart="352.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.78" type="cav" route="B0N-B0:SSS" depart="353.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.102" type="cav" route="A0N-A0:LSRSS" depart="353.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.96" type="cav" route="A2S-A2:SSRSRL" depart="354.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.97" type="cav" route="A2S-A2:SSS" depart="354.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.94" type="cav" route="C0N-C0:L" depart="354.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.103" type="cav" route="A0N-A0:LRSS" depart="354.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.96" type="cav" route="A2W-A2:R" depart="354.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.77" type="cav" route="C2E-C2:L" depart="355.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.94" type="cav" route="C0E-C0:LRLS" depart="355.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.97" type="cav" route="A2W-A2:LSS" depart="355.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.95" type="cav" route="C0E-C0:SR" depart="356.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.98" type="cav" route="A2W-A2:R" depart="356.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.95" type="cav" route="C0N-C0:SSS" depart="356.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.75" type="cav" route="B2S-B2:SSRS" depart="357.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.98" type="cav" route="A2S-A2:SRSS" depart="358.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.87" type="cav" route="C1E-C1:SLS" depart="358.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.99" type="cav" route="A2W-A2:SLSS" depart="358.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.88" type="cav" route="C1E-C1:SSS" depart="358.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.78" type="cav" route="C2E-C2:RR" depart="359.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.79" type="cav" route="B0N-B0:SSS" depart="359.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.89" type="cav" route="C1E-C1:SSS" depart="360.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.104" type="cav" route="A0N-A0:R" depart="360.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.85" type="cav" route="A0W-A0:SSS" depart="360.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.85" type="cav" route="A1W-A1:SSLLSS" depart="361.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.90" type="cav" route="C1E-C1:SSLS" depart="361.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.83" type="cav" route="C2S-C2:R" depart="361.66" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.96" type="cav" route="C0E-C0:SSS" depart="361.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.76" type="cav" route="B2S-B2:SSLS" depart="362.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.77" type="cav" route="B2S-B2:LS" depart="362.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.80" type="cav" route="B0N-B0:SSS" depart="362.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.84" type="cav" route="C2S-C2:SLSS" depart="362.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.78" type="cav" route="B2S-B2:LS" depart="363.41" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.96" type="cav" route="C0N-C0:SRSRS" depart="363.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.99" type="cav" route="A2S-A2:L" depart="363.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.81" type="cav" route="B0N-B0:SSS" depart="364.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.91" type="cav" route="C1E-C1:SSS" depart="364.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.85" type="cav" route="C2S-C2:SLRRL" depart="365.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.97" type="cav" route="C0E-C0:SSR" depart="365.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.100" type="cav" route="A2S-A2:L" depart="365.62" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.105" type="cav" route="A0N-A0:SSS" depart="365.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.86" type="cav" route="A1W-A1:SRS" depart="365.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.82" type="cav" route="B0N-B0:SSS" depart="365.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.101" type="cav" route="A2S-A2:SSS" depart="367.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.79" type="cav" route="C2E-C2:SL" depart="367.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.97" type="cav" route="C0N-C0:L" depart="367.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.92" type="cav" route="C1E-C1:SLS" depart="367.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.83" type="cav" route="B0N-B0:SSLS" depart="367.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.102" type="cav" route="A2S-A2:SL" depart="368.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.84" type="cav" route="B0N-B0:RR" depart="368.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.79" type="cav" route="B2S-B2:SSLS" depart="368.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.80" type="cav" route="B2S-B2:RLSS" depart="368.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.86" type="cav" route="A0W-A0:SRRS" depart="369.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.80" type="cav" route="C2E-C2:SSS" depart="370.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.98" type="cav" route="C0N-C0:RLSRRL" depart="370.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.98" type="cav" route="C0E-C0:SR" depart="371.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.87" type="cav" route="A0W-A0:RSR" depart="371.27" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.81" type="cav" route="B2S-B2:SSLS" depart="371.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.87" type="cav" route="A1W-A1:RR" depart="371.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.81" type="cav" route="C2E-C2:L" depart="372.07" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.82" type="cav" route="C2E-C2:SRLRL" depart="372.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.99" type="cav" route="C0N-C0:SSS" depart="372.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.85" type="cav" route="B0N-B0:SLS" depart="373.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.103" type="cav" route="A2S-A2:SSL" depart="374.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.93" type="cav" route="C1E-C1:SRLS" depart="374.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.86" type="cav" route="C2S-C2:LSL" depart="374.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.88" type="cav" route="A1W-A1:SRS" depart="374.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.100" type="cav" route="C0N-C0:SSS" depart="374.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.101" type="cav" route="C0N-C0:SL" depart="375.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.100" type="cav" route="A2W-A2:LSRSS" depart="375.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.102" type="cav" route="C0N-C0:SRSS" depart="375.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.89" type="cav" route="A1W-A1:SRS" depart="375.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.87" type="cav" route="C2S-C2:SSS" depart="376.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.104" type="cav" route="A2S-A2:SSS" depart="376.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.101" type="cav" route="A2W-A2:R" depart="376.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.105" type="cav" route="A2S-A2:RSR" depart="377.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.90" type="cav" route="A1W-A1:LS" depart="377.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.86" type="cav" route="B0N-B0:SSRS" depart="378.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.106" type="cav" route="A0N-A0:SSS" depart="378.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.99" type="cav" route="C0E-C0:R" depart="379.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.82" type="cav" route="B2S-B2:SSLS" depart="379.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.107" type="cav" route="A0N-A0:SSLLSS" depart="379.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.108" type="cav" route="A0N-A0:SSR" depart="379.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.109" type="cav" route="A0N-A0:SLSS" depart="379.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.103" type="cav" route="C0N-C0:RSS" depart="380.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.91" type="cav" route="A1W-A1:SSRS" depart="380.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.104" type="cav" route="C0N-C0:RSS" depart="380.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.94" type="cav" route="C1E-C1:SSLLSS" depart="380.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.92" type="cav" route="A1W-A1:SLS" depart="380.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.95" type="cav" route="C1E-C1:LS" depart="381.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.102" type="cav" route="A2W-A2:R" depart="381.35" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.96" type="cav" route="C1E-C1:SLS" depart="381.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.100" type="cav" route="C0E-C0:R" depart="382.16" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.87" type="cav" route="B0N-B0:LS" depart="382.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.88" type="cav" route="B0N-B0:LL" depart="382.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.106" type="cav" route="A2S-A2:RR" depart="382.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.97" type="cav" route="C1E-C1:SSRRSS" depart="382.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.83" type="cav" route="C2E-C2:SSRRSLS" depart="383.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.83" type="cav" route="B2S-B2:LS" depart="383.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.88" type="cav" route="A0W-A0:SSL" depart="383.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.101" type="cav" route="C0E-C0:SSS" depart="384.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.89" type="cav" route="B0N-B0:SSS" depart="384.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.90" type="cav" route="B0N-B0:SLLS" depart="384.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.84" type="cav" route="B2S-B2:LRRSS" depart="384.98" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.84" type="cav" route="C2E-C2:L" depart="385.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.107" type="cav" route="A2S-A2:SSS" depart="385.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.85" type="cav" route="B2S-B2:LRSRSRRRS" depart="386.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.102" type="cav" route="C0E-C0:LSL" depart="386.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.86" type="cav" route="B2S-B2:RS" depart="386.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.105" type="cav" route="C0N-C0:RSS" depart="387.10" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.88" type="cav" route="C2S-C2:SR" depart="387.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.87" type="cav" route="B2S-B2:LS" depart="387.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.103" type="cav" route="C0E-C0:SR" depart="387.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.103" type="cav" route="A2W-A2:SSR" depart="388.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.93" type="cav" route="A1W-A1:SSLS" depart="388.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.108" type="cav" route="A2S-A2:RR" depart="389.19" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.88" type="cav" route="B2S-B2:SSS" depart="389.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.104" type="cav" route="C0E-C0:LRSRS" depart="389.51" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.106" type="cav" route="C0N-C0:SL" depart="391.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.89" type="cav" route="B2S-B2:RS" depart="391.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.89" type="cav" route="C2S-C2:SSR" depart="391.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.110" type="cav" route="A0N-A0:SLSRS" depart="393.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.98" type="cav" route="C1E-C1:RLSS" depart="393.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.90" type="cav" route="B2S-B2:SRRS" depart="393.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.111" type="cav" route="A0N-A0:LSRL" depart="393.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.90" type="cav" route="C2S-C2:LL" depart="393.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.85" type="cav" route="C2E-C2:SL" depart="394.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.86" type="cav" route="C2E-C2:SSL" depart="394.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.91" type="cav" route="C2S-C2:SSLR" depart="394.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.89" type="cav" route="A0W-A0:SRSS" depart="395.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.90" type="cav" route="A0W-A0:SL" depart="395.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.104" type="cav" route="A2W-A2:SSS" depart="396.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.91" type="cav" route="B0N-B0:RS" depart="396.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.107" type="cav" route="C0N-C0:RSS" depart="396.67" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.94" type="cav" route="A1W-A1:RS" depart="397.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.112" type="cav" route="A0N-A0:SSLSR" depart="397.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.92" type="cav" route="C2S-C2:LL" depart="398.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.91" type="cav" route="A0W-A0:SSL" depart="398.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.92" type="cav" route="B0N-B0:LRSS" depart="398.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.113" type="cav" route="A0N-A0:LSS" depart="399.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.108" type="cav" route="C0N-C0:L" depart="399.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.95" type="cav" route="A1W-A1:RS" depart="399.09" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.96" type="cav" route="A1W-A1:LRSRL" depart="400.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.114" type="cav" route="A0N-A0:SR" depart="400.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.109" type="cav" route="C0N-C0:SSS" depart="401.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.105" type="cav" route="C0E-C0:SLLS" depart="401.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.87" type="cav" route="C2E-C2:L" depart="401.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.92" type="cav" route="A0W-A0:SRSS" depart="401.55" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.106" type="cav" route="C0E-C0:SSLSS" depart="401.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.115" type="cav" route="A0N-A0:SLLS" depart="401.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.93" type="cav" route="B0N-B0:RS" depart="402.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.94" type="cav" route="B0N-B0:SSRS" depart="402.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.116" type="cav" route="A0N-A0:LSRL" depart="402.48" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.95" type="cav" route="B0N-B0:LS" depart="402.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.105" type="cav" route="A2W-A2:SSS" depart="403.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.106" type="cav" route="A2W-A2:SLSS" depart="403.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.97" type="cav" route="A1W-A1:LS" depart="403.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.99" type="cav" route="C1E-C1:SRS" depart="404.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.98" type="cav" route="A1W-A1:LRSS" depart="404.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.110" type="cav" route="C0N-C0:SSRL" depart="404.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.100" type="cav" route="C1E-C1:LS" depart="404.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.96" type="cav" route="B0N-B0:SSS" depart="405.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.97" type="cav" route="B0N-B0:SLRL" depart="405.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.98" type="cav" route="B0N-B0:SSS" depart="405.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.99" type="cav" route="A1W-A1:LL" depart="405.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.88" type="cav" route="C2E-C2:L" depart="406.05" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.91" type="cav" route="B2S-B2:SSS" depart="406.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.117" type="cav" route="A0N-A0:SSS" depart="406.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.107" type="cav" route="C0E-C0:LRRLR" depart="406.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.101" type="cav" route="C1E-C1:SLS" depart="407.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.100" type="cav" route="A1W-A1:SSRS" depart="407.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.99" type="cav" route="B0N-B0:SLS" depart="408.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.93" type="cav" route="A0W-A0:L" depart="408.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.100" type="cav" route="B0N-B0:SRS" depart="408.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.92" type="cav" route="B2S-B2:SSLLSR" depart="408.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.111" type="cav" route="C0N-C0:L" depart="408.21" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.107" type="cav" route="A2W-A2:SSS" depart="408.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.93" type="cav" route="B2S-B2:RS" depart="408.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.109" type="cav" route="A2S-A2:SSRSS" depart="408.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.101" type="cav" route="B0N-B0:LRSS" depart="408.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.101" type="cav" route="A1W-A1:SSS" depart="408.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.108" type="cav" route="C0E-C0:SSR" depart="409.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.102" type="cav" route="C1E-C1:SRS" depart="409.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.108" type="cav" route="A2W-A2:R" depart="410.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.102" type="cav" route="B0N-B0:SSRL" depart="410.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.110" type="cav" route="A2S-A2:L" depart="410.20" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.118" type="cav" route="A0N-A0:R" depart="410.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.94" type="cav" route="A0W-A0:SSS" depart="411.18" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.103" type="cav" route="B0N-B0:SRS" depart="412.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.109" type="cav" route="A2W-A2:SSLSLSLLSS" depart="412.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.111" type="cav" route="A2S-A2:L" depart="412.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.112" type="cav" route="C0N-C0:SSS" depart="413.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.89" type="cav" route="C2E-C2:L" depart="413.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.94" type="cav" route="B2S-B2:SSRS" depart="414.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.110" type="cav" route="A2W-A2:SSS" depart="415.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.112" type="cav" route="A2S-A2:SSS" depart="416.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.113" type="cav" route="A2S-A2:L" depart="416.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.102" type="cav" route="A1W-A1:SSLLSS" depart="416.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.114" type="cav" route="A2S-A2:RLSS" depart="416.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.115" type="cav" route="A2S-A2:SL" depart="417.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.95" type="cav" route="A0W-A0:SSL" depart="417.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.111" type="cav" route="A2W-A2:SR" depart="418.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.112" type="cav" route="A2W-A2:SLSS" depart="418.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.116" type="cav" route="A2S-A2:SSRRLS" depart="418.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.103" type="cav" route="C1E-C1:LRL" depart="418.70" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.119" type="cav" route="A0N-A0:SR" depart="418.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.96" type="cav" route="A0W-A0:RSS" depart="418.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.117" type="cav" route="A2S-A2:SSS" depart="419.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.104" type="cav" route="C1E-C1:RS" depart="419.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.103" type="cav" route="A1W-A1:LS" depart="420.02" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.113" type="cav" route="C0N-C0:SSS" depart="420.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.90" type="cav" route="C2E-C2:L" depart="420.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.91" type="cav" route="C2E-C2:SSS" depart="420.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.113" type="cav" route="A2W-A2:R" depart="420.60" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.109" type="cav" route="C0E-C0:SSR" depart="421.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.104" type="cav" route="B0N-B0:SLS" depart="421.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.104" type="cav" route="A1W-A1:SLS" depart="421.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.97" type="cav" route="A0W-A0:L" depart="422.26" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.92" type="cav" route="C2E-C2:SRRLS" depart="422.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.110" type="cav" route="C0E-C0:SSS" depart="422.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.95" type="cav" route="B2S-B2:SRLS" depart="423.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.98" type="cav" route="A0W-A0:SSRSRL" depart="423.32" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.105" type="cav" route="A1W-A1:SLS" depart="423.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.105" type="cav" route="C1E-C1:RS" depart="424.06" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.106" type="cav" route="A1W-A1:SLS" depart="424.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.93" type="cav" route="C2S-C2:SSS" depart="424.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.93" type="cav" route="C2E-C2:RR" depart="425.28" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.105" type="cav" route="B0N-B0:LRRSS" depart="425.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.107" type="cav" route="A1W-A1:SLS" depart="425.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.99" type="cav" route="A0W-A0:SRSS" depart="425.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.94" type="cav" route="C2S-C2:R" depart="426.36" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.114" type="cav" route="C0N-C0:SRLRS" depart="427.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.114" type="cav" route="A2W-A2:LSS" depart="427.90" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.108" type="cav" route="A1W-A1:RLSS" depart="428.33" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.115" type="cav" route="A2W-A2:SSLSS" depart="428.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.120" type="cav" route="A0N-A0:LL" depart="428.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.111" type="cav" route="C0E-C0:LSS" depart="429.09" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.109" type="cav" route="A1W-A1:RLR" depart="429.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.94" type="cav" route="C2E-C2:L" depart="429.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.106" type="cav" route="C1E-C1:LRSL" depart="430.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.116" type="cav" route="A2W-A2:SSS" depart="431.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.100" type="cav" route="A0W-A0:SRLS" depart="431.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.107" type="cav" route="C1E-C1:RS" depart="431.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.95" type="cav" route="C2S-C2:R" depart="432.13" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.96" type="cav" route="C2S-C2:LSS" depart="432.33" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.108" type="cav" route="C1E-C1:RLSR" depart="432.59" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.121" type="cav" route="A0N-A0:R" depart="432.99" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.97" type="cav" route="C2S-C2:LSRL" depart="433.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.112" type="cav" route="C0E-C0:SSR" depart="433.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.115" type="cav" route="C0N-C0:SRSRS" depart="433.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.118" type="cav" route="A2S-A2:SRSS" depart="433.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.98" type="cav" route="C2S-C2:SR" depart="434.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.109" type="cav" route="C1E-C1:SSS" depart="434.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.106" type="cav" route="B0N-B0:RS" depart="434.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.117" type="cav" route="A2W-A2:SLLS" depart="434.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.116" type="cav" route="C0N-C0:SSS" depart="434.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.110" type="cav" route="A1W-A1:SRS" depart="435.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.99" type="cav" route="C2S-C2:LSL" depart="435.45" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.119" type="cav" route="A2S-A2:L" depart="435.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.107" type="cav" route="B0N-B0:SLS" depart="436.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.120" type="cav" route="A2S-A2:SSS" depart="436.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.118" type="cav" route="A2W-A2:LSS" depart="436.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.122" type="cav" route="A0N-A0:SLSLLR" depart="436.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.100" type="cav" route="C2S-C2:SLSLR" depart="437.15" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.117" type="cav" route="C0N-C0:SSRRSS" depart="437.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.101" type="cav" route="C2S-C2:SSR" depart="437.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.95" type="cav" route="C2E-C2:SL" depart="437.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.110" type="cav" route="C1E-C1:RLR" depart="438.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.113" type="cav" route="C0E-C0:LSRSS" depart="439.15" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.118" type="cav" route="C0N-C0:L" depart="439.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.101" type="cav" route="A0W-A0:SRSRS" depart="439.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.114" type="cav" route="C0E-C0:SSS" depart="439.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.102" type="cav" route="A0W-A0:L" depart="439.92" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.115" type="cav" route="C0E-C0:SR" depart="440.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.116" type="cav" route="C0E-C0:R" depart="440.95" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.119" type="cav" route="A2W-A2:LSL" depart="441.00" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.111" type="cav" route="C1E-C1:LRSS" depart="441.73" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.120" type="cav" route="A2W-A2:LSS" depart="442.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.119" type="cav" route="C0N-C0:SRSRL" depart="442.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.120" type="cav" route="C0N-C0:L" depart="442.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.112" type="cav" route="C1E-C1:SRS" depart="443.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.111" type="cav" route="A1W-A1:LS" depart="444.25" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.121" type="cav" route="A2S-A2:RR" depart="444.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.123" type="cav" route="A0N-A0:LSL" depart="444.72" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.103" type="cav" route="A0W-A0:SSRSL" depart="445.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.124" type="cav" route="A0N-A0:SSS" depart="445.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.102" type="cav" route="C2S-C2:SR" depart="446.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.96" type="cav" route="C2E-C2:SSS" depart="446.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.125" type="cav" route="A0N-A0:SR" depart="446.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.103" type="cav" route="C2S-C2:R" depart="448.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.112" type="cav" route="A1W-A1:LRL" depart="448.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.104" type="cav" route="A0W-A0:SL" depart="448.71" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.104" type="cav" route="C2S-C2:SR" depart="448.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.113" type="cav" route="C1E-C1:LS" depart="449.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.117" type="cav" route="C0E-C0:R" depart="449.48" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.97" type="cav" route="C2E-C2:SL" depart="449.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.105" type="cav" route="A0W-A0:SSS" depart="450.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.114" type="cav" route="C1E-C1:SSLR" depart="451.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.106" type="cav" route="A0W-A0:L" depart="451.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.96" type="cav" route="B2S-B2:SRLLSS" depart="453.11" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.121" type="cav" route="C0N-C0:SRSS" depart="453.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.105" type="cav" route="C2S-C2:R" depart="453.55" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.98" type="cav" route="C2E-C2:SSL" depart="453.57" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.97" type="cav" route="B2S-B2:SRRS" depart="453.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.98" type="cav" route="B2S-B2:SSS" depart="454.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.113" type="cav" route="A1W-A1:SSLS" depart="454.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.115" type="cav" route="C1E-C1:LS" depart="455.22" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.108" type="cav" route="B0N-B0:SRS" depart="455.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.99" type="cav" route="B2S-B2:SSS" depart="455.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.116" type="cav" route="C1E-C1:LS" depart="455.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.121" type="cav" route="A2W-A2:LSS" depart="456.31" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.122" type="cav" route="C0N-C0:SSRSS" depart="457.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.114" type="cav" route="A1W-A1:LRSL" depart="457.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.118" type="cav" route="C0E-C0:SSS" depart="457.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.123" type="cav" route="C0N-C0:SSS" depart="457.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.124" type="cav" route="C0N-C0:SRRS" depart="457.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.106" type="cav" route="C2S-C2:SSS" depart="458.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.99" type="cav" route="C2E-C2:SL" depart="458.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.119" type="cav" route="C0E-C0:SSS" depart="458.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.122" type="cav" route="A2W-A2:LL" depart="459.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.100" type="cav" route="C2E-C2:SSS" depart="459.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.107" type="cav" route="A0W-A0:L" depart="459.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.125" type="cav" route="C0N-C0:RLRLS" depart="459.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.109" type="cav" route="B0N-B0:SSRL" depart="459.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.107" type="cav" route="C2S-C2:SR" depart="460.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.122" type="cav" route="A2S-A2:SSS" depart="460.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.110" type="cav" route="B0N-B0:SSLLR" depart="460.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.117" type="cav" route="C1E-C1:LS" depart="460.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.101" type="cav" route="C2E-C2:RSR" depart="460.87" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.126" type="cav" route="A0N-A0:LSS" depart="462.10" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.118" type="cav" route="C1E-C1:SRS" depart="462.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.119" type="cav" route="C1E-C1:LS" depart="462.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.102" type="cav" route="C2E-C2:RSS" depart="463.00" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.111" type="cav" route="B0N-B0:LS" depart="463.42" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.126" type="cav" route="C0N-C0:L" depart="463.74" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.100" type="cav" route="B2S-B2:RS" depart="464.24" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.112" type="cav" route="B0N-B0:RS" depart="464.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.127" type="cav" route="A0N-A0:SSS" depart="464.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.120" type="cav" route="C1E-C1:LS" depart="465.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.103" type="cav" route="C2E-C2:SSS" depart="465.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.121" type="cav" route="C1E-C1:RS" depart="465.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.122" type="cav" route="C1E-C1:SSS" depart="465.66" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.115" type="cav" route="A1W-A1:RS" depart="465.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.120" type="cav" route="C0E-C0:SLRS" depart="466.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.104" type="cav" route="C2E-C2:RSR" depart="466.89" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.108" type="cav" route="C2S-C2:SSR" depart="466.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.105" type="cav" route="C2E-C2:SSS" depart="467.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.128" type="cav" route="A0N-A0:R" depart="467.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.121" type="cav" route="C0E-C0:SR" depart="467.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.106" type="cav" route="C2E-C2:SL" depart="467.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.107" type="cav" route="C2E-C2:L" depart="467.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.108" type="cav" route="C2E-C2:SRSS" depart="468.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.123" type="cav" route="C1E-C1:SLS" depart="468.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.109" type="cav" route="C2S-C2:SR" depart="468.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.113" type="cav" route="B0N-B0:SSS" depart="469.21" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.123" type="cav" route="A2W-A2:LSL" depart="469.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.124" type="cav" route="A2W-A2:SR" depart="469.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.114" type="cav" route="B0N-B0:SSS" depart="469.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.122" type="cav" route="C0E-C0:LSS" depart="470.37" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.110" type="cav" route="C2S-C2:R" depart="470.69" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.125" type="cav" route="A2W-A2:R" depart="470.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.116" type="cav" route="A1W-A1:LRRSS" depart="470.94" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.117" type="cav" route="A1W-A1:RS" depart="471.02" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.124" type="cav" route="C1E-C1:SSS" depart="471.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.123" type="cav" route="C0E-C0:SSLSS" depart="471.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.123" type="cav" route="A2S-A2:L" depart="471.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.125" type="cav" route="C1E-C1:SRRS" depart="471.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.111" type="cav" route="C2S-C2:R" depart="473.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.108" type="cav" route="A0W-A0:SSS" depart="473.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.124" type="cav" route="C0E-C0:LRRS" depart="473.77" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.125" type="cav" route="C0E-C0:R" depart="474.08" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.115" type="cav" route="B0N-B0:SSS" depart="475.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.116" type="cav" route="B0N-B0:RS" depart="475.26" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.126" type="cav" route="C1E-C1:SLS" depart="475.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.101" type="cav" route="B2S-B2:SRS" depart="475.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.127" type="cav" route="C1E-C1:SRLR" depart="475.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.127" type="cav" route="C0N-C0:SL" depart="475.78" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.128" type="cav" route="C0N-C0:SRSS" depart="475.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.126" type="cav" route="C0E-C0:SLSS" depart="475.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.124" type="cav" route="A2S-A2:RLLS" depart="476.51" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.112" type="cav" route="C2S-C2:SSS" depart="476.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.109" type="cav" route="C2E-C2:L" depart="477.75" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.110" type="cav" route="C2E-C2:SRLRS" depart="477.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.118" type="cav" route="A1W-A1:LRL" depart="478.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.102" type="cav" route="B2S-B2:SRS" depart="478.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.119" type="cav" route="A1W-A1:SSRS" depart="479.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.103" type="cav" route="B2S-B2:RS" depart="479.77" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.128" type="cav" route="C1E-C1:SRS" depart="479.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.117" type="cav" route="B0N-B0:SSS" depart="479.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.126" type="cav" route="A2W-A2:SLSS" depart="479.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.129" type="cav" route="A0N-A0:R" depart="480.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.127" type="cav" route="C0E-C0:SLLS" depart="480.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.113" type="cav" route="C2S-C2:SR" depart="480.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.120" type="cav" route="A1W-A1:SSS" depart="480.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.118" type="cav" route="B0N-B0:SSS" depart="480.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.125" type="cav" route="A2S-A2:SL" depart="480.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.114" type="cav" route="C2S-C2:LSS" depart="481.08" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.111" type="cav" route="C2E-C2:RR" depart="481.30" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.121" type="cav" route="A1W-A1:SSS" depart="482.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.122" type="cav" route="A1W-A1:SRLR" depart="482.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.128" type="cav" route="C0E-C0:SSS" depart="482.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.129" type="cav" route="C0N-C0:SSRSS" depart="482.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.112" type="cav" route="C2E-C2:RLSS" depart="482.73" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.129" type="cav" route="C1E-C1:SSRS" depart="483.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.126" type="cav" route="A2S-A2:SL" depart="483.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.130" type="cav" route="C0N-C0:SSL" depart="484.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.130" type="cav" route="C1E-C1:LS" depart="484.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.131" type="cav" route="C0N-C0:SSS" depart="484.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.119" type="cav" route="B0N-B0:RS" depart="484.92" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.132" type="cav" route="C0N-C0:SSL" depart="484.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.131" type="cav" route="C1E-C1:RS" depart="485.42" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.113" type="cav" route="C2E-C2:SSS" depart="485.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.127" type="cav" route="A2S-A2:SSS" depart="486.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.114" type="cav" route="C2E-C2:SRSS" depart="487.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.109" type="cav" route="A0W-A0:SRLS" depart="487.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.110" type="cav" route="A0W-A0:L" depart="487.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.127" type="cav" route="A2W-A2:SSLLRS" depart="487.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.130" type="cav" route="A0N-A0:SR" depart="488.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.128" type="cav" route="A2S-A2:RSR" depart="488.97" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.129" type="cav" route="C0E-C0:SSS" depart="489.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.115" type="cav" route="C2E-C2:L" depart="490.38" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.128" type="cav" route="A2W-A2:R" depart="490.39" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.111" type="cav" route="A0W-A0:RSR" depart="490.53" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.116" type="cav" route="C2E-C2:L" depart="490.54" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.112" type="cav" route="A0W-A0:RR" depart="490.56" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.123" type="cav" route="A1W-A1:RS" depart="490.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.120" type="cav" route="B0N-B0:SSS" depart="490.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.131" type="cav" route="A0N-A0:SSS" depart="490.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.130" type="cav" route="C0E-C0:SLSRS" depart="490.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.104" type="cav" route="B2S-B2:SRRS" depart="491.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.124" type="cav" route="A1W-A1:SSS" depart="491.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.105" type="cav" route="B2S-B2:SSS" depart="491.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.133" type="cav" route="C0N-C0:SSS" depart="491.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.129" type="cav" route="A2S-A2:RLSS" depart="491.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.115" type="cav" route="C2S-C2:SR" depart="492.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.125" type="cav" route="A1W-A1:SSS" depart="492.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.116" type="cav" route="C2S-C2:LSS" depart="492.89" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.126" type="cav" route="A1W-A1:RS" depart="493.40" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.113" type="cav" route="A0W-A0:SSL" depart="493.69" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.127" type="cav" route="A1W-A1:SLS" depart="493.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.121" type="cav" route="B0N-B0:LS" depart="493.95" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.130" type="cav" route="A2S-A2:L" depart="494.32" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.114" type="cav" route="A0W-A0:SRRS" depart="494.62" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.128" type="cav" route="A1W-A1:SSRS" depart="495.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.106" type="cav" route="B2S-B2:RS" depart="495.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.131" type="cav" route="A2S-A2:RLLS" depart="495.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.134" type="cav" route="C0N-C0:SL" depart="496.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.131" type="cav" route="C0E-C0:LSL" depart="496.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.117" type="cav" route="C2S-C2:SSS" depart="497.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.132" type="cav" route="C0E-C0:LSRL" depart="498.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.129" type="cav" route="A2W-A2:SSS" depart="498.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.132" type="cav" route="A2S-A2:SSRSS" depart="498.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.133" type="cav" route="C0E-C0:LSS" depart="499.49" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.135" type="cav" route="C0N-C0:SSS" depart="499.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.117" type="cav" route="C2E-C2:SRLRRSS" depart="501.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.130" type="cav" route="A2W-A2:SSS" depart="501.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.118" type="cav" route="C2E-C2:SSL" depart="501.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.136" type="cav" route="C0N-C0:L" depart="501.93" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.131" type="cav" route="A2W-A2:R" depart="502.25" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.118" type="cav" route="C2S-C2:SR" depart="502.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.132" type="cav" route="A2W-A2:SLSRS" depart="502.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.115" type="cav" route="A0W-A0:SRSLR" depart="502.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.133" type="cav" route="A2W-A2:R" depart="503.20" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.137" type="cav" route="C0N-C0:SSS" depart="503.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.116" type="cav" route="A0W-A0:L" depart="503.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.117" type="cav" route="A0W-A0:SSL" depart="503.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.107" type="cav" route="B2S-B2:RLLSS" depart="503.98" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.134" type="cav" route="A2W-A2:SLSS" depart="504.63" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.119" type="cav" route="C2S-C2:SSS" depart="507.06" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.122" type="cav" route="B0N-B0:SSS" depart="507.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.133" type="cav" route="A2S-A2:L" depart="507.17" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.129" type="cav" route="A1W-A1:SSRS" depart="507.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.119" type="cav" route="C2E-C2:SSS" depart="507.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.134" type="cav" route="C0E-C0:SSS" depart="507.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.120" type="cav" route="C2S-C2:R" depart="507.75" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.123" type="cav" route="B0N-B0:LL" depart="508.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.130" type="cav" route="A1W-A1:SSS" depart="508.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.135" type="cav" route="A2W-A2:SR" depart="508.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.118" type="cav" route="A0W-A0:SSL" depart="509.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.132" type="cav" route="C1E-C1:LL" depart="510.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.138" type="cav" route="C0N-C0:L" depart="511.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.124" type="cav" route="B0N-B0:SSS" depart="511.46" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.139" type="cav" route="C0N-C0:L" depart="511.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.136" type="cav" route="A2W-A2:R" depart="511.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.119" type="cav" route="A0W-A0:SRSS" depart="511.82" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.135" type="cav" route="C0E-C0:SLSLR" depart="511.97" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.125" type="cav" route="B0N-B0:LS" depart="512.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.131" type="cav" route="A1W-A1:RS" depart="513.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.137" type="cav" route="A2W-A2:LL" depart="514.65" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.121" type="cav" route="C2S-C2:SR" depart="514.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.120" type="cav" route="A0W-A0:SRSLS" depart="515.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.108" type="cav" route="B2S-B2:SSS" depart="515.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.120" type="cav" route="C2E-C2:L" depart="516.01" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.126" type="cav" route="B0N-B0:SRS" depart="516.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.136" type="cav" route="C0E-C0:SR" depart="516.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.127" type="cav" route="B0N-B0:SRRS" depart="516.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.137" type="cav" route="C0E-C0:LSL" depart="516.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.138" type="cav" route="C0E-C0:SSLSS" depart="516.52" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.132" type="cav" route="A1W-A1:SSLLSS" depart="516.79" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.121" type="cav" route="A0W-A0:RSLR" depart="516.80" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.122" type="cav" route="A0W-A0:L" depart="516.99" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.128" type="cav" route="B0N-B0:SRS" depart="517.77" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.129" type="cav" route="B0N-B0:SSLR" depart="517.86" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.122" type="cav" route="C2S-C2:SSS" depart="518.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.123" type="cav" route="A0W-A0:SRSS" depart="518.16" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.130" type="cav" route="B0N-B0:SSS" depart="518.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.133" type="cav" route="C1E-C1:SLS" depart="519.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.134" type="cav" route="A2S-A2:SL" depart="519.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.132" type="cav" route="A0N-A0:SSS" depart="519.30" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.135" type="cav" route="A2S-A2:SSS" depart="519.35" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.136" type="cav" route="A2S-A2:SRSS" depart="519.53" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.131" type="cav" route="B0N-B0:SLS" depart="519.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.134" type="cav" route="C1E-C1:SSS" depart="520.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.133" type="cav" route="A1W-A1:SSS" depart="520.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.140" type="cav" route="C0N-C0:SSS" depart="520.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.123" type="cav" route="C2S-C2:SR" depart="520.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.124" type="cav" route="A0W-A0:SSRSRSS" depart="521.19" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.121" type="cav" route="C2E-C2:RSS" depart="522.07" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.125" type="cav" route="A0W-A0:SSRRSS" depart="522.20" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.132" type="cav" route="B0N-B0:LL" depart="522.28" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.135" type="cav" route="C1E-C1:SRS" depart="522.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.124" type="cav" route="C2S-C2:SR" depart="524.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.109" type="cav" route="B2S-B2:SSS" depart="524.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.110" type="cav" route="B2S-B2:SSS" depart="524.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.138" type="cav" route="A2W-A2:LSRSS" depart="524.55" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.139" type="cav" route="C0E-C0:R" depart="524.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.133" type="cav" route="A0N-A0:R" depart="524.78" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.122" type="cav" route="C2E-C2:SRSS" depart="525.54" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.125" type="cav" route="C2S-C2:SSS" depart="525.88" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.141" type="cav" route="C0N-C0:SRRS" depart="526.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.123" type="cav" route="C2E-C2:SSS" depart="526.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.136" type="cav" route="C1E-C1:SSLS" depart="526.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.126" type="cav" route="C2S-C2:SR" depart="526.81" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.111" type="cav" route="B2S-B2:LS" depart="526.86" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.137" type="cav" route="A2S-A2:SRLS" depart="527.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.126" type="cav" route="A0W-A0:SSS" depart="527.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.140" type="cav" route="C0E-C0:SSS" depart="527.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.133" type="cav" route="B0N-B0:LRRSS" depart="527.88" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.134" type="cav" route="A0N-A0:SR" depart="529.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.135" type="cav" route="A0N-A0:SSS" depart="529.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.139" type="cav" route="A2W-A2:SR" depart="530.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.142" type="cav" route="C0N-C0:L" depart="531.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.141" type="cav" route="C0E-C0:SLSLR" depart="531.38" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.143" type="cav" route="C0N-C0:SSS" depart="532.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.140" type="cav" route="A2W-A2:SSS" depart="532.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.134" type="cav" route="A1W-A1:LL" depart="532.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.144" type="cav" route="C0N-C0:SSRL" depart="532.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.136" type="cav" route="A0N-A0:R" depart="532.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.145" type="cav" route="C0N-C0:SRSS" depart="532.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.112" type="cav" route="B2S-B2:SSS" depart="532.92" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.113" type="cav" route="B2S-B2:LL" depart="533.16" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.146" type="cav" route="C0N-C0:SSS" depart="533.29" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.127" type="cav" route="A0W-A0:SSS" depart="533.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.135" type="cav" route="A1W-A1:SLS" depart="534.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.137" type="cav" route="C1E-C1:SSS" depart="534.84" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.114" type="cav" route="B2S-B2:SRS" depart="535.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.128" type="cav" route="A0W-A0:RSLSS" depart="536.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.138" type="cav" route="C1E-C1:SSS" depart="536.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.129" type="cav" route="A0W-A0:SSS" depart="537.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.115" type="cav" route="B2S-B2:SSS" depart="537.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.147" type="cav" route="C0N-C0:SSS" depart="538.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.142" type="cav" route="C0E-C0:SSR" depart="538.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.136" type="cav" route="A1W-A1:RS" depart="538.62" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.130" type="cav" route="A0W-A0:SSS" depart="538.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.138" type="cav" route="A2S-A2:SRSS" depart="539.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.127" type="cav" route="C2S-C2:SLSS" depart="540.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.128" type="cav" route="C2S-C2:SSLLSRS" depart="540.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.141" type="cav" route="A2W-A2:SSS" depart="541.01" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.142" type="cav" route="A2W-A2:SSS" depart="541.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.131" type="cav" route="A0W-A0:SL" depart="541.50" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.129" type="cav" route="C2S-C2:SSS" depart="541.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.137" type="cav" route="A1W-A1:SRS" depart="542.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.137" type="cav" route="A0N-A0:SSS" depart="544.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.134" type="cav" route="B0N-B0:RLSS" depart="544.47" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.143" type="cav" route="A2W-A2:R" depart="544.88" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.139" type="cav" route="A2S-A2:L" depart="544.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.139" type="cav" route="C1E-C1:SRS" depart="545.31" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.144" type="cav" route="A2W-A2:LRSS" depart="545.39" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.132" type="cav" route="A0W-A0:RLSRRSS" depart="545.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.140" type="cav" route="A2S-A2:SSS" depart="546.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.130" type="cav" route="C2S-C2:SLSRS" depart="546.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.148" type="cav" route="C0N-C0:SSS" depart="546.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.133" type="cav" route="A0W-A0:SSRSRSS" depart="546.93" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.141" type="cav" route="A2S-A2:SSS" depart="547.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.143" type="cav" route="C0E-C0:R" depart="547.52" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.145" type="cav" route="A2W-A2:SR" depart="547.74" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.140" type="cav" route="C1E-C1:SLS" depart="548.17" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.131" type="cav" route="C2S-C2:SSS" depart="548.23" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.116" type="cav" route="B2S-B2:SSS" depart="549.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.138" type="cav" route="A1W-A1:SSS" depart="549.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.146" type="cav" route="A2W-A2:SSS" depart="549.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.132" type="cav" route="C2S-C2:LL" depart="549.85" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.149" type="cav" route="C0N-C0:SSL" depart="550.13" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.141" type="cav" route="C1E-C1:SSLR" depart="550.25" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.144" type="cav" route="C0E-C0:R" depart="550.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.150" type="cav" route="C0N-C0:L" depart="550.47" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.145" type="cav" route="C0E-C0:LSRSS" depart="551.35" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.151" type="cav" route="C0N-C0:L" depart="551.79" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.146" type="cav" route="C0E-C0:SSS" depart="551.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.117" type="cav" route="B2S-B2:RS" depart="552.31" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.147" type="cav" route="A2W-A2:LSS" depart="552.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.142" type="cav" route="A2S-A2:L" depart="553.58" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.148" type="cav" route="A2W-A2:SLSS" depart="553.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.118" type="cav" route="B2S-B2:SRS" depart="554.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.139" type="cav" route="A1W-A1:RS" depart="554.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.133" type="cav" route="C2S-C2:R" depart="554.64" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.119" type="cav" route="B2S-B2:SSS" depart="554.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.134" type="cav" route="C2S-C2:SSLLSRS" depart="555.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.134" type="cav" route="A0W-A0:L" depart="555.14" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.120" type="cav" route="B2S-B2:LRRSRS" depart="555.23" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.135" type="cav" route="C2S-C2:SSS" depart="555.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.135" type="cav" route="B0N-B0:SLS" depart="555.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.135" type="cav" route="A0W-A0:L" depart="555.96" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.136" type="cav" route="A0W-A0:SRSS" depart="555.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.137" type="cav" route="A0W-A0:SSS" depart="556.04" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.136" type="cav" route="B0N-B0:LS" depart="556.18" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.121" type="cav" route="B2S-B2:LS" depart="556.30" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.138" type="cav" route="A0N-A0:LL" depart="556.43" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.149" type="cav" route="A2W-A2:R" depart="556.54" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.142" type="cav" route="C1E-C1:RLR" depart="556.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.138" type="cav" route="A0W-A0:SSL" depart="557.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.150" type="cav" route="A2W-A2:LSRL" depart="557.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.122" type="cav" route="B2S-B2:SLS" depart="557.99" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.123" type="cav" route="B2S-B2:RS" depart="558.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.151" type="cav" route="A2W-A2:R" depart="558.71" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.137" type="cav" route="B0N-B0:RR" depart="559.21" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.152" type="cav" route="C0N-C0:SSL" depart="559.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.147" type="cav" route="C0E-C0:SLLS" depart="559.49" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.124" type="cav" route="C2E-C2:L" depart="559.66" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.148" type="cav" route="C0E-C0:LL" depart="560.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.153" type="cav" route="C0N-C0:SL" depart="561.28" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.138" type="cav" route="B0N-B0:RS" depart="561.49" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.139" type="cav" route="B0N-B0:SSS" depart="561.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.143" type="cav" route="C1E-C1:SSRS" depart="562.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.154" type="cav" route="C0N-C0:SSS" depart="562.75" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.140" type="cav" route="A1W-A1:SSS" depart="562.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.136" type="cav" route="C2S-C2:SR" depart="563.03" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.152" type="cav" route="A2W-A2:SR" depart="564.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.125" type="cav" route="C2E-C2:SSS" depart="564.44" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.144" type="cav" route="C1E-C1:SSS" depart="564.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.155" type="cav" route="C0N-C0:L" depart="564.87" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.156" type="cav" route="C0N-C0:SRSS" depart="564.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.153" type="cav" route="A2W-A2:SSS" depart="565.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.137" type="cav" route="C2S-C2:SSS" depart="565.26" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.138" type="cav" route="C2S-C2:SSS" depart="565.94" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.149" type="cav" route="C0E-C0:SR" depart="566.09" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.154" type="cav" route="A2W-A2:SR" depart="566.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.139" type="cav" route="A0N-A0:R" depart="566.76" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.150" type="cav" route="C0E-C0:R" depart="566.91" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.140" type="cav" route="B0N-B0:SSS" depart="568.58" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.157" type="cav" route="C0N-C0:SRRS" depart="569.00" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.141" type="cav" route="B0N-B0:SRS" depart="569.07" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.139" type="cav" route="C2S-C2:SSLSLSLR" depart="569.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.139" type="cav" route="A0W-A0:SRSS" depart="569.73" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.155" type="cav" route="A2W-A2:LRSS" depart="569.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.158" type="cav" route="C0N-C0:SRSS" depart="569.91" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.142" type="cav" route="B0N-B0:RS" depart="570.38" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.159" type="cav" route="C0N-C0:SL" depart="570.43" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.156" type="cav" route="A2W-A2:R" depart="570.50" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.126" type="cav" route="C2E-C2:SSS" depart="570.96" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.157" type="cav" route="A2W-A2:LSRSS" depart="571.71" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.160" type="cav" route="C0N-C0:RSS" depart="572.34" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.124" type="cav" route="B2S-B2:LL" depart="572.67" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.140" type="cav" route="A0N-A0:LSL" depart="572.80" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.158" type="cav" route="A2W-A2:SLSLLR" depart="572.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.141" type="cav" route="A1W-A1:RLLSLR" depart="573.14" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.151" type="cav" route="C0E-C0:LL" depart="573.27" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.161" type="cav" route="C0N-C0:SRSS" depart="573.48" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.159" type="cav" route="A2W-A2:LRLS" depart="573.56" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.127" type="cav" route="C2E-C2:SSS" depart="573.67" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.152" type="cav" route="C0E-C0:R" depart="573.70" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.160" type="cav" route="A2W-A2:R" depart="574.01" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.143" type="cav" route="A2S-A2:SSRSRSRL" depart="574.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.143" type="cav" route="B0N-B0:SLS" depart="574.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.128" type="cav" route="C2E-C2:SRSS" depart="575.41" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.141" type="cav" route="A0N-A0:LL" depart="575.44" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.129" type="cav" route="C2E-C2:L" depart="576.53" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.140" type="cav" route="A0W-A0:SSS" depart="577.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.145" type="cav" route="C1E-C1:SRS" depart="577.76" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.140" type="cav" route="C2S-C2:R" depart="578.46" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.130" type="cav" route="C2E-C2:SRSS" depart="578.68" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.131" type="cav" route="C2E-C2:SSS" depart="579.89" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.142" type="cav" route="A0N-A0:SSLSLSS" depart="579.98" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.143" type="cav" route="A0N-A0:R" depart="580.23" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.144" type="cav" route="A0N-A0:SSLSS" depart="580.24" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.141" type="cav" route="A0W-A0:L" depart="581.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.142" type="cav" route="A1W-A1:SLS" depart="581.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.162" type="cav" route="C0N-C0:SRLRS" depart="581.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.145" type="cav" route="A0N-A0:R" depart="581.86" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.153" type="cav" route="C0E-C0:SR" depart="582.12" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.142" type="cav" route="A0W-A0:SSS" depart="582.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.143" type="cav" route="A1W-A1:SSRS" depart="582.33" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.144" type="cav" route="A2S-A2:SRSRS" depart="582.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.144" type="cav" route="A1W-A1:SRS" depart="582.59" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.146" type="cav" route="C1E-C1:SRS" depart="582.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.145" type="cav" route="A2S-A2:L" depart="583.03" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.163" type="cav" route="C0N-C0:SL" depart="583.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.144" type="cav" route="B0N-B0:SSS" depart="584.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.141" type="cav" route="C2S-C2:SSS" depart="584.47" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.146" type="cav" route="A0N-A0:R" depart="584.85" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.145" type="cav" route="B0N-B0:SSS" depart="584.90" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.154" type="cav" route="C0E-C0:SR" depart="585.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.146" type="cav" route="A2S-A2:SSS" depart="585.51" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.132" type="cav" route="C2E-C2:SL" depart="585.70" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.125" type="cav" route="B2S-B2:SSLLSS" depart="585.85" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.164" type="cav" route="C0N-C0:SSS" depart="586.08" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.147" type="cav" route="A0N-A0:SR" depart="586.45" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.147" type="cav" route="A2S-A2:SRRLLR" depart="586.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.145" type="cav" route="A1W-A1:LL" depart="586.69" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.147" type="cav" route="C1E-C1:LS" depart="587.11" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.133" type="cav" route="C2E-C2:SSL" depart="587.27" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.146" type="cav" route="B0N-B0:SSS" depart="588.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.143" type="cav" route="A0W-A0:SSS" depart="588.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.144" type="cav" route="A0W-A0:SSS" depart="588.36" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.145" type="cav" route="A0W-A0:SRSS" depart="588.40" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.161" type="cav" route="A2W-A2:LSL" depart="588.59" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.162" type="cav" route="A2W-A2:SSLSS" depart="588.64" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.148" type="cav" route="C1E-C1:SSLS" depart="588.83" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2S-A2.148" type="cav" route="A2S-A2:L" depart="589.13" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.165" type="cav" route="C0N-C0:SSS" depart="589.65" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.147" type="cav" route="B0N-B0:SSS" depart="589.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.148" type="cav" route="B0N-B0:SLRRSL" depart="590.22" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.146" type="cav" route="A0W-A0:SL" depart="590.39" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.148" type="cav" route="A0N-A0:LSS" depart="590.60" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.126" type="cav" route="B2S-B2:SSLR" depart="590.72" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.149" type="cav" route="A0N-A0:SSS" depart="590.87" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.127" type="cav" route="B2S-B2:LS" depart="591.19" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.163" type="cav" route="A2W-A2:LRSS" depart="591.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.149" type="cav" route="B0N-B0:SSS" depart="592.10" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.142" type="cav" route="C2S-C2:SLSRRL" depart="592.34" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B2S-B2.128" type="cav" route="B2S-B2:SRS" depart="592.60" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A1W-A1.146" type="cav" route="A1W-A1:LL" depart="592.81" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0N-C0.166" type="cav" route="C0N-C0:RSS" depart="593.63" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.150" type="cav" route="A0N-A0:LSS" depart="593.82" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.143" type="cav" route="C2S-C2:SSS" depart="594.61" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.151" type="cav" route="A0N-A0:R" depart="594.68" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.149" type="cav" route="C1E-C1:SLS" depart="594.95" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.147" type="cav" route="A0W-A0:L" depart="594.97" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.164" type="cav" route="A2W-A2:LSS" depart="595.34" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C0E-C0.155" type="cav" route="C0E-C0:SSR" depart="595.37" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.165" type="cav" route="A2W-A2:LSS" depart="595.40" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.144" type="cav" route="C2S-C2:SSLSLSS" depart="595.42" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.134" type="cav" route="C2E-C2:SSL" depart="596.02" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="B0N-B0.150" type="cav" route="B0N-B0:RS" depart="596.84" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="C1E-C1.150" type="cav" route="C1E-C1:SSS" depart="597.14" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2S-C2.145" type="cav" route="C2S-C2:SSS" depart="597.56" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.166" type="cav" route="A2W-A2:LSRL" depart="597.78" departLane="2" departPos="base" departSpeed="max" />
  <vehicle id="A0N-A0.152" type="cav" route="A0N-A0:SR" depart="598.80" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="A0W-A0.148" type="cav" route="A0W-A0:RSS" depart="598.94" departLane="0" departPos="base" departSpeed="max" />
  <vehicle id="A2W-A2.167" type="cav" route="A2W-A2:SR" depart="599.05" departLane="1" departPos="base" departSpeed="max" />
  <vehicle id="C2E-C2.135" type="cav" route="C2E-C2:L" depart="599.49" departLane="2" departPos="base" departSpeed="max" />
</routes>