"""Networks of unsignalized junctions (beyond the paper): a corridor and a grid of Intersection-I
junctions, or a user's SUMO network with its junctions listed (params.yaml `scenario.networks`)."""
