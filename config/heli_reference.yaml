# Reference parameter set of seed 001's helicopter hydraulic system (ehsa::plant::HeliParams,
# include/ehsa/plant/heli/params.hpp). Loaded by ehsa::sim::load_heli_params_* and compiled into
# the binaries as <builtin>/heli_reference.yaml; a test checks that loading this file gives
# exactly the default-constructed HeliParams. Two identical systems HS01/HS02 share these values.
#
# Every key is required and must be a path of ehsa::plant::visit_params(HeliParams); values are
# SI with the unit in the key suffix. Comments: meaning (unit) [tag] source, with the tags of
# ../shared/design/HELICOPTER.md (1.4 has the reasoning of each value): [S] seed 001, [S-ext]
# published elsewhere, [R] textbook, [E] engineering estimate, [D] derived. The fluid,
# servovalve and friction groups have the keys of config/ehsa_reference.yaml; friction here is
# per seal (five per tandem actuator). The valid range of each value is enforced on load.

fluid:
  type: MIL-PRF-83282                      # one of MIL-PRF-5606, MIL-PRF-83282 [R]; US Army rotorcraft fluid; HELICOPTER.md 7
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
  radial_clearance_m: 5e-6                 # spool/sleeve radial clearance c_r (m) [E]; valid [1e-8, 1e-4]
  underlap_m: 0                            # land underlap u at null, < 0 overlap, 0 critical centre (m) [E]; valid [-1e-4, 1e-4]
  flow_force_coef: 0.43                    # 2 Cd Cv cos(69 deg) (Merritt eq. 5-66) (-) [R]; Merritt 1967 eq. 5-66; valid [0, 1]

friction:
  seal_breakaway_n: 150                    # F0 per seal (N) [E]; HELICOPTER.md 1.4 tandem actuators; valid [0, 1e5]
  seal_pressure_coef_n_pa: 2.5e-5          # c_p per seal, 2.5 N/bar (N/Pa) [E]; valid [0, 0.001]
  seal_velocity_m_s: 0.001                 # width of the smooth sign (m/s) [E]; valid [1e-6, 1]
  viscous_n_s_m: 600                       # viscous friction per seal, 3000 N s/m over five (N s/m) [E]; valid [0, 1e6]

pump:
  piston_count: 9                          # N [S sec. 3.1]; valid [3, 15]
  piston_diameter_m: 0.009                 # [E] gives D = 6.57 cm^3/rev at 16 deg; valid [0.001, 0.05]
  pitch_radius_m: 0.02                     # R_p [E]; valid [0.005, 0.2]
  max_angle_rad: 0.27925268                # theta_max, 16 deg [E]; valid [0.05, 0.4]
  shaft_speed_rad_s: 523.59878             # omega, 5000 rpm [E] (PHYSICS.md 4000-6000); valid [10, 2000]
  leakage_ref_m3_s_pa: 5e-13               # K_leak at 40 C (Wilson slip) [E] PHYSICS.md 5e-13..1e-12; valid [0, 1e-10]
  wear_gap_ref_m: 5e-6                     # h_0 of the leak-path wear law (m) [E] HELICOPTER.md 3.4; valid [1e-7, 1e-4]
  crack_pressure_pa: 1.965e7               # full stroke up to 2850 psi [S] PHYSICS.md; valid [1e6, 5e7]
  deadhead_pressure_pa: 2.0684e7           # zero net flow at 3000 psi [S] PHYSICS.md; valid [1e6, 5e7]
  control_area_m2: 2e-4                    # A_c [E]; valid [1e-6, 0.01]
  control_arm_m: 0.03                      # R_c [E]; valid [0.001, 0.2]
  control_volume_m3: 5e-6                  # control chamber at theta_d = 0 [E]; valid [1e-8, 0.001]
  yoke_inertia_kg_m2: 2e-4                 # I_p [E]; valid [1e-7, 1]
  yoke_stiffness_n_m_rad: 400              # k R_c^2 [E] (225 Hz with I_p); valid [1, 1e6]
  yoke_damping_n_m_s_rad: 0.4              # gamma [E] (zeta 0.7); valid [0, 1000]
  yoke_preload_n_m: 3                      # T_0: 5 bar of control pressure [E]; valid [0, 1000]
  stop_stiffness_n_m_rad: 4e5              # yoke stops at 0 and theta_max [E]; valid [100, 1e9]
  stop_damping_n_m_s_rad: 4                # while in contact [E]; valid [0, 10000]
  stop_width_rad: 1e-6                     # smoothing width of the stop contact [E]; valid [1e-9, 0.001]
  spool_area_gradient_m: 0.04              # w of the compensator ports [E]: pilot lag 0.5 ms, 3x under the regulation crossover; valid [1e-4, 1]
  spool_max_opening_m: 5e-4                # x_max [E]: full de-stroke in about 30 ms; valid [1e-6, 0.01]
  spool_bleed_m: 1e-5                      # drain underlap at x_max [E]; valid [1e-8, 0.001]
  spool_cd: 0.61                           # [R]; valid [0.1, 1]
  spool_clamp_width: 0.001                 # smoothing of the 0..1 opening (fraction) [E]; valid [1e-6, 0.1]
  orifice_transition_pa: 10000             # p_t of the smooth square root [E]; valid [1, 1e6]

check_valve:
  crack_pressure_pa: 35000                 # cracking pressure difference F*/A_v (Pa) ; HELICOPTER.md 1.4 PCM: cracks at 0.35 bar [E]; valid [0, 5e7]
  full_open_pressure_pa: 1.35e5            # dP at full lift, sets k_v (Pa) [E]; valid [0, 6e7]
  seat_area_m2: 7e-5                       # poppet pressure area A_v (m^2) [E]; valid [1e-7, 0.01]
  max_lift_m: 0.002                        # lift stop x_max (m) [E]; valid [1e-5, 0.02]
  area_gradient_m: 0.025                   # metering area per lift w (m) [E]; valid [1e-4, 1]
  cd: 0.65                                 # discharge coefficient (-) [R]; valid [0.1, 1]
  poppet_mass_kg: 0.005                    # m_v, dynamic eq. (7) only (kg) [E]; valid [1e-4, 1]
  damping_n_s_m: 20                        # c_v, dynamic eq. (7) only (N s/m) [E]; valid [0, 10000]
  lift_width_m: 2e-6                       # smoothing width of the lift clamp (m) [E]; valid [1e-9, 0.001]
  transition_pa: 1000                      # p_t of the smooth root (Pa) [E]; valid [1, 1e6]

relief_valve:
  crack_pressure_pa: 2.413e7               # cracking pressure difference F*/A_v (Pa) ; PHYSICS.md: cracks 241 bar (3500 psi) [E]; valid [0, 5e7]
  full_open_pressure_pa: 2.55e7            # dP at full lift, sets k_v (Pa) [E]; valid [0, 6e7]
  seat_area_m2: 2e-5                       # poppet pressure area A_v (m^2) [E]; valid [1e-7, 0.01]
  max_lift_m: 5e-4                         # lift stop x_max (m) [E]; valid [1e-5, 0.02]
  area_gradient_m: 0.012                   # metering area per lift w (m) [E]; valid [1e-4, 1]
  cd: 0.65                                 # discharge coefficient (-) [R]; valid [0.1, 1]
  poppet_mass_kg: 0.01                     # m_v, dynamic eq. (7) only (kg) [E]; valid [1e-4, 1]
  damping_n_s_m: 30                        # c_v, dynamic eq. (7) only (N s/m) [E]; valid [0, 10000]
  lift_width_m: 1e-7                       # smoothing width of the lift clamp (m) [E]; valid [1e-9, 0.001]
  transition_pa: 10000                     # p_t of the smooth root (Pa) [E]; valid [1, 1e6]

hp_filter:
  clean_dp_pa: 50000                       # clean drop at the reference point [E] PHYSICS.md 0.3-0.7 bar; valid [100, 1e6]
  clean_ref_flow_m3_s: 5e-4                # 30 l/min [E]; valid [1e-6, 0.01]
  clean_ref_viscosity_pa_s: 0.01204        # mu at 40 C (14 cSt, 860 kg/m^3) [D]; valid [1e-4, 1]
  clean_ref_density_kg_m3: 860             # [D]; valid [500, 1200]
  clean_laminar_fraction: 0.8              # share of the clean drop proportional to mu Q [E]; valid [0, 1]
  media_area_m2: 0.04                      # A_f, pleated [E]; valid [1e-4, 1]
  capacity_m3: 9.7e-7                      # V_cap, occupied volume at c = 1 [D] (n = 1, trip at c 0.9); valid [1e-9, 0.001]
  packing: 0.64                            # phi_pack: 0.64 random close [R]; kKeplerPacking the seed's bound; valid [0.3, 0.75]
  particle_diameter_m: 1e-5                # D_p of the cake [E]; valid [1e-7, 0.001]
  sphericity: 1                            # phi_s [E]; valid [0.1, 1]
  open_area_exponent: 1                    # n of the open-area law [E] HELICOPTER.md 7; valid [0, 4]
  indicator_trip_pa: 4.826e5               # 70 psid [S-ext: H-60]; valid [10000, 5e6]
  lockout_temp_k: 293.15                   # 20 C [E]; valid [200, 400]

lp_filter:
  clean_dp_pa: 30000                       # clean drop at the reference point [E] PHYSICS.md 0.3-0.7 bar; valid [100, 1e6]
  clean_ref_flow_m3_s: 5e-4                # 30 l/min [E]; valid [1e-6, 0.01]
  clean_ref_viscosity_pa_s: 0.01204        # mu at 40 C (14 cSt, 860 kg/m^3) [D]; valid [1e-4, 1]
  clean_ref_density_kg_m3: 860             # [D]; valid [500, 1200]
  clean_laminar_fraction: 0.8              # share of the clean drop proportional to mu Q [E]; valid [0, 1]
  media_area_m2: 0.06                      # A_f, pleated [E]; valid [1e-4, 1]
  capacity_m3: 5e-6                        # V_cap, occupied volume at c = 1 [D] (n = 1, trip at c 0.9); valid [1e-9, 0.001]
  packing: 0.64                            # phi_pack: 0.64 random close [R]; kKeplerPacking the seed's bound; valid [0.3, 0.75]
  particle_diameter_m: 2e-5                # D_p of the cake [E]; valid [1e-7, 0.001]
  sphericity: 1                            # phi_s [E]; valid [0.1, 1]
  open_area_exponent: 1                    # n of the open-area law [E] HELICOPTER.md 7; valid [0, 4]
  indicator_trip_pa: 6.2e5                 # 70 psid [S-ext: H-60]; valid [10000, 5e6]
  lockout_temp_k: 293.15                   # 20 C [E]; valid [200, 400]

lp_bypass:
  crack_pressure_pa: 6.895e5               # cracking pressure difference F*/A_v (Pa) ; H-60 return filter bypass 100 +/- 10 psid [S-ext]; valid [0, 5e7]
  full_open_pressure_pa: 8.5e5             # dP at full lift, sets k_v (Pa) [E]; valid [0, 6e7]
  seat_area_m2: 5e-5                       # poppet pressure area A_v (m^2) [E]; valid [1e-7, 0.01]
  max_lift_m: 0.001                        # lift stop x_max (m) [E]; valid [1e-5, 0.02]
  area_gradient_m: 0.05                    # metering area per lift w (m) [E]; valid [1e-4, 1]
  cd: 0.65                                 # discharge coefficient (-) [R]; valid [0.1, 1]
  poppet_mass_kg: 0.005                    # m_v, dynamic eq. (7) only (kg) [E]; valid [1e-4, 1]
  damping_n_s_m: 20                        # c_v, dynamic eq. (7) only (N s/m) [E]; valid [0, 10000]
  lift_width_m: 1e-6                       # smoothing width of the lift clamp (m) [E]; valid [1e-9, 0.001]
  transition_pa: 10000                     # p_t of the smooth root (Pa) [E]; valid [1, 1e6]

reservoir:
  nominal_pressure_pa: 3e5                 # p_0 at V_0, absolute [E] PHYSICS.md 2-4 bar; valid [1e5, 2e6]
  nominal_volume_m3: 0.0015                # V_0 [E]; valid [1e-4, 0.05]
  piston_area_m2: 0.005                    # A_r [E]; valid [1e-4, 0.1]
  spring_n_m: 20000                        # k_s [E]: 0.8 bar per litre; valid [0, 1e7]
  full_volume_m3: 0.0018                   # switch "full" above [E]; valid [1e-4, 0.05]
  low_volume_m3: 0.001                     # switch "low" below [E]; valid [1e-5, 0.05]
  empty_volume_m3: 3e-4                    # switch "empty" below [E]; valid [0, 0.05]

thermal:
  capacity_j_k: 13200                      # 3 kg x 1.9 + 15 kg x 0.5 kJ/(kg K) [E]; valid [100, 1e7]
  exchanger_ua_w_k: 50                     # effective UA of the fuel-oil exchanger [E]; valid [0.1, 1e5]
  fluid_specific_heat_j_kg_k: 1900         # [R]; valid [500, 5000]

mra_line:
  length_m: 5                              # line length (m); HELICOPTER.md 1.4 Lines: PCM -> MRA 5 m, 10.2 mm [E]; valid [0.1, 100]
  diameter_m: 0.0102                       # inner diameter (m) [E]; valid [0.001, 0.1]
  local_loss_k: 1.6                        # Idelchik local losses, sum of K (-) [R]; valid [0, 100]

tra_line:
  length_m: 12                             # line length (m); HELICOPTER.md 1.4 Lines: PCM -> TRA 12 m, 7.7 mm [E]; valid [0.1, 100]
  diameter_m: 0.0077                       # inner diameter (m) [E]; valid [0.001, 0.1]
  local_loss_k: 2.2                        # Idelchik local losses, sum of K (-) [R]; valid [0, 100]

mra:
  area_m2: 0.002                           # per chamber, A1 = A2 = A3 = A4 (through rod) [E]; valid [1e-5, 0.1]
  dead_volume_m3: 3e-5                     # per chamber [E]; valid [1e-7, 0.01]
  stroke_m: 0.1                            # full stroke, +/- 50 mm [E]; valid [0.001, 2]
  rod_mass_kg: 6                           # [E]; valid [0.01, 1000]
  sleeve_mass_kg: 12                       # [E]; valid [0.01, 1000]
  joint_stiffness_n_m: 1e8                 # sleeve to airframe, k_h [E]; valid [1e5, 1e13]
  joint_damping_n_s_m: 3000                # c_h [E]; valid [0, 1e8]
  rod_end_stiffness_n_m: 2e8               # [E]; valid [1e5, 1e13]
  rod_end_damping_n_s_m: 3000              # [E]; valid [0, 1e8]
  stop_stiffness_n_m: 1e9                  # end stops [E]; valid [1e5, 1e12]
  stop_damping_n_s_m: 1e5                  # [E]; valid [0, 1e8]

tra:
  area_m2: 0.001                           # per chamber, A1 = A2 = A3 = A4 (through rod) [E]; valid [1e-5, 0.1]
  dead_volume_m3: 2e-5                     # per chamber [E]; valid [1e-7, 0.01]
  stroke_m: 0.08                           # full stroke, +/- 50 mm [E]; valid [0.001, 2]
  rod_mass_kg: 3                           # [E]; valid [0.01, 1000]
  sleeve_mass_kg: 6                        # [E]; valid [0.01, 1000]
  joint_stiffness_n_m: 1e8                 # sleeve to airframe, k_h [E]; valid [1e5, 1e13]
  joint_damping_n_s_m: 3000                # c_h [E]; valid [0, 1e8]
  rod_end_stiffness_n_m: 1e8               # [E]; valid [1e5, 1e13]
  rod_end_damping_n_s_m: 3000              # [E]; valid [0, 1e8]
  stop_stiffness_n_m: 1e9                  # end stops [E]; valid [1e5, 1e12]
  stop_damping_n_s_m: 1e5                  # [E]; valid [0, 1e8]

piston_seal:
  diameter_m: 0.06                         # D [E]; valid [0.001, 0.5]
  width_m: 0.002                           # W, contact length along the axis [E]; valid [1e-4, 0.05]
  healthy_k_m3_s_pa: 4e-15                 # k0 at 40 C [E] PHYSICS.md; valid [0, 1e-10]
  wear_coef_m3_n_m: 1.6e-17                # K_w / H [E] calibrated in HELICOPTER.md 3.1; valid [0, 1e-12]
  contact_p0_pa: 3e6                       # P_0 [E]; valid [0, 1e8]
  contact_kappa: 0.7                       # kappa [E]; valid [0, 2]

gland_seal:
  diameter_m: 0.03                         # D [E]; valid [0.001, 0.5]
  width_m: 0.002                           # W, contact length along the axis [E]; valid [1e-4, 0.05]
  healthy_k_m3_s_pa: 4e-15                 # k0 at 40 C [E] PHYSICS.md; valid [0, 1e-10]
  wear_coef_m3_n_m: 1.6e-17                # K_w / H [E] calibrated in HELICOPTER.md 3.1; valid [0, 1e-12]
  contact_p0_pa: 3e6                       # P_0 [E]; valid [0, 1e8]
  contact_kappa: 0.7                       # kappa [E]; valid [0, 2]

tail_linkage:
  mass_kg: 30                              # [E] (kg); valid [0.1, 1000]
  stiffness_n_m: 2e6                       # [E] (N/m); valid [0, 1e9]
  damping_n_s_m: 2000                      # [E] (N s/m); valid [0, 1e7]
  steady_force_n: 3000                     # [E] (N); valid [-1e5, 1e5]

swash:
  layout: fore-aft-lateral                 # one of fore-aft-lateral, h3-120 [E]; UH-60 practice; h3-120 is ArduPilot's H3_120
  radius_m: 0.25                           # [E]; valid [0.02, 2]
  mass_kg: 25                              # [E]; valid [0.1, 1000]
  inertia_kg_m2: 0.78125                   # M R^2 / 2 [D]; valid [0.001, 1000]
  damping_n_s_m: 2000                      # [E]; valid [0, 1e7]

rotor:
  blade_count: 4                           # N_b [E]; valid [2, 8]
  rotor_speed_hz: 4.3                      # Omega / (2 pi) [E] (N_b/rev = 17.2 Hz, PHYSICS.md 15-25 Hz); valid [1, 30]
  steady_force_n: 30000                    # F_0 on the plate, 10 kN per MRA [E]; valid [-1e6, 1e6]
  heave_gain_n_m: 2e5                      # k_h: +2 kN per 10 mm of collective [E]; valid [0, 1e9]
  tilt_gain_n_m_rad: 20000                 # k_theta [E]; valid [0, 1e8]
  oscillatory_force_n: 6000                # N_b/rev amplitude on the plate, 2 kN per MRA [E]; valid [0, 1e6]
  modulation_cv: 0.1                       # sigma of the amplitude modulation (-) [E]; valid [0, 1]
  modulation_time_s: 2                     # its correlation time [E]; valid [0.001, 1000]
  vibration_amplitude_m: 1.7e-4            # 0.2 g at 17.2 Hz [E]; valid [0, 0.01]
  broadband_sd_m: 2e-5                     # broadband frame motion rms [E]; valid [0, 0.01]
  broadband_time_s: 0.005                  # its correlation time [E]; valid [1e-4, 10]

debris:
  hp_capture:
    rated_size_m: 5e-6                     # [E] (m); valid [1e-7, 0.001]
    rated_beta: 200                        # [E]; valid [1, 1e9]
    exponent: 3                            # [E]; valid [0, 20]
    sharp_cut: false                       # [E]
  lp_capture:
    rated_size_m: 1.5e-5                   # [E] (m); valid [1e-7, 0.001]
    rated_beta: 75                         # [E]; valid [1, 1e9]
    exponent: 3                            # [E]; valid [0, 20]
    sharp_cut: false                       # [E]
  seal_sizes:
    median_m: 1.2e-5                       # [E] (m); valid [1e-7, 0.001]
    sigma_ln: 0.6                          # [E]; valid [0.01, 3]
  pump_sizes:
    median_m: 6e-6                         # [E] (m); valid [1e-7, 0.001]
    sigma_ln: 0.6                          # [E]; valid [0.01, 3]
  pump_wear_coef_m3_n_m: 3e-17             # K/H of the slipper/valve-plate pairs [E] HELICOPTER.md 3.4; valid [0, 1e-12]
  pump_contact_force_n: 900                # net slipper force, 9 x 100 N [E]; valid [0, 1e5]
  pump_leak_wear_fraction: 0.001           # leak-path depth per worn volume: delta = f V / A_vp [E]; valid [0, 1]
  valve_plate_area_m2: 0.001               # A_vp, 10 cm^2 [E]; valid [1e-5, 0.1]

controller:
  sample_period_s: 0.001                   # loops, sensors, plant step [E]; valid [1e-5, 0.02]
  kv_1_s: 25                               # [E] PHYSICS.md; valid [0, 200]
  design_velocity_gain_m_s_a: 19.4         # 0.194 m/s at 10 mA per half on 20 cm^2 [D]; valid [0.001, 10000]
  current_limit_a: 0.01                    # [E]; valid [1e-4, 0.2]
  equalisation_a_pa: 3e-10                 # K_eq, 0.03 mA per bar (A/Pa) [E]; HELICOPTER.md 1.4 has 1e-9, which makes the TRA's equalisation loop (valve pressure gain x K_eq ~ 200) a 20 MPa limit cycle, seen at rel_tol 1e-5 and hidden by BDF2 at 1e-3; valid [0, 1e-6]
  null_bias_spread_a: 1e-4                 # +/- 1 % of rated per valve, drawn [E]; valid [0, 0.01]
  loop_feedback: rod-lvdt                  # one of rod-lvdt, true-stroke [E]; a real FCC closes on its demodulated rod LVDTs; true-stroke for checks that need the noise-free loop

sensors:
  rod_lvdt:
    bandwidth_hz: 300                      # [E] (Hz); valid [1, 1e5]
    damping: 0.7                           # [E]; valid [0.1, 2]
    noise_sd_m: 1e-5                       # [E] (m); valid [0, 4]
    range_min_m: -0.06                     # [E] (m); valid [-2, 2]
    range_max_m: 0.06                      # [E] (m); valid [-2, 2]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  spool_lvdt:
    bandwidth_hz: 500                      # [E] (Hz); valid [1, 1e5]
    damping: 0.7                           # [E]; valid [0.1, 2]
    noise_sd_m: 5e-7                       # [E] (m); valid [0, 0.02]
    range_min_m: -6e-4                     # [E] (m); valid [-0.01, 0.01]
    range_max_m: 6e-4                      # [E] (m); valid [-0.01, 0.01]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  chamber_pressure:
    noise_sd_pa: 20000                     # [E] (Pa); valid [0, 1.01e8]
    range_min_pa: 0                        # [E] (Pa); valid [-1e6, 1e8]
    range_max_pa: 3.5e7                    # [E] (Pa); valid [-1e6, 1e8]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  chamber_dp:
    noise_sd_pa: 10000                     # [E] (Pa); valid [0, 2e8]
    range_min_pa: -2.5e7                   # [E] (Pa); valid [-1e8, 1e8]
    range_max_pa: 2.5e7                    # [E] (Pa); valid [-1e8, 1e8]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  current:
    noise_sd_a: 2e-5                       # [E] (A); valid [0, 2]
    range_min_a: -0.02                     # [E] (A); valid [-1, 1]
    range_max_a: 0.02                      # [E] (A); valid [-1, 1]
    adc_bits: 12                           # [E] (bit); valid [8, 24]
  supply:
    noise_sd_pa: 50000                     # [E] (Pa); valid [0, 1.01e8]
    range_min_pa: 0                        # [E] (Pa); valid [-1e6, 1e8]
    range_max_pa: 3.5e7                    # [E] (Pa); valid [-1e6, 1e8]
    adc_bits: 12                           # [E] (bit); valid [8, 24]
  filter_dp:
    noise_sd_pa: 1000                      # [E] (Pa); valid [0, 1.1e7]
    range_min_pa: 0                        # [E] (Pa); valid [-1e6, 1e7]
    range_max_pa: 1e6                      # [E] (Pa); valid [-1e6, 1e7]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  orifice_dp:
    noise_sd_pa: 200                       # [E] (Pa); valid [0, 1.1e7]
    range_min_pa: 0                        # [E] (Pa); valid [-1e6, 1e7]
    range_max_pa: 2e5                      # [E] (Pa); valid [-1e6, 1e7]
    adc_bits: 14                           # [E] (bit); valid [8, 24]
  oil_temp:
    noise_sd_k: 0.2                        # [E] (K); valid [0, 350]
    range_min_k: 200                       # [E] (K); valid [150, 500]
    range_max_k: 450                       # [E] (K); valid [150, 500]
    adc_bits: 12                           # [E] (bit); valid [8, 24]
  flow_orifice_cd_area_m2: 3.28e-5         # [D] (m^2); valid [1e-7, 0.01]

integrator:
  rel_tol: 0.001                           # [E]; valid [1e-10, 0.01]
  abs_tol_fraction: 0.001                  # [E]; valid [1e-12, 0.01]
  max_order: 2                             # [E]; valid [1, 5]
  max_steps_per_sample: 500                # [E]; valid [1, 1e6]
  max_step_s: 0                            # [E] (s); valid [0, 1e300]

condition:
  hs1:
    oil_temp_k: 313.15                     # 40 C [E] HELICOPTER.md 1.4 reference (K); valid [200, 450]
    hp_clogging: 0                         # clean element [E]; valid [0, 0.99]
    lp_clogging: 0                         # clean element [E]; valid [0, 0.99]
    pump_wear_depth_m: 0                   # leak-path depth from wear, 3.4 [E] (m); valid [0, 1e-4]
  hs2:
    oil_temp_k: 313.15                     # 40 C [E] HELICOPTER.md 1.4 reference (K); valid [200, 450]
    hp_clogging: 0                         # clean element [E]; valid [0, 0.99]
    lp_clogging: 0                         # clean element [E]; valid [0, 0.99]
    pump_wear_depth_m: 0                   # leak-path depth from wear, 3.4 [E] (m); valid [0, 1e-4]
  mra1:
    piston_a_worn_m3: 0                    # piston seal, chambers 1-2, eq. (11) [E] (m^3); valid [0, 1e-7]
    gland_worn_m3: 0                       # gland seal between the halves [E] (m^3); valid [0, 1e-7]
    piston_b_worn_m3: 0                    # piston seal, chambers 3-4 [E] (m^3); valid [0, 1e-7]
    null_bias_a_a: 0                       # valve a null bias [E] (A); valid [-0.01, 0.01]
    null_bias_b_a: 0                       # valve b null bias [E] (A); valid [-0.01, 0.01]
  mra2:
    piston_a_worn_m3: 0                    # piston seal, chambers 1-2, eq. (11) [E] (m^3); valid [0, 1e-7]
    gland_worn_m3: 0                       # gland seal between the halves [E] (m^3); valid [0, 1e-7]
    piston_b_worn_m3: 0                    # piston seal, chambers 3-4 [E] (m^3); valid [0, 1e-7]
    null_bias_a_a: 0                       # valve a null bias [E] (A); valid [-0.01, 0.01]
    null_bias_b_a: 0                       # valve b null bias [E] (A); valid [-0.01, 0.01]
  mra3:
    piston_a_worn_m3: 0                    # piston seal, chambers 1-2, eq. (11) [E] (m^3); valid [0, 1e-7]
    gland_worn_m3: 0                       # gland seal between the halves [E] (m^3); valid [0, 1e-7]
    piston_b_worn_m3: 0                    # piston seal, chambers 3-4 [E] (m^3); valid [0, 1e-7]
    null_bias_a_a: 0                       # valve a null bias [E] (A); valid [-0.01, 0.01]
    null_bias_b_a: 0                       # valve b null bias [E] (A); valid [-0.01, 0.01]
  tra:
    piston_a_worn_m3: 0                    # piston seal, chambers 1-2, eq. (11) [E] (m^3); valid [0, 1e-7]
    gland_worn_m3: 0                       # gland seal between the halves [E] (m^3); valid [0, 1e-7]
    piston_b_worn_m3: 0                    # piston seal, chambers 3-4 [E] (m^3); valid [0, 1e-7]
    null_bias_a_a: 0                       # valve a null bias [E] (A); valid [-0.01, 0.01]
    null_bias_b_a: 0                       # valve b null bias [E] (A); valid [-0.01, 0.01]
