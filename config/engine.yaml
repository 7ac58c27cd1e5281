# The PHM engine's settings for the internal-leakage chain (ehsa::sim::EngineSettings,
# include/ehsa/sim/engine_config.hpp, which maps each key onto engine::EngineConfig). Read by
# ehsa-campaign and ehsa-hil (--engine-config FILE); compiled into the binaries as
# <builtin>/engine.yaml. Every key is required. Not here, because it is derived at run time:
# the feature's pressure window and settle time (from bit.yaml's levels and phases), the
# failure threshold, temperature exponent and noise growth (the failure mapping), the detector
# baseline (the life), the filter seed (the run). Every other EngineConfig field keeps
# engine::default_engine_config()'s value.

# The BIT feature front end, the same for every use of the leakage BIT.
feature:
  regression: spool_on_pressure   # fit x_s on dP: the spool opening per unit pressure, 1/K_p, rises with leakage (also pressure_on_spool, spool_on_pressure_and_speed)
  spool_band_m: 1.0e-3            # the pressure levels set the spool: no window on it (m); valid [1e-7, 0.01]
  max_rod_speed_m_s: 2.0e-3       # rod on the stop: faster samples are skipped (m/s); valid [1e-6, 1]
  min_samples: 200                # fewer accepted samples give no feature; valid [3, 1e6]
  max_dp_rate_pa_s: 1.0e6         # settled samples only: |dP rate| after the 5 Hz low-pass (Pa/s); valid [1, 1e12]
  dp_margin_of_lowest_level: 0.375  # dP window = [lowest - m lowest, highest + m lowest]: half a level step of the 12/8/4 MPa levels, so the settled samples are inside and the start-up from 0 Pa and the release are outside; valid [0, 0.99]
  min_dp_spread_of_level_span: 0.25  # required sd of dP in the fit, as a share of highest - lowest level; valid [0.001, 1]
checks:
  pos:
    stuck_frames: 50              # rod LVDT stuck-at (off in the engine's defaults, whose synthetic frames hold the rod still): the plant's noisy LVDT repeats a value at most 5 samples in a row over healthy BITs (tests/engine/test_engine_plant_bit.cpp); 0 = off; valid [0, 1e6]
detector:
  direction: rising               # spool per pressure rises with leakage; one of rising, falling, two_sided
  cusum:                          # Page's CUSUM beside the exceedance test (detect/detector.hpp)
    enabled: false                # off: the exceedance test alone (the reference results)
    drift: 0.5                    # reference value k, half the step to detect (baseline sd); valid [0, 10]
    threshold: 4.3                # decision interval h (baseline sd): the exceedance test's healthy false-alarm rate at k 0.5 (tests/detect); valid [0.001, 1e6]
sensor_check:                     # dP transducer zero from the BIT's approach and return (engine/sensor_check.hpp)
  enabled: true                   # on: a BIT whose dP zero moved is flagged and not read as leakage. Tuning seeds 101-105 (100 histories, no sensor fault): results identical to off, no BIT flagged; report seeds 1-5 with a +/-1 MPa offset in each of 50 healthy histories: 0 leakage alarms (17 with it off), 50 flagged (EVALUATION.md)
  baseline_bits: 10               # BITs whose zero estimate forms the reference; valid [1, 1000]
  limit_pa: 25000                 # flag a BIT whose estimate moved by more than this: 0.05 % of the 50 MPa span, 2.6x the largest healthy shift (tests/engine/test_dp_zero_plant.cpp) (Pa); valid [1, 1e9]

# The life-history campaign (ehsa-campaign run).
campaign:
  growth_form: exponential        # fault indicator growth law; one of exponential, power_law, linear, shape (the shape estimated with the state: EVALUATION.md); clogging (a filter's clogging ratio, PhmClogEngine) parses but the campaign refuses it
  growth_rate_prior_mean_per_h: 0.0  # prior mean of the growth rate (1/h); valid [-1, 1]
  growth_rate_prior_sd_per_h: 0.02   # broad: the filter learns the rate (1/h); valid [0, 1]
  prediction_dt_h: 5.0            # prediction step (h); valid [0.001, 1e4]
  horizon_steps: 300              # prediction horizon, 1500 h; valid [1, 512]
  prediction_grid:                # the step scaled to the remaining life (engine::ChainConfig)
    # Off: on tuning seeds 101-105 of the wide generator, span 3 gave RA 60.3 % against 61.3 %
    # with the fixed 5 h step (70 % against 74 % on the 5 lives under 200 h): the early bias is
    # the growth model's, not the grid's (apps/ehsa-campaign/EVALUATION.md).
    span_factor: 0.0              # horizon = span_factor last medians, the RUL's resolution 1/K of it (0: the fixed step); valid [0, 100], 0 or >= 1.5
    dt_min_h: 0.25                # finest step (h): a quarter of the shortest flight; valid [0.001, 1e4], <= prediction_dt_h
    dt_max_h: 10.0                # coarsest step (h): a 3000 h horizon, twice the longest life; valid [0.001, 1e4], >= prediction_dt_h
  prediction_budget: 50000        # particle-steps of prediction per engine step; valid [1, 1e9]
  shape:                          # growth_form shape only (prognosis/shape_growth_model.hpp); values from the numpy prototype on tuning seeds 101-105 (tools/prognosis)
    prior_mean: 0.7               # b0 = d ln r / d ln x: between a power law (0.33-0.67) and exponential (1); valid [-1, 1.3]
    prior_sd: 0.5                 # wide: linear (0) to exponential (1) within 1.4 sd; valid [0, 2]
    noise_sd_per_sqrt_h: 0.002    # random walk of b (1/sqrt(h)): 0.03 over 200 h; valid [0, 1]
    rate_prior_rel_per_h: 0.05    # prior median of r / x at detection (1/h): the indicator doubles in about 20 h at that rate, a 7 % to 100 % rise in about 300 h; valid [1e-6, 10]
    rate_prior_log_sd: 1.5        # a factor 4.5 either way at 1 sd; valid [0, 10]
    log_rate_noise_sd_per_sqrt_h: 0.001  # random walk of ln r (1/sqrt(h)); valid [0, 1]
    indicator_noise_rel_sd_per_sqrt_h: 1.14e-3  # process noise on x, per failure indicator (1/sqrt(h)); valid [0, 1]
  rul_summary:
    histogram_bin_width_h: 50.0   # RUL histogram bin (h); valid [0.001, 1e5]
    histogram_bins: 30            # valid [1, 64]

# The HIL life (ehsa-hil); its prediction step is the life's flight length (hil.yaml).
hil:
  detector:
    window: 10                    # binomial test window (features); valid [1, 256]
  growth_rate_prior_mean_per_h: 0.0  # (1/h); valid [-1, 1]
  growth_rate_prior_sd_per_h: 0.05   # (1/h); valid [0, 1]
  indicator_noise_sd_per_sqrt_h: 1.0e-3  # process noise on the indicator (1/sqrt(h)); valid [0, 1]
  growth_noise_sd_per_sqrt_h: 1.0e-3     # random walk of the growth rate (1/(h sqrt(h))); valid [0, 1]
  horizon_steps: 400              # prediction horizon in flights; valid [1, 512]
  prediction_budget: 20000        # particle-steps of prediction per engine step; valid [1, 1e9]
  rul_summary:
    histogram_bin_width_flights: 4.0  # RUL histogram bin in flights; valid [0.001, 1e4]
    histogram_bins: 50            # valid [1, 64]
