"""hgrl: conflict-aware Heterogeneous Graph Reinforcement Learning for CAVs at unsignalized intersections."""

__version__ = "0.1.0"

import warnings

# torch_geometric still calls torch.jit.script at import time, which torch deprecates; not ours to fix
warnings.filterwarnings("ignore", message=r"`torch.jit.script` is deprecated", category=FutureWarning)
