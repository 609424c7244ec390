# The multi-DOF front-loader on its feet (../README.md), reduced for a 5 kHz rig loop.
model: washer                      # the Adams bundle: washer.m (names) + washer.a .b .c .d
reduce: {method: bfsr, error_budget: 2.0e-6}
discretize: {sample_time: 2.0e-4, method: zoh}
emit:
  name: WasherMultibody
  namespace: rig::washer
  scalar: double
  realization: modal
  dir: generated
