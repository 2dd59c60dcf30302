# A study grid: the single-stage solve and stride's `auto` schedule at three slopes, at N = 100
# to keep it short. Each cell is one `stride solve`; the report compares them.
#   stride study --grid examples/slope-sweep.yaml --jobs 1 --out out/sweep
base: {N: 100}
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]  # pi/60, pi/30, pi/15
reference: true
auto: true
