#pragma once
// Test scenarios: position command and external rod force as pure, deterministic functions of
// time, plus the environment (oil temperature, supply pressure, ground/air) they run in.
// Defined in config/scenarios.yaml and loaded through the FieldTable mechanism
// (ehsa/sim/scenario_config.hpp).
#include <string>
#include <vector>

#include "ehsa/core/sensor_frame.hpp"

namespace ehsa::sim {

enum class ScenarioType { kStep, kSine, kChirp, kRamp, kHoldLoad, kBit };
enum class SweepKind { kLinear, kLog };
// BIT segment: hold a level, ramp linearly to a level, oscillate about a level, or drive the
// servo valve open loop with a fixed current (the position loop is bypassed; valve tests).
enum class SegmentKind { kHold, kRamp, kSine, kCurrent };

inline constexpr const char* kScenarioTypeNames[] = {"step", "sine", "chirp",
                                                     "ramp", "hold_load", "bit"};
inline constexpr const char* kSweepKindNames[] = {"linear", "log"};
inline constexpr const char* kSegmentKindNames[] = {"hold", "ramp", "sine", "current"};

// Operating conditions held constant through a run (the plant's PlantInputs besides command
// and force). Defaults: on ground, 40 C oil, reference supply and return pressure.
struct Environment {
  double oil_temp_k = 313.15;    ///< oil temperature (K)
  double supply_pa = 20.7e6;     ///< supply pressure (Pa), PHYSICS.md [S]
  double return_pa = 0.4e6;      ///< return pressure (Pa), PHYSICS.md [E]
  double airspeed_m_s = 0.0;     ///< true airspeed (m/s)
  double altitude_m = 0.0;       ///< altitude (m)
  bool on_ground = true;         ///< aircraft on ground (no aerodynamic load)
};

// External force on the rod (N), positive in the +x direction of the rod:
// F(t) = force_n * r(t - start_s) + amplitude_n * sin(2 pi frequency_hz (t - start_s)) for
// t >= start_s, 0 before; r is a linear rise from 0 to 1 over rise_s (a step when rise_s = 0).
struct LoadProfile {
  double force_n = 0.0;       ///< steady force after the rise (N)
  double start_s = 0.0;       ///< onset time (s)
  double rise_s = 0.0;        ///< rise time of the steady part (s); 0 = step
  double amplitude_n = 0.0;   ///< sinusoidal part amplitude (N)
  double frequency_hz = 1.0;  ///< sinusoidal part frequency (Hz)
};

struct BitSegment {
  SegmentKind kind = SegmentKind::kHold;
  double duration_s = 0.1;    ///< segment length (s)
  double level_m = 0.0;       ///< hold level, ramp end level, or sine centre (m, absolute)
  double amplitude_m = 0.0;   ///< sine amplitude (m)
  double frequency_hz = 1.0;  ///< sine frequency (Hz)
  double force_n = 0.0;       ///< extra external force during the segment (N)
  double current_a = 0.0;     ///< open-loop valve current (A), kind current only
};

struct ScenarioSpec {
  std::string name;
  std::string description;
  ScenarioType type = ScenarioType::kStep;
  double duration_s = 1.0;     ///< default run length (s)
  double offset_m = 0.0;       ///< base position command (m): before the start, ramp start
  double start_s = 0.0;        ///< step instant / start of sine, chirp, ramp (s)
  double amplitude_m = 0.0;    ///< step height, sine or chirp amplitude (m)
  double frequency_hz = 1.0;   ///< sine frequency (Hz)
  double f0_hz = 0.1;          ///< chirp start frequency (Hz)
  double f1_hz = 10.0;         ///< chirp end frequency (Hz)
  double sweep_s = 1.0;        ///< chirp sweep length (s); f1 is held afterwards
  SweepKind sweep = SweepKind::kLinear;
  double rate_m_s = 0.0;       ///< ramp slope (m/s)
  double end_m = 0.0;          ///< ramp end level, held afterwards (m)
  Environment environment;
  LoadProfile load;
  std::vector<BitSegment> segments;  ///< BIT profile (type bit), run in order
};

struct CommandSample {
  double pos_cmd_m = 0.0;     ///< position command (m)
  double ext_force_n = 0.0;   ///< external rod force (N)
  core::Phase phase = core::Phase::kIdle;
  int segment = -1;           ///< BIT segment index, -1 outside a BIT profile
  bool open_loop = false;     ///< valve driven by current_cmd_a, position loop bypassed
  double current_cmd_a = 0.0; ///< open-loop current command (A)
};

// Chirp phase (rad) at time tau since the sweep start: linear sweep f(tau) = f0 + (f1 - f0)
// tau / T, log sweep f(tau) = f0 (f1 / f0)^(tau / T); the phase is 2 pi times the integral of
// f, continued at f1 after tau = T.
double chirp_phase_rad(double tau_s, double f0_hz, double f1_hz, double sweep_s, SweepKind kind);

// Command generator for one scenario. at() is a pure function of t (no state is advanced), so
// any sample can be recomputed and runs are reproducible.
class CommandProfile {
 public:
  explicit CommandProfile(ScenarioSpec spec);

  CommandSample at(double t_s) const;
  const ScenarioSpec& spec() const noexcept { return spec_; }
  // BIT profile: start time of each segment and total length (s).
  const std::vector<double>& segment_starts_s() const noexcept { return starts_s_; }
  double bit_length_s() const noexcept { return bit_length_s_; }

 private:
  double load_force_n(double t_s) const;
  CommandSample bit_at(double t_s) const;

  ScenarioSpec spec_;
  std::vector<double> starts_s_;
  std::vector<double> from_m_;  // level each segment starts from (ramps start there)
  double bit_length_s_ = 0.0;
  double end_level_m_ = 0.0;    // level held after the profile
};

}  // namespace ehsa::sim
