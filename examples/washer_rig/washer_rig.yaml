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
# rtmor compare (docs/spec.md) over the band of the rig test, 0.5-50 Hz (tub modes 1.2-3.4 Hz up
# to twice the spin frequency). Measured with rtmor 0.1.0 on order 96 (discrete, 5 kHz):
# hinf_relative 4.4e-4 (the a-priori bound allows 9.6e-3); worst time_peak_relative 4.9e-2
# (strut_right_rate, impulse of the left strut); worst time_rms_relative 1.1e-2; worst
# magnitude_relative 0.13 and phase 6.8 deg, both on strut_right_rate/strut_right_tension near
# its anti-resonance, where |G| is small and a relative error is large. The limits are the
# bound for hinf_relative and about 2x the measured figures for the others.
verify:
  signals: [step, impulse, chirp, noise]
  duration: 2.0
  band_hz: [0.5, 50]
  tolerances: {hinf_relative: 1.0e-2, time_peak_relative: 0.1, magnitude_relative: 0.25}
