# Force on the outer mass (N) in; both displacements (m) out.
inputs: [force]
outputs: [x1, x2]
states: [x1, x2, v1, v2]
sample_time: 0
