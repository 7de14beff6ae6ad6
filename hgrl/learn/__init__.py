"""Learning: the PPO, DQN and REINFORCE learners, one registry entry per learned method, rollout
workers, trained-policy controllers and the training loop."""
