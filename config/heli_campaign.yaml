# Seed 001's helicopter campaign (ehsa::campaign::HeliCampaignConfig; include/ehsa/campaign/
# heli_settings.hpp). Read by `ehsa-campaign heli` (--settings FILE, --setting key=value; its
# command-line options override single keys); compiled into the binaries as
# <builtin>/heli_campaign.yaml. Every key is required. The plant is config/heli_reference.yaml.
# Source tags as HELICOPTER.md's: [S] the seed, [E] an estimate, [D] derived; the numbers that
# were tuned name the seed that tuned them (README, seed 001 section).

histories:
  degraded: 10                     # filter lives from a new element to c_eol; valid [0, 1000]
  healthy: 10                      # lives with every wear at 0, for false alarms; valid [0, 1000]
  seed: 1                          # campaign seed; valid [0, 4294967295]
  accelerated_every: 2             # degraded history i is accelerated when i % this == 0 (0: none); valid [0, 1000]
  acceleration: 10                 # wear multiplier of the accelerated histories [E] HELICOPTER.md 3.7: x10-x50; valid [1, 1000]
  max_fh: 1500                     # a degraded history not failed by then stops (FH); valid [0.001, 1e5]
  healthy_fh: 150                  # length of a healthy history (FH); valid [0.001, 1e5]
  # Per-history draws (HELICOPTER.md 3.7 step 1), each on the history's own stream.
  pump_wear_log_sd: 0.3            # sd of ln(pump wear coefficient factor) [E]; valid [0, 2]
  capacity_spread: 0.1             # HP element dirt capacity factor uniform in 1 +/- this [E]; valid [0, 0.89]
  seal_wear_rel_sd: 0.2            # seal wear coefficient factor, normal around 1, clipped at 0 [E] [S sec. 5.1: Gaussian]; valid [0, 2]

failure:
  c_eol: 0.9                       # clogging ratio at end of life: 70 psid at 30 l/min and 40 C with n = 1 [E] HELICOPTER.md 3.3, 7; valid [0.01, 0.99]
  hazard_c_lower: 0.883            # hazard zone, the 60 psid clogging [D] HELICOPTER.md 4.4; valid [0.01, 0.99], <= c_eol
  hazard_c_upper: 0.913            # the 80 psid clogging [D]; valid [0.01, 0.99], >= c_eol

windows:
  window_s: 2                      # fast-plant window per flight (s) [E] HELICOPTER.md 3.7 step 3; valid [0.5, 600]
  settle_s: 0.5                    # samples ignored at a window's start: the rod-speed derivatives' start-up (s) [E]; valid [0, 600], < window_s
  baseline_windows: 100            # the detector's baseline on a new element [S sec. 6.1]; valid [2, 1000]
  segment: 2                       # reference pool entry every window flies (0 hover, 1 cruise, 2 the manoeuvre's turn, -1 the drawn one); chosen on tuning seed 101; valid [-1, 2]
  broadband_scale: 0               # factor on the broadband airframe motion in the windows (it rings the rod-end modes, costs x3 in plant time, leaves the filter dP unchanged); valid [0, 10]

features:
  min_flow_m3_s: 0.00013333333333333334  # gate on the conditioned flow, 8 l/min [E], chosen on tuning seed 101; valid [0, 0.01]
  turbulent_correction: true       # remove the clean element's turbulent drop (its data sheet's b rho)
  fluid_laws: true                 # refer to 40 C with the fluid's Walther law and density (dynamic viscosity of eq. 19)
  tare_temperature: true           # F_fo2's tare follows the oil, measured at rest at 40 C and 0 C

detector:
  min_relative_sd_01: 0.005        # repeatability floor of the baseline's spread, solution 01: 2.5 x the between-flight scatter on tuning seed 101's healthy histories; valid [0, 1]
  min_relative_sd_02: 0.016        # the same, solution 02; valid [0, 1]

prognosis:
  growth_form: clogging            # clogging (the clogging ratio and its rate through h(c), HELICOPTER.md 4.4), exponential, power_law or linear (the indicator's growth)
  particles: 1000                  # per chain; valid [10, 1000]
  growth_rate_prior_sd: 0.1        # (1/h): the accelerated lives grow at ~0.1/h [E]; valid [1e-9, 10]
  growth_noise_sd_per_sqrt_h: 0.002  # rate random walk (1/h per sqrt(h)) [E]; valid [0, 10]
  measurement_sd_relative: 0.05    # measurement noise growth with the indicator [E]; valid [0, 10]
  prediction_dt_h: 2               # first prediction step (h), then scaled; valid [0.001, 1e4]
  horizon_steps: 300               # prediction steps; valid [1, 512]

metrics:                           # HELICOPTER.md 4.5
  alpha_lambda_alpha: 0.2          # alpha-lambda band; valid [0.001, 1]
  lambda: 0.5                      # t_lambda = t_P + lambda (t_EoL - t_P); valid [0, 1]
  beta: 0.5                        # probability mass required inside a band; valid [0.001, 1]
  horizon_alpha: 0.2               # PH band +/- alpha t_EoL; valid [0.001, 1]
