# The seed 000 campaign run and the feature selection sweep (ehsa::campaign::CampaignConfig and
# SelectionConfig; include/ehsa/campaign/settings.hpp). Read by ehsa-campaign
# (--campaign-config FILE; its command-line options override single keys); compiled into the
# binaries as <builtin>/campaign.yaml. Every key is required. The lives are in life.yaml, the
# BIT in bit.yaml, the engine's other settings in engine.yaml.

degraded_histories: 10            # valid [0, 1000]
healthy_histories: 10             # false-alarm histories; valid [0, 1000]
seed: 1                           # campaign seed; valid [0, 4294967295]
threshold_samples: 16             # BITs at the failure leakage for the feature threshold; valid [3, 100000]

# Detector: the seeds' 95 % level alarms on about half of healthy 300-feature histories with a
# latching alarm (detect/ tests and h1's sweep); 99.9 % with 3-of-3 persistence keeps that
# near 4 % at a mean delay of ~57 features after a 1-sd step.
detector_confidence: 0.999        # valid [0.5, 0.999999]
persistence_k: 3                  # the alarm condition in k of the last n features; valid [1, 64], <= persistence_n
persistence_n: 3                  # valid [1, 64]
particles: 1000                   # particle count; valid [10, 1000]
# Particle-filter tuning, chosen on 6 histories of seed 1 (ehsa-campaign run --histories 6
# --healthy 0 with --x-noise/--rate-noise/--adapt): an indicator noise of 5e-4 lets the
# particle set collapse onto one trajectory (RA at lambda 60 %), 1e-2 with innovation
# adaptation keeps it alive (69 %); 2e-2 is too loose.
# Relative to the failure indicator since the geometric null region of the valve (the BIT
# feature's healthy level rose 5x, its failure indicator fell from 2.48 to 0.35): 4.0e-3 is the
# former 1e-2 over the former failure indicator, the same filter behaviour in relative terms.
indicator_noise_rel_sd_per_sqrt_h: 4.0e-3  # process noise on the indicator, per failure indicator (1/sqrt(h)); valid [0, 1]
growth_noise_sd_per_sqrt_h: 1.0e-4     # random walk of the growth rate (1/(h sqrt(h))); valid [0, 1]
adapt_process_noise: true         # innovation-based process-noise adaptation
# The BIT feature goes as 1 / supply pressure (the valve's null pressure sensitivity is
# proportional to it), so a supply scatter of 2.5 % per flight is 2.5 % of feature scatter, more
# than oil temperature and sensor noise leave after their compensation. true: the threshold
# sweep identifies the supply exponents with the temperature ones, and the engine reads the
# window's mean supply pressure from the legacy supply transducer.
supply_compensation: true

# Prognostic metrics (Saxena 2008).
metrics:
  alpha_lambda_alpha: 0.2         # alpha-lambda accuracy band; valid [0.001, 1]
  lambda: 0.5                     # t_lambda = t_P + lambda (t_EoL - t_P); valid [0, 1]
  beta: 0.5                       # probability mass required inside a band; valid [0, 1]
  horizon_alpha: 0.1              # prognostic-horizon band r* +/- alpha t_EoL (constant band, first entry); valid [0.001, 1]

# ehsa-campaign select-features: leakage from the plant's healthy k1 to the failure k1,
# log-spaced, and environment draws from life.yaml's environment range.
select_features:
  levels: 6                       # leakage levels; valid [3, 50]
  repeats: 6                      # environment draws per level; valid [2, 100]
  seed: 1                         # valid [0, 4294967295]
