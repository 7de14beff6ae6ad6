"""The intersection environment: the PettingZoo facade (`core`), the SUMO reader (`reader`), the
execution level (`execution`), the episode and traffic state (`state`), the conflict resolver
(`resolver`), the reward (`reward`), the observation features (`features`), the faults (`faults`)
and the planner's candidates and lookahead (`planning`, `lookahead`)."""
