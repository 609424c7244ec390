# The paper's 1-DOF washer (README.md) for a 1 kHz rig loop: as compile.yaml (5 kHz), at the
# other rates rtmor-rig-demo runs (each class has its rate as a compile-time constant).
model: washer_1dof
inputs: [strut_force]
outputs: [tub_disp]
discretize: {sample_time: 1.0e-3, method: zoh}
emit:
  name: Washer1Dof1kHz
  namespace: rig::washer
  scalar: double
  realization: modal
  dir: generated
