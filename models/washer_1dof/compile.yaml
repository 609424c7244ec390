# The paper's 1-DOF washer (README.md) for a 5 kHz rig loop: no reduction (2 states), zoh.
model: washer_1dof                 # the Adams bundle: washer_1dof.m (names) + .a .b .c .d
inputs: [strut_force]
outputs: [tub_disp]
discretize: {sample_time: 2.0e-4, method: zoh}
emit:
  name: Washer1Dof
  namespace: rig::washer
  scalar: double
  realization: modal
  dir: generated
