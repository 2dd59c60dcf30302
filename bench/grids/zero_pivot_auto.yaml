# As zero_pivot.yaml, with `--strategy auto` cells instead of the single stage.
slopes: [0.05235987755982988, 0.10471975511965977, 0.20943951023931953]
reference: false
auto: true
ensemble: 4
