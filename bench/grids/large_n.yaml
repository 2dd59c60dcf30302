# Issue I's scaling check: the single stage and `--strategy auto` at the nominal slope pi/30 on a
# fine grid, one instance each. Run: stride study --grid bench/grids/large_n.yaml --jobs 1
# --out DIR, and with --set problem.N=2000 for N = 2000.
base: {N: 1000}
slopes: [0.10471975511965977]
reference: true
auto: true
