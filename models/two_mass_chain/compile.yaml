# Compile the two-mass chain for a 10 kHz rig loop (see README.md in this folder).
model: .
inputs: [force]
outputs: [x1, x2]
discretize: {sample_time: 1.0e-4, method: zoh}
emit:
  name: TwoMassChain
  namespace: rig::two_mass
  scalar: float
  realization: modal
  dir: generated
