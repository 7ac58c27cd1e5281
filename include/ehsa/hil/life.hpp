#pragma once
// One accelerated aircraft life for the HIL loop: a sequence of flights, each reduced to its
// pre-flight BIT (the only part the leakage feature uses), with the internal leakage k1 of seed
// 000 eq. (1) growing from flight to flight. STAND-IN: the lead's BIT design and physically
// mapped failure threshold (ehsa/sim/bit.hpp, ehsa/sim/life.hpp) replace FlightPlan,
// LifeSource::run_bit and calibrate_feature when they land; the HIL loop only needs
// "next sensor frame" and "truth for a usage time", which stay.
//
// BIT stand-in: closed-loop hold at mid-stroke while an external rod force sweeps sinusoidally
// (+-load_amplitude_n at load_frequency_hz). The loop keeps the rod still, so the spool settles
// where the valve's flow balances the leakage (and compressibility) flow at the load pressure;
// the slope d(dP)/d(x_s) is the blocked-load pressure gain K_q / (K_c + k1) that the engine's
// feature fits (PHM.md, pressure gain). Each BIT is followed by idle_s of idle frames, so the
// engine sees the phase change that completes the feature.
#include <cstdint>
#include <vector>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa_plant.hpp"
#include "ehsa/plant/params.hpp"

namespace ehsa::hil {

struct LifeConfig {
  std::uint32_t flights = 60;          ///< flights in the life
  std::uint32_t healthy_flights = 24;  ///< first flights at k1_healthy (detector baseline)
  double flight_h = 5.0;               ///< usage per flight (flight hours)
  double k1_healthy_m3_s_pa = 4e-15;   ///< PHYSICS.md healthy leakage coefficient
  double k1_end_m3_s_pa = 4e-13;       ///< at the last flight; exponential growth in between
  double k1_failure_m3_s_pa = 2e-13;   ///< failure definition (PHYSICS.md: failed 2e-13..4e-13)
  double bit_s = 1.5;                  ///< BIT stimulus length (s)
  double idle_s = 0.02;                ///< idle frames after each BIT (s)
  double load_amplitude_n = 30000.0;   ///< BIT load sweep amplitude (N): +-10 MPa on 30 cm^2
  double load_frequency_hz = 1.0;      ///< BIT load sweep frequency (Hz)
  double oil_temp_k = 313.15;          ///< oil temperature during the BITs (K)
  std::uint64_t seed = 1;              ///< plant noise seed
};

// One flight of the plan and its truth.
struct FlightPlan {
  std::uint32_t index = 0;     ///< 0-based flight number
  double usage_h = 0.0;        ///< usage clock at the BIT (h)
  double k1_m3_s_pa = 0.0;     ///< true leakage coefficient during this flight
  double oil_temp_k = 313.15;  ///< (K)
  double true_rul_h = 0.0;     ///< failure usage - usage_h (h); negative after failure
};

// Throws std::invalid_argument naming the field for an inconsistent configuration.
void validate(const LifeConfig& c);
std::vector<FlightPlan> make_life(const LifeConfig& c);
// Usage time (h) at which k1 reaches the failure value on the plan's growth law.
double failure_usage_h(const LifeConfig& c);

// Streams the sensor frames of a whole life, one per call, from a plant built on `base` with
// the flight's k1 set before each BIT. Deterministic in (base, config).
class LifeSource {
 public:
  LifeSource(const plant::EhsaParams& base, const LifeConfig& config);
  // Next frame; false when the life is over (or max_frames were produced).
  bool next(core::SensorFrame& out);
  const std::vector<FlightPlan>& plan() const noexcept { return plan_; }
  // Flight whose BIT ran at usage_h (the nearest one), for truth on a report.
  const FlightPlan& flight_at(double usage_h) const;
  std::uint64_t frames_per_flight() const noexcept { return bit_frames_ + idle_frames_; }
  std::uint64_t total_frames() const noexcept { return frames_per_flight() * plan_.size(); }
  std::uint64_t produced() const noexcept { return produced_; }
  double sample_period_s() const noexcept { return dt_s_; }
  const plant::EhsaPlant& plant() const noexcept { return plant_; }

 private:
  LifeConfig config_;
  plant::EhsaParams params_;
  std::vector<FlightPlan> plan_;
  plant::EhsaPlant plant_;
  double dt_s_;
  std::uint64_t bit_frames_;
  std::uint64_t idle_frames_;
  std::size_t flight_ = 0;
  std::uint64_t in_flight_ = 0;  // frames produced in the current flight
  std::uint64_t produced_ = 0;
};

// Feature value (Pa/m) the engine extracts from one BIT of the stand-in at leakage k1: how
// the failure definition in k1 becomes a threshold in feature units.
double calibrate_feature(const plant::EhsaParams& base, const LifeConfig& config,
                         double k1_m3_s_pa);

// Engine configuration of the HIL run: the reference engine with a detector baseline of the
// healthy flights and a crisp failure threshold at failure_feature (Pa/m).
engine::EngineConfig hil_engine_config(const LifeConfig& life, double failure_feature,
                                       std::uint64_t seed);

}  // namespace ehsa::hil
