# The multi-DOF front-loader on its feet (../README.md), reduced for a 5 kHz rig loop.
model: washer                      # the Adams bundle: washer.m (names) + washer.a .b .c .d
# error_budget 5e-2 gives order 35 with a measured H-inf error of 2.3e-3, about 1 % of
# sigma_1 = 0.229 (a lower bound of the full model's H-inf norm).
reduce: {method: bfsr, error_budget: 5.0e-2}
discretize: {sample_time: 2.0e-4, method: zoh}
emit:
  name: WasherMultibody
  namespace: rig::washer
  scalar: double
  realization: modal
  dir: generated
