"""`scale: smoke`: params.yaml's smoke section over the base sections, and its mistakes."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from hgrl import config
from hgrl.config import ConfigError, apply_scale

ROOT = Path(__file__).resolve().parent.parent

BASE = {
    "ppo": {"iterations": 15, "workers": 2, "gamma": 0.99},
    "eval": {"seeds": [100, 101, 102]},
    "smoke": {"ppo": {"iterations": 1, "workers": 0}, "wang": {"iterations": 1}},
}


def test_smoke_overrides_only_its_keys():
    data = {**copy.deepcopy(BASE), "scale": "smoke"}
    before = copy.deepcopy(data)
    out = apply_scale(data)
    assert out == {
        "scale": "smoke",
        "ppo": {"iterations": 1, "workers": 0, "gamma": 0.99},  # gamma kept from the base section
        "eval": {"seeds": [100, 101, 102]},  # no smoke keys: untouched
        "wang": {"iterations": 1},  # a section only the smoke overrides name
    }
    assert data == before  # the caller's data is not modified


@pytest.mark.parametrize("scale", ["default", None], ids=["default", "unset"])
def test_default_scale_changes_nothing_and_drops_smoke(scale):
    data = copy.deepcopy(BASE) if scale is None else {**copy.deepcopy(BASE), "scale": scale}
    expected = {k: v for k, v in copy.deepcopy(data).items() if k != "smoke"}
    assert apply_scale(data) == expected


@pytest.mark.parametrize(
    ("data", "key"),
    [
        ({"scale": "huge"}, "scale"),
        ({"scale": "Smoke"}, "scale"),
        ({"scale": "smoke", "smoke": [{"ppo": {"iterations": 1}}]}, "smoke"),
        ({"scale": "default", "smoke": "ppo.iterations=1"}, "smoke"),  # checked even when not applied
        ({"scale": "default", "smoke": []}, "smoke"),  # an empty list is not an empty mapping
        ({"scale": "smoke", "smoke": {"ppo": [1]}}, "smoke.ppo"),
        ({"scale": "smoke", "ppo": 3, "smoke": {"ppo": {"iterations": 1}}}, "ppo"),
        (["scale", "smoke"], "params"),
    ],
)
def test_scale_mistakes_name_the_key(data, key):
    with pytest.raises(ConfigError, match=rf"^{key}: "):
        apply_scale(data)


def test_load_applies_the_smoke_section_of_params_yaml(tmp_path):
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    smoke = raw["smoke"]
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump({**raw, "scale": "smoke"}))
    base = config.load(ROOT / "params.yaml")
    small = config.load(path)
    assert base.scale == "default" and small.scale == "smoke"
    assert smoke["ppo"]["iterations"] != base.ppo.iterations  # the smoke budgets are not the defaults
    expected = base.to_dict()
    for section, changes in smoke.items():  # a section beyond the paper at its default is not in to_dict
        expected.setdefault(section, dict(raw[section])).update(changes)
    assert small.to_dict() == {**expected, "scale": "smoke"}
    assert small.ppo.iterations == small.wang.iterations == small.yan.iterations == 1
    assert small.eval.seeds == (100, 101) and small.episode.horizon_s == 120.0


def test_load_names_the_file_and_key_of_a_bad_scale(tmp_path):
    path = tmp_path / "params.yaml"
    path.write_text((ROOT / "params.yaml").read_text().replace("\nscale: default", "\nscale: tiny", 1))
    with pytest.raises(ConfigError, match=r"params\.yaml: scale: must be one of default, smoke, got 'tiny'"):
        config.load(path)


def test_a_bad_smoke_budget_is_refused_at_the_default_scale_too(tmp_path):
    raw = yaml.safe_load((ROOT / "params.yaml").read_text())
    assert raw["scale"] == "default"
    raw["smoke"]["ppo"]["iterations"] = 0
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ConfigError, match=r"params\.yaml: with scale smoke: ppo\.iterations: must be >= 1"):
        config.load(path)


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
