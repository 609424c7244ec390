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
# rtmor compare (docs/spec.md). Measured with rtmor 0.1.0 (`rtmor compare compile.yaml`): there
# is no reduction, so full and reduced are the same model (hinf_relative, dc_gain_relative 0);
# what is checked is the 5 kHz zoh and the emitted header. zoh is exact for the step and the
# impulse (error 0); against the exact responses to the linearly interpolated chirp and noise
# its half-period lag gives time_peak_relative 1.6e-3 (chirp) and 1.9e-3 (noise), limit 5e-3
# (2.6x); magnitude_relative 3.3e-6 below 100 Hz, limit 1e-4; phase 0.25 deg, limit 1 deg.
# hinf_relative and dc_gain_relative are round-off without a reduction: limit 1e-9, so that a
# spec change that reduces this model must set its own limits. The double header reproduces
# the discrete model to 5.6e-13 (emitted_relative; limit: emit.precision_tolerance, 1e-3).
verify:
  signals: [step, impulse, chirp, noise]
  duration: 2.0
  band_hz: [0.1, 100]
  tolerances: {hinf_relative: 1.0e-9, time_peak_relative: 5.0e-3, magnitude_relative: 1.0e-4,
               phase_deg: 1.0, dc_gain_relative: 1.0e-9}
