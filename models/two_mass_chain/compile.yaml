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
# rtmor compare (docs/spec.md). Measured with rtmor 0.1.0: no reduction (hinf_relative and
# dc_gain_relative are round-off, limit 1e-9); the 10 kHz zoh against the exact responses to the
# interpolated chirp and noise: time_peak_relative 1.3e-3, limit 5e-3; magnitude_relative
# 9.8e-6, limit 1e-4; phase 0.44 deg, limit 1 deg. The float header deviates from the double
# recursion by 1.47e-4 of the peak (emitted_relative, the step; the precision analysis printed
# in the header says the same), limit emit.precision_tolerance = 1e-3.
verify:
  signals: [step, impulse, chirp, noise]
  duration: 2.0
  band_hz: [0.1, 100]
  tolerances: {hinf_relative: 1.0e-9, time_peak_relative: 5.0e-3, magnitude_relative: 1.0e-4,
               phase_deg: 1.0, dc_gain_relative: 1.0e-9}
