# The cap study's settings (pipeline/cap_study.py, docs/method.md): each run trains training seed 0
# for `updates` updates, its greedy policy probed every `every` updates on `probe_episodes` episodes.
updates: 200
every: 10
probe_episodes: 12            # spread evenly over the intersection's demand levels (I: 4 x 600 / 900 / 1200)
runs:                         # a stage each, cap_run@<name>
  I-p0.7-hgrl: {method: hgrl, intersection: I, penetration: 0.7}
  II-p0.7-hgrl: {method: hgrl, intersection: II, penetration: 0.7}
  I-p0.7-wang: {method: wang, intersection: I, penetration: 0.7}
