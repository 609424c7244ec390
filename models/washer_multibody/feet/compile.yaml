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
# rtmor compare (docs/spec.md), band 0.5-50 Hz: the tub modes (1.2-3.4 Hz) up to twice the
# spin frequency. Measured with rtmor 0.1.0 on order 35: hinf_relative 5.1e-3, limit 1e-2 (the
# figure the error budget above is chosen for). Per channel the order-35 model is much worse
# than that ratio suggests, because the norm is set by the lightly damped rate channels
# (|G| ~ 0.45 at 1.19 Hz, damping 0.12 %) while the elongations have a static gain of 1.8e-4 m/N,
# below the absolute H-inf error 2.3e-3: worst time_peak_relative 0.91 (strut_right_rate,
# step), 0.36 on an elongation (strut_left_elongation, step of the right strut);
# magnitude_relative 4.7 (strut_right_rate / strut_right_tension; the reduced rate has a
# nonzero static gain where the full one has none). The limits below are those figures with
# 1.5x headroom: they catch a model or reduction change that makes things worse, they are not
# an accuracy claim. The order is too low for per-channel time accuracy: scaling each output to
# unit peak gain before the truncation only halves the elongation errors at order 35, while
# order 60 brings every step error under 5 % and order 96 (examples/washer_rig, the rig's
# model) the worst time error to 4.9 %.
# The double header reproduces the discrete model to 4.3e-12 (emitted_relative).
verify:
  signals: [step, impulse, chirp, noise]
  duration: 2.0
  band_hz: [0.5, 50]
  tolerances: {hinf_relative: 1.0e-2, time_peak_relative: 1.4, magnitude_relative: 7.0}
