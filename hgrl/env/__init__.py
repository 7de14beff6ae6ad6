"""The intersection environment: PettingZoo core (`core`), vehicle state (`state`), the conflict
resolver (`resolver`), the reward (`reward`) and the observation features (`features`)."""
