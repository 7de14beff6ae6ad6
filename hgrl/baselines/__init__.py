"""Baselines: the rule-based controllers (`rules`) and the learned Wang and Yan (`wang`, `yan`)."""
