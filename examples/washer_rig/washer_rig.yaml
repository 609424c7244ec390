# The multi-DOF front-loader on its feet (models/washer_multibody/README.md), reduced for the
# 5 kHz loop of the washer rig (README.md here). Paths are relative to this file.
model: ../../models/washer_multibody/feet/washer   # the Adams bundle: washer.m + washer.a .b .c .d
inputs: [strut_left_tension, strut_right_tension]
outputs: [strut_left_elongation, strut_right_elongation, strut_left_rate, strut_right_rate]
# Error budget about 1 % of the full model's H-inf norm: `rtmor reduce ... --json` reports
# hinf_norm 0.45818 (at 1.186 Hz, the tub bounce), so 4.5e-3 = 0.98 %. The a-priori bound
# 2 sum(discarded sigma) <= 4.5e-3 gives order 96 (bound 4.38e-3, measured H-inf error 2.0e-4).
reduce: {method: bfsr, error_budget: 4.5e-3}
discretize: {sample_time: 2.0e-4, method: zoh}
emit:
  name: WasherRigModel
  namespace: washer_rig
  scalar: double
  realization: modal
  dir: generated
