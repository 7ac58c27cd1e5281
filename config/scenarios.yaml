# Test scenarios for ehsa-sim (loaded by ehsa::sim::load_scenarios_*; embedded in the binaries
# as <builtin>/scenarios.yaml). One mapping per scenario; the keys allowed depend on `type`:
#   all:        name, type, duration_s (s), description, offset_m (m), environment, load
#   step:       amplitude_m (m), start_s (s)             command offset + amplitude for t >= start
#   sine:       amplitude_m (m), frequency_hz (Hz), start_s (s)
#   chirp:      amplitude_m, f0_hz, f1_hz, sweep_s (s), sweep: linear | log, start_s
#   ramp:       rate_m_s (m/s), end_m (m), start_s       from offset_m to end_m, then held
#   hold_load:  load.force_n required                    hold offset_m against the load
#   bit:        segments: [{kind: hold | ramp | sine | current, duration_s, level_m, force_n,
#                           amplitude_m, frequency_hz (sine only)}]; kind current drives the
#               valve open loop with current_a (A) instead of level_m (position loop bypassed)
# environment (all optional): oil_temp_k (K, default 313.15 = 40 C), supply_pa (Pa, default
#   20.7e6 [S]), return_pa (Pa, default 0.4e6 [E]), on_ground (default true), airspeed_m_s,
#   altitude_m.
# load (optional): external rod force force_n (N) after start_s, rising linearly over rise_s,
#   plus amplitude_n sin(2 pi frequency_hz (t - start_s)).
# Positions are absolute rod positions (m) from the null (mid-stroke); stroke is +/-25 mm [E].
scenarios:
  - name: step_1mm
    type: step
    description: small step from null, the loop's linear response
    duration_s: 1.0
    start_s: 0.1
    amplitude_m: 0.001

  - name: step_10mm
    type: step
    description: large step, the valve saturates (rate limit about 142 mm/s at rated current)
    duration_s: 1.0
    start_s: 0.1
    amplitude_m: 0.010

  - name: sine_2hz
    type: sine
    description: 2 mm at 2 Hz, inside the 3-6 Hz closed-loop bandwidth
    duration_s: 3.0
    amplitude_m: 0.002
    frequency_hz: 2.0

  - name: chirp_lin
    type: chirp
    description: linear sweep 0.5-20 Hz, frequency response of the position loop
    duration_s: 20.0
    amplitude_m: 0.0005
    f0_hz: 0.5
    f1_hz: 20.0
    sweep_s: 20.0
    sweep: linear

  - name: chirp_log
    type: chirp
    description: log sweep 0.1-50 Hz, equal time per decade
    duration_s: 30.0
    amplitude_m: 0.0005
    f0_hz: 0.1
    f1_hz: 50.0
    sweep_s: 30.0
    sweep: log

  - name: ramp_slow
    type: ramp
    description: slow ramp to 20 mm, friction and flow gain at low speed
    duration_s: 5.0
    start_s: 0.1
    rate_m_s: 0.005
    end_m: 0.020

  - name: hold_10kN
    type: hold_load
    description: position hold at null against a 10 kN load rising over 0.2 s
    duration_s: 2.0
    load:
      force_n: 10000.0
      start_s: 0.2
      rise_s: 0.2

  - name: hold_10kN_cold
    type: hold_load
    description: the same hold at -20 C oil (viscosity up, laminar leakage down)
    duration_s: 2.0
    environment:
      oil_temp_k: 253.15
    load:
      force_n: 10000.0
      start_s: 0.2
      rise_s: 0.2

  - name: flight_sine
    type: sine
    description: 1 mm at 1 Hz in flight at 120 m/s, with a 2 kN hinge-load oscillation
    duration_s: 5.0
    amplitude_m: 0.001
    frequency_hz: 1.0
    environment:
      on_ground: false
      airspeed_m_s: 120.0
      altitude_m: 3000.0
    load:
      amplitude_n: 2000.0
      frequency_hz: 1.0

  - name: bit_preflight
    type: bit
    description: >-
      pre-flight BIT: small steps around null, a slow ramp, holds. The leakage-observable
      design (hold against a stop or a known load) is a later issue; this is the mechanism.
    duration_s: 6.0
    segments:
      - {kind: hold, duration_s: 0.5, level_m: 0.0}
      - {kind: hold, duration_s: 0.5, level_m: 0.0005}
      - {kind: hold, duration_s: 0.5, level_m: -0.0005}
      - {kind: hold, duration_s: 0.5, level_m: 0.0}
      - {kind: ramp, duration_s: 2.0, level_m: 0.010}
      - {kind: hold, duration_s: 0.5, level_m: 0.010}
      - {kind: ramp, duration_s: 1.0, level_m: 0.0}
      - {kind: hold, duration_s: 0.5, level_m: 0.0}

  - name: bit_valve_open_loop
    type: bit
    description: open-loop valve current steps of +/-0.5 mA (5 % of rated) around a held null
    duration_s: 1.2
    segments:
      - {kind: hold, duration_s: 0.3, level_m: 0.0}
      - {kind: current, duration_s: 0.1, current_a: 0.0005}
      - {kind: hold, duration_s: 0.3, level_m: 0.0}
      - {kind: current, duration_s: 0.1, current_a: -0.0005}
      - {kind: hold, duration_s: 0.4, level_m: 0.0}
