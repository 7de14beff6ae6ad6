"""A trained checkpoint as a controller: the greedy (or sampled) shared policy over the graph."""

from __future__ import annotations

from pathlib import Path

import torch
from torch_geometric.data import Batch

from hgrl import checkpoint, config
from hgrl.env import IntersectionEnv
from hgrl.ppo import graph_of
from hgrl.rollout import build_network
from hgrl.train import model_dims


class LearnedController:
    signalized = False
    controls_cavs = True

    def __init__(self, directory: str | Path, greedy: bool = True, seed: int = 0):
        self.payload = checkpoint.load(directory)
        meta = self.payload["meta"]
        self.name = meta["method"]
        self.meta = meta
        cfg = config.from_dict(meta["config"])
        dims = model_dims(cfg, meta["obs_dim"])
        self.model = build_network(cfg, meta["method"], dims)  # the one per-method dispatch
        try:
            self.model.load_state_dict(self.payload["learner"]["model"])
        except RuntimeError as err:
            raise checkpoint.CheckpointError(f"--checkpoint: weights do not fit the model ({err})") from None
        self.model.eval()
        self._delegate = None  # the baselines act through their own controllers
        if meta["method"] == "wang":
            from hgrl.baselines.wang import WangController  # noqa: PLC0415

            self._delegate = WangController(self.model)
        elif meta["method"] == "yan":
            from hgrl.baselines.yan import YanController  # noqa: PLC0415

            self._delegate = YanController(self.model)
            self.env_class = self._delegate.env_class
        self.greedy = greedy
        self.generator = torch.Generator().manual_seed(seed)
        self.last: dict = {}  # the latest step's graph, probabilities and attention, for recordings

    def check(self, method: str, intersection: str, obs_dim: int) -> None:
        checkpoint.check_matches(self.payload, method, intersection, obs_dim)

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        if self._delegate is not None:
            return self._delegate.act(env)
        data = graph_of(env, self.model.variant.heterogeneous)
        with torch.no_grad():
            action, _, _, value, probs, extras = self.model.get_action_and_value(
                Batch.from_data_list([data]), generator=self.generator, greedy=self.greedy
            )
        self.last = {"graph": data, "go_prob": probs[:, 1], "value": value, **extras}
        return dict(zip(env.agents, action.tolist(), strict=True))
