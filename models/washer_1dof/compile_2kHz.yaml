# The paper's 1-DOF washer (README.md) for a 2 kHz rig loop: as compile.yaml (5 kHz), at the
# other rates rtmor-rig-demo runs (each class has its rate as a compile-time constant).
model: washer_1dof
inputs: [strut_force]
outputs: [tub_disp]
discretize: {sample_time: 5.0e-4, method: zoh}
emit:
  name: Washer1Dof2kHz
  namespace: rig::washer
  scalar: double
  realization: modal
  dir: generated
