# The accelerated aircraft life of ehsa-hil (ehsa::hil::LifeConfig, include/ehsa/hil/life.hpp
# and settings.hpp): a fixed flight schedule, one leakage BIT after each flight, the leakage
# constant over the healthy flights and then growing geometrically to k1_end_m3_s_pa at the
# last flight. Read by ehsa-hil (--hil-config FILE; --flights, --healthy-flights and --seed
# override single keys); compiled into the binaries as <builtin>/hil.yaml. Every key is
# required. Not here: the healthy leakage (the plant file's leakage.k1_m3_s_pa), the failure
# leakage (config/life.yaml's failure definition), the BIT (bit.yaml), the engine (engine.yaml).

flights: 60                       # flights in the life; valid [2, 100000]
healthy_flights: 24               # first flights at the healthy leakage, the detector baseline; valid [0, 100000], below flights
flight_h: 5.0                     # usage per flight, also the prediction step (flight hours); valid [0.001, 1000]
k1_end_m3_s_pa: 4.0e-13           # leakage at the last flight, past the failure leakage (m^3/(s Pa)); valid [1e-18, 1e-10]
idle_s: 0.02                      # idle frames after each BIT, which close the engine's feature (s); valid [0.001, 600]
oil_temp_k: 313.15                # oil temperature during the BITs, 40 C (K); valid [200, 450]
supply_pa: 20.7e6                 # supply pressure during the BITs (Pa); valid [1e5, 5e7]
seed: 1                           # plant noise and particle-filter seed; valid [0, 4294967295]
threshold_samples: 16             # BITs at the failure leakage whose mean feature (and its standard error) is the failure threshold; valid [3, 100000]
