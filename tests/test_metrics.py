"""Per-vehicle rows and episode metrics from SUMO outputs, checked by hand."""

from __future__ import annotations

import math
import textwrap

import pytest

from hgrl import metrics

ROUTES = """\
<routes>
  <vehicle id="N-S.0" type="cav" route="N-S" depart="5.00"/>
  <vehicle id="N-S.1" type="hdv" route="N-S" depart="20.00"/>
  <vehicle id="E-L.0" type="cav" route="E-L" depart="30.00"/>
  <vehicle id="W-S.0" type="hdv" route="W-S" depart="40.00"/>
  <vehicle id="S-L.0" type="cav" route="S-L" depart="95.00"/>
</routes>
"""

# N-S.0 departs before the warm-up (10 s): not measured. W-S.0 is still driving at the end
# (arrival -1), S-L.0 was never inserted.
TRIPINFO = """\
<tripinfos>
  <tripinfo id="N-S.0" depart="5.50" departDelay="0.50" arrival="30.50" duration="25.00"
            routeLength="224.90" waitingTime="0.00" timeLoss="1.00">
    <emissions fuel_abs="20.00"/>
  </tripinfo>
  <tripinfo id="N-S.1" depart="21.00" departDelay="1.00" arrival="61.00" duration="40.00"
            routeLength="224.90" waitingTime="12.00" timeLoss="15.00">
    <emissions fuel_abs="30.00"/>
  </tripinfo>
  <tripinfo id="E-L.0" depart="32.00" departDelay="2.00" arrival="92.00" duration="60.00"
            routeLength="230.00" waitingTime="30.00" timeLoss="35.00">
    <emissions fuel_abs="45.00"/>
  </tripinfo>
  <tripinfo id="W-S.0" depart="43.00" departDelay="3.00" arrival="-1" duration="57.00"
            routeLength="150.00" waitingTime="20.00" timeLoss="40.00">
    <emissions fuel_abs="25.00"/>
  </tripinfo>
</tripinfos>
"""


@pytest.fixture
def vehicles(tmp_path):
    (tmp_path / "r.rou.xml").write_text(ROUTES)
    (tmp_path / "tripinfo.xml").write_text(TRIPINFO)
    return metrics.vehicle_table(tmp_path / "r.rou.xml", tmp_path / "tripinfo.xml", end_s=100.0)


def test_vehicle_table(vehicles, dataframe_regression):
    assert len(vehicles) == 5  # nobody dropped
    never = vehicles.set_index("vehicle").loc["S-L.0"]
    assert not never.inserted and not never.arrived and never.depart_delay_s == 5.0
    assert math.isnan(never.duration_s)
    dataframe_regression.check(vehicles)


def test_episode_metrics_by_hand(vehicles):
    m = metrics.episode_metrics(vehicles, warmup_s=10.0, horizon_s=100.0)
    # measured: N-S.1, E-L.0, W-S.0 (inserted) and S-L.0 (not inserted)
    assert m["n_vehicles"] == 4
    assert m["n_cav"] == 2
    assert m["n_arrived"] == 2
    assert m["n_unfinished"] == 2  # W-S.0 still driving, S-L.0 never inserted
    assert m["n_not_inserted"] == 1
    assert m["travel_time_s"] == pytest.approx((40 + 60 + 57) / 3)
    assert m["waiting_time_s"] == pytest.approx((12 + 30 + 20) / 3)
    assert m["fuel_ml"] == pytest.approx((30 + 45 + 25) / 3)
    assert m["time_loss_s"] == pytest.approx((15 + 35 + 40) / 3)
    assert m["depart_delay_s"] == pytest.approx((1 + 2 + 3 + 5) / 4)
    assert m["travel_time_incl_delay_s"] == pytest.approx((41 + 62 + 60 + 5) / 4)


def test_collisions_are_counted_once_per_pair(tmp_path):
    path = tmp_path / "collisions.xml"
    path.write_text(
        textwrap.dedent("""\
        <collisions>
          <collision time="10.0" collider="a" victim="b"/>
          <collision time="10.5" collider="a" victim="b"/>
          <collision time="11.0" collider="b" victim="a"/>
          <collision time="30.0" collider="c" victim="d"/>
        </collisions>
    """)
    )
    assert metrics.count_collisions(path) == 2


def test_statistics(tmp_path):
    path = tmp_path / "statistics.xml"
    path.write_text(
        textwrap.dedent("""\
        <statistics>
          <performance end="646.00"/>
          <teleports total="2" jam="2" yield="0" wrongLane="0"/>
          <safety collisions="0" emergencyStops="1" emergencyBraking="11"/>
        </statistics>
    """)
    )
    assert metrics.read_statistics(path) == {
        "emergency_brakes": 11,
        "emergency_stops": 1,
        "teleports": 2,
        "sim_end_s": 646.0,
    }


# Two encounters, each reported once per ego as SUMO does; X.0 is not measured (departs before
# the warm-up), Y.0 never met anybody closer than the logging thresholds.
SSM = """\
<SSMLog>
  <conflict begin="30.0" end="40.0" ego="N-S.1" foe="E-L.0">
    <minTTC time="31.0" type="10" value="1.20" speed="10.0"/>
    <PET time="35.0" type="17" value="0.80" speed="9.0"/>
  </conflict>
  <conflict begin="30.0" end="41.0" ego="E-L.0" foe="N-S.1">
    <minTTC time="31.0" type="11" value="1.20" speed="8.0"/>
    <PET time="35.0" type="17" value="0.80" speed="8.0"/>
  </conflict>
  <conflict begin="50.0" end="60.0" ego="W-S.0" foe="X.0">
    <minTTC time="52.0" type="2" value="2.50" speed="3.0"/>
  </conflict>
  <conflict begin="50.0" end="60.0" ego="X.0" foe="W-S.0">
    <minTTC time="52.0" type="3" value="1.40" speed="3.0"/>
  </conflict>
</SSMLog>
"""


def test_safety_metrics_by_hand(vehicles, tmp_path):
    (tmp_path / "ssm.xml").write_text(SSM)
    enc = metrics.read_ssm(tmp_path / "ssm.xml")
    assert len(enc) == 4 and math.isnan(enc.loc[2, "pet_s"])
    m = metrics.safety_metrics(enc, vehicles, warmup_s=10.0, horizon_s=100.0, caps_s=(3.0, 2.0), conflict_s=(1.5, 1.0))
    # measured: N-S.1, E-L.0, W-S.0, S-L.0. TTC per vehicle 1.2, 1.2, 1.4 (as foe of X.0), cap 3.0
    assert m["min_ttc_s"] == 1.2
    assert m["ttc_p5_s"] == pytest.approx(1.2)
    assert m["min_pet_s"] == 0.8  # N-S.1 / E-L.0; W-S.0 and S-L.0 count as the 2.0 cap
    assert m["pet_p5_s"] == pytest.approx(0.8)
    # pairs below 1.5 s TTC: {N-S.1, E-L.0} (reported twice) and {W-S.0, X.0} (W-S.0 is measured)
    assert m["ttc_conflicts"] == 2
    assert m["pet_conflicts"] == 1


def test_safety_metrics_without_encounters_are_the_caps(vehicles, tmp_path):
    (tmp_path / "ssm.xml").write_text("<SSMLog>\n</SSMLog>\n")
    m = metrics.safety_metrics(
        metrics.read_ssm(tmp_path / "ssm.xml"),
        vehicles,
        warmup_s=10.0,
        horizon_s=100.0,
        caps_s=(3.0, 2.0),
        conflict_s=(1.5, 1.0),
    )
    assert m == {
        "min_ttc_s": 3.0,
        "ttc_p5_s": 3.0,
        "min_pet_s": 2.0,
        "pet_p5_s": 2.0,
        "ttc_conflicts": 0,
        "pet_conflicts": 0,
    }
