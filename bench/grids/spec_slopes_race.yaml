# Issue I's portfolio race at the spec's three slopes (pi/60, pi/30, pi/15): the single stage,
# `--strategy auto` and `--strategy race` (auto against the kappa/4 schedule on two threads),
# 16 instances each (the slope times 1 + k 1e-12, k = 0..15). A race takes both cores: run it
# one cell at a time, so that no cell shares the machine with another.
# Run: stride study --grid bench/grids/spec_slopes_race.yaml --jobs 1 --repeat 3 --out DIR  (~15 min)
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]
reference: true
auto: true
race: true
ensemble: 16
