"""SUMO outputs -> tidy per-vehicle rows and per-episode metrics (SPEC section 8).

The measured window is every vehicle whose *scheduled* departure lies in
[warmup_s, horizon_s). Vehicles of the window are never dropped: a vehicle still in the
network at the end is unfinished (its partial duration counts), and a vehicle that was
never inserted counts as unfinished with its depart delay running to the end of the episode.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Metric:
    """One per-episode outcome of a result row, and where it is reported."""

    label: str  # with its unit, for figures and printouts
    summary: bool = False  # in evaluation summaries (mean and CI per cell)
    table: bool = False  # a column of Tables 3, 4 and 6
    tracked: bool = False  # in the flat metrics.json that `dvc metrics diff` compares
    plotted: bool = False  # plotted against penetration (paper Figs. 5-7)
    safety: bool = False  # a surrogate safety measure (its own block of the tables)


# The one list of result metrics: the episode runner prints them, a replayed (recorded) episode
# must reproduce every one, and summaries, tables and metrics.json take their flagged subsets.
# Depart delay and unfinished trips keep a controller from looking better by keeping vehicles
# out of the network.
METRICS: dict[str, Metric] = {
    "travel_time_s": Metric("travel time [s]", summary=True, table=True, tracked=True, plotted=True),
    "waiting_time_s": Metric("waiting time [s]", summary=True, table=True, tracked=True, plotted=True),
    "fuel_ml": Metric("fuel [mL]", summary=True, table=True, tracked=True, plotted=True),
    "time_loss_s": Metric("time loss [s]"),
    "depart_delay_s": Metric("depart delay [s]", summary=True, table=True, tracked=True),
    "travel_time_incl_delay_s": Metric("travel time incl. depart delay [s]", summary=True),
    "n_vehicles": Metric("measured vehicles"),
    "n_cav": Metric("measured CAVs"),
    "n_arrived": Metric("arrived vehicles"),
    "n_unfinished": Metric("unfinished trips", summary=True, table=True, tracked=True),
    "n_not_inserted": Metric("never inserted"),
    "collisions": Metric("collisions", summary=True, tracked=True),
    "emergency_brakes": Metric("emergency brakes", summary=True),
    "teleports": Metric("teleports"),
    "overrides": Metric("resolver overrides"),
    "decisions": Metric("decisions"),
    "override_rate": Metric("override rate", summary=True),
    # The liveness bound (env.max_hold_s): agents whose own Stops were released to Go.
    "hold_releases": Metric("hold releases", summary=True),
    # What learning changed: the share of decisions executed otherwise than the resolver alone
    # (every agent Go) would have executed them in the same state (nan without a resolver).
    "resolver_diff_share": Metric("decisions differing from the resolver alone", summary=True, tracked=True),
    # The watchdog: a box standing still, an episode ended by it or by the drain limit.
    "deadlock_s": Metric("box standstill [s]", summary=True, table=True, tracked=True),
    "locked_up": Metric("locked up (episode ended by the watchdog)", summary=True, tracked=True),
    "drain_limit_hit": Metric("ended at the drain limit", summary=True, table=True, tracked=True),
    "sim_end_s": Metric("simulation end [s]"),
    # Surrogate safety measures (SUMO's ssm device, evaluation episodes only; `read_ssm`).
    "min_ttc_s": Metric("minimum time-to-collision [s]", summary=True, table=True, tracked=True, safety=True),
    "ttc_p5_s": Metric("5th-percentile time-to-collision [s]", summary=True, table=True, safety=True),
    "min_pet_s": Metric("minimum post-encroachment time [s]", summary=True, table=True, tracked=True, safety=True),
    "pet_p5_s": Metric("5th-percentile post-encroachment time [s]", summary=True, table=True, safety=True),
    "ttc_conflicts": Metric("TTC conflicts", summary=True, table=True, tracked=True, safety=True),
    "pet_conflicts": Metric("PET conflicts", summary=True, table=True, tracked=True, safety=True),
}
# The columns only the planner's rows have (`hgrl.env.lookahead.PlannerEnv.extra_row`): they are
# not in METRICS, so the rows of every other controller keep their columns.
PLANNER_METRICS: dict[str, Metric] = {
    "planner_branches": Metric("decision steps simulated ahead"),
    "planner_changed": Metric("decision steps executing a candidate other than the resolver's"),
    "lookahead_sim_s": Metric("lookahead simulated time, all candidates [s]"),
}
SAFETY_METRICS = tuple(k for k, m in METRICS.items() if m.safety)
SUMMARY_METRICS = tuple(k for k, m in METRICS.items() if m.summary)
TABLE_METRICS = tuple(k for k, m in METRICS.items() if m.table)
TRACKED_METRICS = tuple(k for k, m in METRICS.items() if m.tracked)
PLOTTED_METRICS = tuple(k for k, m in METRICS.items() if m.plotted)

VEHICLE_COLUMNS = [
    "vehicle",
    "vtype",
    "movement",
    "scheduled_s",
    "inserted",
    "arrived",
    "depart_s",
    "depart_delay_s",
    "arrival_s",
    "duration_s",
    "waiting_time_s",
    "time_loss_s",
    "fuel_ml",
    "route_length_m",
]


def read_schedule(route_file: str | Path) -> pd.DataFrame:
    """Every vehicle of a route file with its scheduled departure."""
    rows = [
        {
            "vehicle": v.get("id"),
            "vtype": v.get("type"),
            "movement": v.get("route"),
            "scheduled_s": float(v.get("depart")),
        }
        for v in ET.parse(route_file).getroot().iter("vehicle")
    ]
    return pd.DataFrame(rows, columns=["vehicle", "vtype", "movement", "scheduled_s"])


def read_tripinfo(tripinfo_file: str | Path) -> pd.DataFrame:
    """One row per vehicle SUMO reported (arrived, or unfinished with write-unfinished)."""
    rows = []
    for t in ET.parse(tripinfo_file).getroot().iter("tripinfo"):
        em = t.find("emissions")
        arrival = float(t.get("arrival"))
        rows.append(
            {
                "vehicle": t.get("id"),
                "depart_s": float(t.get("depart")),
                "depart_delay_s": float(t.get("departDelay")),
                "arrival_s": arrival if arrival >= 0 else math.nan,
                "arrived": arrival >= 0,
                "duration_s": float(t.get("duration")),
                "waiting_time_s": float(t.get("waitingTime")),
                "time_loss_s": float(t.get("timeLoss")),
                "fuel_ml": float(em.get("fuel_abs")) if em is not None else math.nan,
                "route_length_m": float(t.get("routeLength")),
            }
        )
    return pd.DataFrame(rows)


def vehicle_table(route_file: str | Path, tripinfo_file: str | Path, end_s: float) -> pd.DataFrame:
    """Scheduled vehicles joined with their trip info; never-inserted vehicles kept."""
    sched = read_schedule(route_file)
    trips = read_tripinfo(tripinfo_file)
    df = sched.merge(trips, on="vehicle", how="left", validate="one_to_one")
    df["inserted"] = df["depart_s"].notna() & (df["depart_s"] >= 0)
    df["arrived"] = df["arrived"].astype("boolean").fillna(False).astype(bool)
    missing = ~df["inserted"]
    # Not inserted by the end: the backlog has waited from the scheduled departure until the end.
    df.loc[missing, "depart_delay_s"] = end_s - df.loc[missing, "scheduled_s"]
    df.loc[missing, ["depart_s", "duration_s", "waiting_time_s", "time_loss_s", "fuel_ml", "route_length_m"]] = math.nan
    return df[VEHICLE_COLUMNS].sort_values("vehicle", kind="stable").reset_index(drop=True)


def count_collisions(collision_file: str | Path) -> int:
    """Distinct colliding pairs (with collision.action=warn a pair may be reported repeatedly)."""
    pairs = {
        frozenset((c.get("collider"), c.get("victim"))) for c in ET.parse(collision_file).getroot().iter("collision")
    }
    return len(pairs)


def read_statistics(statistics_file: str | Path) -> dict[str, int]:
    root = ET.parse(statistics_file).getroot()
    safety = root.find("safety")
    teleports = root.find("teleports")
    return {
        "emergency_brakes": int(safety.get("emergencyBraking")),
        "emergency_stops": int(safety.get("emergencyStops")),
        "teleports": int(teleports.get("total")),
        "sim_end_s": float(root.find("performance").get("end")),
    }


def _mean(series: pd.Series) -> float:
    values = series.dropna()
    return float(values.mean()) if len(values) else math.nan


def episode_metrics(vehicles: pd.DataFrame, warmup_s: float, horizon_s: float) -> dict[str, float | int]:
    """Averages over the vehicles of the measured window, CAVs and HDVs alike."""
    w = vehicles[(vehicles["scheduled_s"] >= warmup_s) & (vehicles["scheduled_s"] < horizon_s)]
    inserted = w[w["inserted"]]
    total = w["depart_delay_s"] + w["duration_s"].fillna(0.0)
    return {
        "travel_time_s": _mean(inserted["duration_s"]),
        "waiting_time_s": _mean(inserted["waiting_time_s"]),
        "fuel_ml": _mean(inserted["fuel_ml"]),
        "time_loss_s": _mean(inserted["time_loss_s"]),
        "depart_delay_s": _mean(w["depart_delay_s"]),
        # Depart delay plus travel time: a controller cannot gain by keeping vehicles out.
        "travel_time_incl_delay_s": _mean(total),
        "n_vehicles": int(len(w)),
        "n_cav": int((w["vtype"] == "cav").sum()),
        "n_arrived": int(w["arrived"].sum()),
        "n_unfinished": int((~w["arrived"]).sum()),
        "n_not_inserted": int((~w["inserted"]).sum()),
    }


def read_ssm(ssm_file: str | Path) -> pd.DataFrame:
    """One row per logged encounter and ego vehicle of SUMO's ssm output: its minimum TTC and its
    PET (nan where SUMO measured none)."""
    rows = []
    for c in ET.parse(ssm_file).getroot().iter("conflict"):
        ttc, pet = c.find("minTTC"), c.find("PET")
        rows.append(
            {
                "ego": c.get("ego"),
                "foe": c.get("foe"),
                "ttc_s": float(ttc.get("value")) if ttc is not None else math.nan,
                "pet_s": float(pet.get("value")) if pet is not None else math.nan,
            }
        )
    return pd.DataFrame(rows, columns=["ego", "foe", "ttc_s", "pet_s"])


def safety_metrics(
    encounters: pd.DataFrame,
    vehicles: pd.DataFrame,
    warmup_s: float,
    horizon_s: float,
    caps_s: tuple[float, float],
    conflict_s: tuple[float, float],
) -> dict[str, float | int]:
    """Surrogate safety over the vehicles of the measured window (as `episode_metrics`).

    Each vehicle's TTC (PET) is the minimum over the encounters it took part in, as ego or foe;
    a vehicle SUMO logged no value for counts as the logging threshold `caps_s` (no encounter
    came closer), so the minimum and the 5th percentile are over every measured vehicle. A
    conflict is a vehicle pair, at least one of it measured, whose TTC (PET) fell below
    `conflict_s`; SUMO reports a pair once per ego, it counts once."""
    w = vehicles[(vehicles["scheduled_s"] >= warmup_s) & (vehicles["scheduled_s"] < horizon_s)]
    measured = set(w["vehicle"])
    out: dict[str, float | int] = {}
    both = pd.concat(
        [encounters, encounters.rename(columns={"ego": "foe", "foe": "ego"})], ignore_index=True
    )  # each encounter under both of its vehicles
    pair = encounters[["ego", "foe"]].apply(lambda r: "|".join(sorted(r)), axis=1) if len(encounters) else None
    for name, cap, below in zip(("ttc", "pet"), caps_s, conflict_s, strict=True):
        col = f"{name}_s"
        per_vehicle = both.groupby("ego")[col].min() if len(both) else pd.Series(dtype=float)
        values = per_vehicle.reindex(sorted(measured)).fillna(cap).clip(upper=cap).to_numpy(float)
        out[f"min_{name}_s"] = float(values.min()) if len(values) else math.nan
        out[f"{name}_p5_s"] = float(np.percentile(values, 5)) if len(values) else math.nan
        if pair is None:
            out[f"{name}_conflicts"] = 0
            continue
        hit = encounters[col] < below
        inside = encounters["ego"].isin(measured) | encounters["foe"].isin(measured)
        out[f"{name}_conflicts"] = int(pair[hit & inside].nunique())
    return out
