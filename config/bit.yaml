# The leakage BIT stimulus (ehsa::sim::BitConfig, include/ehsa/sim/bit.hpp): closed-loop
# approach to just short of the extend stop, a dwell, then pressure control against the stop at
# falling differential-pressure levels, and a closed-loop return to null. Read by ehsa-campaign
# and ehsa-hil (--bit-config FILE); compiled into the binaries as <builtin>/bit.yaml, which is
# what they use without the option. Every key is required; each line gives the key's unit and
# valid range (ehsa::sim::bit_field_table). config/README.md says which file holds what.

approach_s: 0.5                 # closed-loop move from the current position (s); valid [0.001, 60]
hold_position_m: 0.0245         # command near the +25 mm extend stop (m); valid [-0.1, 0.1]
dwell_s: 0.3                    # closed-loop dwell before pressure control (s); valid [0, 60]
# Falling levels only: the first is reached from below, then every step is downwards, so the
# spool hysteresis is on one branch (a rising-and-falling sweep mixes two branches).
dp_levels_pa: [12.0e6, 8.0e6, 4.0e6]  # pressure levels, in order (Pa); each valid [1e5, 5e7], at least two
level_s: 1.0                    # time per level (s): the pressure loop and the 5 Hz conditioning settle in ~0.4 s; valid [0.001, 60]
settle_fraction: 0.6            # share of each level discarded as transient; valid [0, 0.99]
pi_ki_a_per_pa_s: 3.0e-10       # pressure loop integral gain (A/(Pa s)); valid [1e-15, 1e-6]
pi_kp_a_per_pa: 2.0e-11         # pressure loop proportional gain (A/Pa); valid [0, 1e-8]
return_s: 0.3                   # closed-loop return to null at the end (s); valid [0.001, 60]
min_oil_temp_k: 283.15          # cold lockout: no BIT below 10 C, the valve and pressure loop are too slow in thick oil (K); valid [200, 450]
