"""A trained checkpoint as a controller: the greedy (or sampled) shared policy over the graph."""

from __future__ import annotations

from pathlib import Path

import torch
from torch_geometric.data import Batch

from hgrl import checkpoint
from hgrl.env import IntersectionEnv
from hgrl.model import ActorCritic, ModelDims
from hgrl.ppo import graph_of


class LearnedController:
    signalized = False
    controls_cavs = True

    def __init__(self, directory: str | Path, greedy: bool = True, seed: int = 0):
        self.payload = checkpoint.load(directory)
        meta = self.payload["meta"]
        self.name = meta["method"]
        self.meta = meta
        m = meta["config"]["model"]
        dims = ModelDims(meta["obs_dim"], m["hidden_dim"], m["attention_dim"], m["fc_dim"], m["top_k"], m["gat_heads"])
        if meta["method"] == "wang":
            from hgrl.baselines.wang import DuelingQNetwork, WangController  # noqa: PLC0415

            self.model = DuelingQNetwork(meta["obs_dim"], tuple(meta["config"]["wang"]["hidden"]))
        elif meta["method"] == "yan":
            from hgrl.baselines.yan import PolicyMLP  # noqa: PLC0415

            y = meta["config"]["yan"]
            self.model = PolicyMLP(meta["obs_dim"], tuple(y["hidden"]), len(y["accelerations"]))
        else:
            self.model = ActorCritic(meta["method"], dims)
        try:
            self.model.load_state_dict(self.payload["learner"]["model"])
        except RuntimeError as err:
            raise checkpoint.CheckpointError(f"--checkpoint: weights do not fit the model ({err})") from None
        self.model.eval()
        self._delegate = WangController(self.model) if meta["method"] == "wang" else None
        if meta["method"] == "yan":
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
