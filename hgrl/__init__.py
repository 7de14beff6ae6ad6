"""hgrl: conflict-aware Heterogeneous Graph Reinforcement Learning for CAVs at unsignalized intersections."""

__version__ = "0.1.0"
