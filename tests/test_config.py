"""`scale: quick` and `scale: smoke`: params.yaml's section of that name over the base sections,
and its mistakes; the learners' caps and the plateau test's params."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from hgrl import config
from hgrl.config import ConfigError, apply_scale

ROOT = Path(__file__).resolve().parent.parent

BASE = {
    "ppo": {"max_iterations": 15, "workers": 2, "gamma": 0.99},
    "eval": {"seeds": [100, 101, 102]},
    "quick": {"ppo": {"max_iterations": 5}},
    "smoke": {"ppo": {"max_iterations": 1, "workers": 0}, "wang": {"max_iterations": 1}},
}


def test_smoke_overrides_only_its_keys():
    data = {**copy.deepcopy(BASE), "scale": "smoke"}
    before = copy.deepcopy(data)
    out = apply_scale(data)
    assert out == {
        "scale": "smoke",
        "ppo": {"max_iterations": 1, "workers": 0, "gamma": 0.99},  # gamma kept from the base section
        "eval": {"seeds": [100, 101, 102]},  # no smoke keys: untouched
        "wang": {"max_iterations": 1},  # a section only the smoke overrides name
    }
    assert data == before  # the caller's data is not modified
    quick = apply_scale({**copy.deepcopy(BASE), "scale": "quick"})
    assert quick["ppo"] == {"max_iterations": 5, "workers": 2, "gamma": 0.99} and "wang" not in quick


@pytest.mark.parametrize("scale", ["default", None], ids=["default", "unset"])
def test_default_scale_changes_nothing_and_drops_the_scales(scale):
    data = copy.deepcopy(BASE) if scale is None else {**copy.deepcopy(BASE), "scale": scale}
    expected = {k: v for k, v in copy.deepcopy(data).items() if k not in ("smoke", "quick")}
    assert apply_scale(data) == expected


@pytest.mark.parametrize(
    ("data", "key"),
    [
        ({"scale": "huge"}, "scale"),
        ({"scale": "Smoke"}, "scale"),
        ({"scale": "smoke", "smoke": [{"ppo": {"max_iterations": 1}}]}, "smoke"),
        ({"scale": "default", "smoke": "ppo.max_iterations=1"}, "smoke"),  # checked even when not applied
        ({"scale": "default", "quick": "ppo.max_iterations=1"}, "quick"),
        ({"scale": "default", "smoke": []}, "smoke"),  # an empty list is not an empty mapping
        ({"scale": "smoke", "smoke": {"ppo": [1]}}, "smoke.ppo"),
        ({"scale": "quick", "quick": {"train": 10}}, "quick.train"),
        ({"scale": "smoke", "ppo": 3, "smoke": {"ppo": {"max_iterations": 1}}}, "ppo"),
        (["scale", "smoke"], "params"),
    ],
)
def test_scale_mistakes_name_the_key(data, key):
    with pytest.raises(ConfigError, match=rf"^{key}: "):
        apply_scale(data)


@pytest.mark.parametrize("scale", ["smoke", "quick"])
def test_load_applies_the_section_of_its_scale(tmp_path, scale):
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    overrides = raw[scale]
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump({**raw, "scale": scale}))
    base = config.load(ROOT / "params.yaml")
    small = config.load(path)
    assert base.scale == "default" and small.scale == scale
    assert overrides["ppo"]["max_iterations"] < base.ppo.max_iterations  # the scale's budgets are not the defaults
    expected = base.to_dict()
    for section, changes in overrides.items():  # a section beyond the paper at its default is not in to_dict
        expected.setdefault(section, dict(raw[section])).update(changes)
    assert small.to_dict() == {**expected, "scale": scale}


def test_the_scales_budgets():
    base = config.load(ROOT / "params.yaml")
    assert base.train.stop_at_plateau and base.train.min_updates == 20 and base.train.plateau_window == 10
    assert base.caps() == {"ppo.max_iterations": 40, "wang.max_iterations": 50, "yan.max_iterations": 60}
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    quick = config.from_dict(apply_scale({**raw, "scale": "quick"}))
    assert set(quick.caps().values()) == {10} and not quick.train.stop_at_plateau  # today's short budget
    smoke = config.from_dict(apply_scale({**raw, "scale": "smoke"}))
    assert set(smoke.caps().values()) == {1} and smoke.eval.seeds == (100, 101) and smoke.episode.horizon_s == 120.0


def test_load_names_the_file_and_key_of_a_bad_scale(tmp_path):
    path = tmp_path / "params.yaml"
    path.write_text((ROOT / "params.yaml").read_text().replace("\nscale: default", "\nscale: tiny", 1))
    with pytest.raises(ConfigError, match=r"params\.yaml: scale: must be one of default, quick, smoke, got 'tiny'"):
        config.load(path)


@pytest.mark.parametrize("scale", ["smoke", "quick"])
def test_a_bad_scale_budget_is_refused_at_the_default_scale_too(tmp_path, scale):
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    assert raw["scale"] == "default"
    raw[scale]["ppo"]["max_iterations"] = 0
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ConfigError, match=rf"params\.yaml: with scale {scale}: ppo\.max_iterations: must be >= 1"):
        config.load(path)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"ppo": {"max_iterations": 15}}, r"ppo\.max_iterations: must be >= train\.min_updates \(20\), got 15"),
        ({"yan": {"max_iterations": 19}}, r"yan\.max_iterations: must be >= train\.min_updates \(20\)"),
        ({"wang": {"epsilon_updates": 25}}, r"wang\.epsilon_updates: must be <= train\.min_updates \(20\), got 25"),
        ({"train": {"plateau_window": 3}}, r"train\.plateau_window: must be >= 4"),
        ({"resolver": {"order": "random"}}, r"resolver\.order: must be one of longest_wait, fcfs, .*, got 'random'"),
        ({"resolver": {"platoon_m": 0}}, r"resolver\.platoon_m: must be > 0"),
        ({"train": {"plateau_action_tol": 1.5}}, r"train\.plateau_action_tol: must be in \[0, 1\], got 1.5"),
        ({"train": {"plateau_min_moved": 1.5}}, r"train\.plateau_min_moved: must be in \[0, 1\], got 1.5"),
        ({"train": {"min_updates": 0}}, r"train\.min_updates: must be >= 1"),
        ({"train": {"plateau_entropy_tol": 0.1}}, r"train\.plateau_entropy_tol: unknown key"),  # retired
        ({"train": {"plateau_loss_tol": -1.0}}, r"train\.plateau_loss_tol: must be >= 0"),
        ({"train": {"plateau_action_tol": float("nan")}}, r"train\.plateau_action_tol: must be in \[0, 1\], got nan"),
        ({"train": {"plateau_policy_action_tol": -0.1}}, r"train\.plateau_policy_action_tol: must be in \[0, 1\]"),
        ({"ppo": {"lr_final_frac": 0.0}}, r"ppo\.lr_final_frac: must be in \(0, 1\]"),
        ({"wang": {"epsilon_updates": 0}}, r"wang\.epsilon_updates: must be >= 1"),
        ({"ppo": {"iterations": 10}}, r"ppo\.iterations: unknown key"),  # the earlier name of the cap
    ],
)
def test_budget_and_plateau_mistakes_name_the_key(tmp_path, changes, message):
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    for section, values in changes.items():
        raw[section].update(values)
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ConfigError, match=message):
        config.load(path)


def test_a_checkpoint_of_the_earlier_layout_reads_with_the_new_names():
    """A policy trained when the budget was `iterations` (and epsilon a share of it) still loads."""
    old = config.load(ROOT / "params.yaml").to_dict()
    for section in ("ppo", "wang", "yan"):
        old[section]["iterations"] = 10
        del old[section]["max_iterations"]
    del old["wang"]["epsilon_updates"], old["train"]["min_updates"], old["ppo"]["lr_final_frac"]
    old["wang"]["epsilon_fraction"], old["train"]["plateau_return_tol"] = 0.5, 0.05
    cfg = config.from_dict(old)
    assert set(cfg.caps().values()) == {10}
    old["yan"]["platoon_gap_m"] = 10.0  # a key no version had: still refused
    with pytest.raises(ConfigError, match=r"yan\.platoon_gap_m: unknown key"):
        config.from_dict(old)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"train_level": 0.3}, r"robustness.train_level: must be one of levels.loss_prob \[0.2, 0.5\]"),
        ({"train_fault": "hdv_variability"}, r"robustness.train_fault: must be one of levels"),
        ({"faults": ("rain",)}, r"robustness.faults: 'rain' has no levels"),
        ({"levels": {"delay_steps": (1.5,)}, "train_fault": "delay_steps", "train_level": 1.5}, "whole steps"),
        ({"levels": {"glare": (1.0,)}}, r"robustness.levels: unknown fault 'glare'"),
        ({"levels": {"loss_prob": (1.0,)}, "train_level": 1.0}, "probabilities < 1"),
        ({"learned": ("yan",)}, "robustness.learned: must be hgrl or wang"),
    ],
)
def test_robustness_mistakes_name_the_key(changes, message):
    cfg = config.load(ROOT / "params.yaml")
    if "levels" in changes:  # one fault's levels changed, the others kept
        changes = {**changes, "levels": {**cfg.robustness.levels, **changes["levels"]}}
    with pytest.raises(ConfigError, match=message):
        cfg.replace("robustness", **changes)


def test_a_robustness_level_is_a_faults_setting():
    r = config.load(ROOT / "params.yaml").robustness
    assert r.fault("delay_steps", 3.0) == {"delay_steps": 3}
    assert r.fault("loss_prob", 0.5) == {"loss_prob": 0.5}
    assert r.fault("hdv_variability", 1.0) == {"hdv_variability": True}


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"ttc_conflict_s": 4.0}, r"safety.ttc_conflict_s: must be in \(0, ttc_log_s = 3.0\]"),
        ({"pet_conflict_s": 0.0}, r"safety.pet_conflict_s: must be in \(0, pet_log_s = 2.0\]"),
        ({"pet_log_s": 0.0}, r"safety.pet_log_s: must be > 0"),
        ({"range_m": -1.0}, r"safety.range_m: must be > 0"),
    ],
)
def test_safety_mistakes_name_the_key(changes, message):
    with pytest.raises(ConfigError, match=message):
        config.load(ROOT / "params.yaml").replace("safety", **changes)


def test_a_runs_config_holds_each_string_value_as_its_own_object():
    """A checkpoint pickles `Config.to_dict`, and pickle writes a repeated object as a reference:
    validation hands back one object for every occurrence of a Literal's value ('tl', 'resolver'),
    which would change a checkpoint's bytes against one whose config was read from YAML."""
    d = config.load(ROOT / "params.yaml").to_dict()

    def strings(v):
        if isinstance(v, dict):
            return [s for x in v.values() for s in strings(x)]
        if isinstance(v, list):
            return [s for x in v for s in strings(x)]
        return [v] if isinstance(v, str) and len(v) > 1 else []  # 1-character strings are one object in Python

    values = strings(d)
    assert len(values) > 20 and len({id(s) for s in values}) == len(values)
