# Reference parameter set of the EHSA plant (ehsa::plant::EhsaParams). Loaded by
# ehsa::sim::load_params_* and compiled into the binaries as <builtin>/ehsa_reference.yaml, so
# the apps run with no arguments on exactly these values; a test checks that loading this file
# gives exactly the default-constructed EhsaParams (include/ehsa/plant/ehsa/params.hpp).
#
# Every key is required and must be a path of ehsa::plant::visit_params; values are SI with the
# unit in the key suffix and in the comment. Comments: meaning (unit) [tag] source, with the tags
# of PHYSICS.md: [S] published source, [R] textbook value, [E] engineering estimate, [D] derived.
# The valid range of each value is enforced on load (see visit_params; out-of-range = error).
# Override single values on the command line: ehsa-sim --param leakage.k1_m3_s_pa=2e-13

fluid:
  type: MIL-PRF-5606                       # one of MIL-PRF-5606, MIL-PRF-83282 [S]; hydraulic fluid; PHYSICS.md "Hydraulic fluid"
  air_content: 0.001                       # entrained air volume fraction R at air_ref_pressure (-) [E]; PHYSICS.md entrained air: R = 0.1 % gives 0.89 GPa at 5 bar; valid [0, 0.2]
  air_ref_pressure_pa: 1e5                 # pressure at which R is given (Pa) [R]; valid [10000, 1e6]
  polytropic_index: 1.4                    # air compression exponent n (-) [R]; PHYSICS.md: n = 1.4 (adiabatic); valid [1, 1.4]
  bulk_modulus_ref_pa: 1.45e9              # liquid bulk modulus b0 at ref temperature, p = 0 (Pa) [E]; PHYSICS.md: b0 1.4-1.5 GPa at 40 C; valid [5e8, 3e9]
  bulk_modulus_pressure_coef: 8            # K' in beta_l = (b0 + K' p) exp(-lambda dT) (-) [E]; PHYSICS.md: K' 5-11; valid [0, 15]
  bulk_modulus_temp_coef_1_k: 0.006        # lambda (1/K) [E]; PHYSICS.md: lambda 0.005-0.007 1/K; valid [0, 0.02]
  bulk_modulus_ref_temp_k: 313.15          # T0 of the bulk-modulus law (K) [E]; valid [200, 450]
  wall_bulk_modulus_pa: 5e10               # cylinder/hose wall compliance as a modulus (Pa) [E]; valid [1e9, 1e15]
  thermal_expansion_1_k: 8e-4              # a_T in rho = rho0 [1 - a_T (T - T0) + p / beta_l] (1/K) [E]; PHYSICS.md: 7-9e-4 1/K; valid [0, 0.002]
  min_pressure_pa: 10000                   # smooth floor of the pressure used in the air law (Pa) [E]; valid [100, 1e5]

servovalve:
  rated_current_a: 0.01                    # rated current (A) [E]; PHYSICS.md: 10 mA (coil 200-1000 ohm); valid [0.001, 0.2]
  current_time_constant_s: 2e-4            # coil + current-amplifier lag L/R (s) [E]; valid [1e-5, 0.01]
  null_bias_a: 1e-4                        # null bias as equivalent current (A), 1 % [E]; PHYSICS.md: bias up to 2-3 % of rated current; valid [-0.05, 0.05]
  null_shift_a_per_k: 1e-6                 # null shift with oil temperature from 40 C (A/K) [E]; valid [-0.001, 0.001]
  null_shift_a_per_pa: 1e-12               # null shift with supply pressure from 20.7 MPa (A/Pa) [E]; valid [-1e-9, 1e-9]
  torque_constant_n_m_a: 3.481             # K_t at magnet strength 1 (N m/A) [D: Q_R = 15 l/min at 7 MPa, 10 mA]; valid [0.01, 100]
  magnet_strength: 1                       # relative permanent-magnet strength (-) [E]; valid [0.1, 1.5]
  armature_stiffness_n_m_rad: 6            # K_a, armature pivot (flexure tube) stiffness (N m/rad) [E]; valid [0.01, 100]
  magnetic_spring_n_m_rad: 2.4             # K_m at magnet strength 1, negative spring (N m/rad) [E]; valid [0, 100]
  armature_inertia_kg_m2: 2e-7             # J of armature + flapper (kg m^2) [E]; valid [1e-9, 1e-4]
  armature_damping_n_m_s_rad: 0.001        # B, about 0.5 of critical (N m s/rad) [E]; valid [1e-6, 1]
  flapper_length_m: 0.008                  # r, pivot to nozzle (m) [E]; valid [0.001, 0.05]
  wire_length_m: 0.012                     # b, nozzle to spool (feedback wire) (m) [E]; valid [0.001, 0.05]
  wire_stiffness_n_m: 4500                 # K_w, feedback-wire stiffness at the ball (N/m) [E]; valid [0, 1e5]
  feedback_backlash_m: 0                   # free play of the wire's ball in the spool slot, total (m) [E]; 0 healthy, a worn or cracked connection > 0; valid [0, 5e-5]
  flapper_contact_stiffness_n_m: 1e6       # flapper on nozzle stop (N/m) [E]; valid [0, 1e9]
  nozzle_diameter_m: 2e-4                  # D_n (m) [E]; valid [5e-5, 0.002]
  flapper_null_gap_m: 4e-5                 # x_f0 (m) [E]; valid [5e-6, 2e-4]
  nozzle_cd: 0.6                           # C_df (-) [R]; Merritt 1967 ch. 4; valid [0.1, 1]
  inlet_orifice_diameter_m: 1.549e-4       # D_o (m) [D: C_do A_o = C_df pi D_n x_f0, bridge at p_s/2]; valid [2e-5, 0.002]
  inlet_orifice_cd: 0.8                    # C_do (-) [R]; valid [0.1, 1]
  pilot_volume_m3: 1e-7                    # each spool-end volume (m^3) [E]; valid [1e-9, 1e-5]
  spool_diameter_m: 0.004                  # spool end (pilot) area from this diameter (m) [E]; valid [0.001, 0.05]
  spool_mass_kg: 0.005                     # m_s (kg) [E]; valid [1e-4, 1]
  spool_viscous_n_s_m: 2                   # B_s (N s/m) [E]; valid [0, 1000]
  spool_coulomb_n: 0.2                     # spool friction (N) [E]; valid [0, 100]
  spool_friction_velocity_m_s: 0.001       # width of the smooth sign (m/s) [E]; valid [1e-6, 1]
  area_gradient_m: 0.01257                 # w, full annulus of the 4 mm spool (m) [E]; with orifice_cd gives Q_R = 15 l/min at 7 MPa (PHYSICS.md) at rated opening; valid [1e-4, 0.2]
  orifice_cd: 0.61                         # main-stage discharge coefficient (-) [R]; sharp-edged orifice, Merritt 1967 ch. 2; valid [0.1, 1]
  radial_clearance_m: 6e-6                 # spool/sleeve radial clearance c_r (m) [E]; with the overlap: the loop meets PHYSICS.md's stability criterion without friction up to Kv = 35 (tests/plant/test_ehsa_stability.cpp); valid [1e-8, 1e-4]
  underlap_m: -4e-6                        # land underlap u at null, < 0 overlap, 0 critical centre (m) [E]; a near-critical centre: 4 um of overlap, within the clearance; valid [-1e-4, 1e-4]
  flow_force_coef: 0.43                    # 2 Cd Cv cos(69 deg) (Merritt eq. 5-66) (-) [R]; Merritt 1967 eq. 5-66; valid [0, 1]

actuator:
  area_1_m2: 0.003                         # piston area, chamber 1 (extend) (m^2) [E]; PHYSICS.md: 30 cm^2 (bore 70 mm, rod 35 mm: 28.9 cm^2); valid [1e-5, 0.1]
  area_2_m2: 0.003                         # piston area, chamber 2 (m^2) [E]; PHYSICS.md: 30 cm^2; valid [1e-5, 0.1]
  stroke_m: 0.05                           # full stroke, +/- stroke/2 about centre (m) [E]; PHYSICS.md: +/-25 mm; valid [0.001, 2]
  dead_volume_1_m3: 3e-5                   # dead volume chamber 1 (m^3) [E]; PHYSICS.md: 20-40 cm^3 per chamber; valid [1e-7, 0.01]
  dead_volume_2_m3: 3e-5                   # dead volume chamber 2 (m^3) [E]; PHYSICS.md: 20-40 cm^3 per chamber; valid [1e-7, 0.01]

leakage:
  k1_m3_s_pa: 4e-15                        # laminar internal leakage, seed 000 eq. (1) (m^3/(s Pa)) [E]; PHYSICS.md: healthy 4e-15 (about 5 cm^3/min at 20.7 MPa); failed 2e-13 to 4e-13; valid [0, 1e-10]
  k2_m3_s_sqrtpa: 0                        # orifice internal leakage, eq. (1) (m^3/(s Pa^0.5)) [E]; PHYSICS.md: k2 = 0 healthy; valid [0, 1e-6]
  k2_transition_pa: 1e5                    # dp0 of the smooth square root (Pa) [E]; valid [1, 1e6]

friction:
  seal_breakaway_n: 200                    # F0 (N) [E]; PHYSICS.md: F0 100-300 N; valid [0, 1e5]
  seal_pressure_coef_n_pa: 2.5e-5          # c_p, 2.5 N/bar (N/Pa) [E]; PHYSICS.md: c_p 1-4 N/bar per seal; valid [0, 0.001]
  seal_velocity_m_s: 0.001                 # width of the smooth sign (m/s) [E]; valid [1e-6, 1]
  viscous_n_s_m: 3000                      # viscous friction (N s/m) [E]; PHYSICS.md: 1-5 kN s/m; valid [0, 1e6]

mechanics:
  case_mass_kg: 10                         # actuator body (kg) [E]; valid [0.1, 10000]
  rod_mass_kg: 5                           # piston + rod (kg) [E]; PHYSICS.md: piston + rod 5 kg; valid [0.01, 10000]
  load_mass_kg: 1000                       # surface inertia at the rod (kg) [E]; PHYSICS.md: 200-2000 kg equivalent; valid [0.01, 1e6]
  mount_stiffness_n_m: 1e8                 # mounting compliance (N/m) [E]; PHYSICS.md: 1e8 N/m; valid [1e5, 1e13]
  mount_damping_n_s_m: 3000                # (N s/m) [E]; valid [0, 1e8]
  rod_end_stiffness_n_m: 3e8               # rod-end compliance (N/m) [E]; PHYSICS.md: 3e8 N/m; valid [1e5, 1e13]
  rod_end_damping_n_s_m: 3000              # (N s/m) [E]; valid [0, 1e8]
  load_stiffness_n_m: 0                    # surface spring to structure (N/m) [E]; valid [0, 1e10]
  load_damping_n_s_m: 0                    # surface damping to structure (N s/m) [E]; valid [0, 1e8]
  stop_stiffness_n_m: 1e9                  # end stops (N/m) [E]; valid [1e5, 1e12]
  stop_damping_n_s_m: 1e5                  # end stops, while in contact (N s/m) [E]; valid [0, 1e8]
  initial_position_m: 0                    # rod position relative to case at t = 0 (m) [E]; valid [-1, 1]

load:
  aero_enabled: true                       # hinge moment when airborne [E]
  surface_area_m2: 2                       # S (m^2) [E]; valid [0, 100]
  surface_chord_m: 0.5                     # c (m) [E]; valid [0, 20]
  horn_radius_m: 0.1                       # r: rod force = H / r, delta = x / r (m) [E]; valid [0.005, 2]
  ch0: 0                                   # C_h0 (-) [E]; valid [-1, 1]
  ch_alpha_1_rad: -0.3                     # C_h_alpha (1/rad) [E]; valid [-5, 5]
  ch_delta_1_rad: -0.6                     # C_h_delta (1/rad) [E]; valid [-5, 5]
  alpha_rad: 0.05                          # angle of attack at the surface (rad) [E]; valid [-0.5, 0.5]
  gusts_enabled: true                      # Dryden vertical gust (MIL-F-8785C) [E]; Dryden model, MIL-F-8785C
  wind_20ft_m_s: 15.4333                   # W20, 30 kt = medium turbulence (m/s) [S]; MIL-F-8785C: W20 = 30 kt, medium turbulence; valid [0, 50]

controller:
  sample_period_s: 0.001                   # position loop, sensors and plant step (s) [E]; PHYSICS.md: loop sampled 1-2 kHz; valid [1e-5, 0.02]
  kv_1_s: 25                               # loop velocity gain Kv (1/s) [E]; PHYSICS.md: Kv 20-35 1/s; valid [0, 200]
  design_velocity_gain_m_s_a: 12.9         # no-load rod speed per amp of the reference valve (m/(s A)) [D: model, 129 mm/s at 10 mA]; PHYSICS.md: no-load rate about 142 mm/s at 10 mA; valid [0.001, 10000]
  current_limit_a: 0.01                    # current command limit (A) [E]; valid [1e-4, 0.2]
  feedforward: 0                           # velocity feed-forward fraction of cmd rate (-) [E]; valid [0, 1.5]

sensors:
  rod_lvdt:
    bandwidth_hz: 300                      # demodulation low-pass natural frequency (Hz) [E]; PHYSICS.md: demodulation low-pass 200-500 Hz; valid [1, 1e5]
    damping: 0.7                           # its damping ratio (-) [E]; valid [0.1, 2]
    noise_sd_m: 1e-5                       # rms noise (channel unit) [E] (m); PHYSICS.md: 5-20 um rms; valid [0, 4]
    range_min_m: -0.03                     # ADC range (channel unit) [E] (m); valid [-2, 2]
    range_max_m: 0.03                      # [E] (m); valid [-2, 2]
    adc_bits: 14                           # ADC resolution (bits) [E] (bit); PHYSICS.md: 14-16 bit ADC; valid [8, 24]
  spool_lvdt:
    bandwidth_hz: 500                      # demodulation low-pass natural frequency (Hz) [E]; PHYSICS.md: demodulation low-pass 200-500 Hz; valid [1, 1e5]
    damping: 0.7                           # its damping ratio (-) [E]; valid [0.1, 2]
    noise_sd_m: 5e-7                       # rms noise (channel unit) [E] (m); valid [0, 0.02]
    range_min_m: -6e-4                     # ADC range (channel unit) [E] (m); valid [-0.01, 0.01]
    range_max_m: 6e-4                      # [E] (m); valid [-0.01, 0.01]
    adc_bits: 14                           # ADC resolution (bits) [E] (bit); valid [8, 24]
  dp:
    noise_sd_pa: 20000                     # rms noise (channel unit) [E] (Pa); valid [0, 2e8]
    range_min_pa: -2.5e7                   # ADC range (channel unit) [E] (Pa); valid [-1e8, 1e8]
    range_max_pa: 2.5e7                    # [E] (Pa); valid [-1e8, 1e8]
    adc_bits: 14                           # ADC resolution (bits) [E] (bit); valid [8, 24]
  chamber_pressure:
    noise_sd_pa: 20000                     # rms noise (channel unit) [E] (Pa); valid [0, 1.01e8]
    range_min_pa: 0                        # ADC range (channel unit) [E] (Pa); valid [-1e6, 1e8]
    range_max_pa: 3.5e7                    # [E] (Pa); valid [-1e6, 1e8]
    adc_bits: 14                           # ADC resolution (bits) [E] (bit); valid [8, 24]
  chamber_pressures_fitted: false          # p1/p2 transducers present (valid bits) [E]
  dp_offset_pa: 0                          # dP transducer zero offset, a sensor fault (Pa) [E]; 0 healthy; valid [-1e7, 1e7]
  current:
    noise_sd_a: 2e-5                       # rms noise (channel unit) [E] (A); valid [0, 2]
    range_min_a: -0.02                     # ADC range (channel unit) [E] (A); valid [-1, 1]
    range_max_a: 0.02                      # [E] (A); valid [-1, 1]
    adc_bits: 12                           # ADC resolution (bits) [E] (bit); valid [8, 24]
  oil_temp:
    noise_sd_k: 0.2                        # rms noise (channel unit) [E] (K); valid [0, 350]
    range_min_k: 200                       # ADC range (channel unit) [E] (K); valid [150, 500]
    range_max_k: 450                       # [E] (K); valid [150, 500]
    adc_bits: 12                           # ADC resolution (bits) [E] (bit); valid [8, 24]
  supply:
    noise_sd_pa: 50000                     # rms noise (channel unit) [E] (Pa); valid [0, 1.01e8]
    range_min_pa: 0                        # ADC range (channel unit) [E] (Pa); valid [-1e6, 1e8]
    range_max_pa: 3.5e7                    # [E] (Pa); valid [-1e6, 1e8]
    adc_bits: 12                           # ADC resolution (bits) [E] (bit); valid [8, 24]

integrator:
  rel_tol: 0.001                           # CVODE relative tolerance (-) [E]; valid [1e-10, 0.01]
  abs_tol_fraction: 0.001                  # absolute tolerance as a fraction of each state's scale (-) [E]; valid [1e-12, 0.01]
  max_order: 2                             # BDF order limit (1-5) [E]; valid [1, 5]
  max_steps_per_sample: 500                # CVodeSetMaxNumSteps per sample (bounded cost) [E]; valid [1, 1e6]
  max_step_s: 5e-4                         # CVodeSetMaxStep, 0 = no limit (s) [E]; two steps per sample keep BDF2's damping of the 38 Hz mode within 10 % (tests/plant/test_ehsa_stability.cpp); valid [0, 1e300]
  analytic_jacobian: true                  # false: CVODE difference quotients [E]
  stability_limit_detection: false         # CVodeSetStabLimDet: BDF order >= 3 vs lightly damped modes [E]
  lsetup_gamma_tolerance: 0.3              # CVodeSetDeltaGammaMaxLSetup: relative gamma change before a new LU (-) [E]; valid [0.01, 0.9]
  linear_solver: eigen-dense               # one of eigen-dense, sundials-dense [E]
