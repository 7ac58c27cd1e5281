#pragma once
// The PHM engine configured for the leakage BIT of ehsa/campaign/bit.hpp: which samples feed
// the pressure-gain fit, the detector direction (the gain falls with leakage), and the failure
// threshold mapped from the physical failure definition (ehsa/campaign/failure.hpp).
#include <cstdint>

#include "ehsa/campaign/bit.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa/params.hpp"

namespace ehsa::campaign {

// Feature conditioning matched to BitConfig's pressure levels: the fit takes settled samples
// (|dP rate| < 1 MPa/s after the 5 Hz low-pass) between 2.5 and 13.5 MPa with the rod still.
engine::EngineConfig bit_engine_config(const BitConfig& bit);

// Ends a BIT run in the engine: one idle frame a sample period after the last BIT frame (the
// engine completes the feature when the phase leaves kBit), then runs a pending prediction to
// completion. `report` holds the engine's report afterwards.
void close_bit(engine::PhmEngine& engine, core::SensorFrame last, double sample_period_s,
               engine::HealthReport& report);

// One BIT on a fresh plant at leakage k1 in the given environment, its frames fed to a fresh
// engine: the BIT's hold summary and the engine's feature (NaN when the BIT gave none, e.g.
// cold lockout).
struct BitRun {
  BitResult bit;
  double engine_feature = 0.0;
};
BitRun run_bit_on_fresh_plant(const plant::EhsaParams& base, double k1_m3_s_pa,
                              double oil_temp_k, double supply_pa, const BitConfig& bit,
                              std::uint64_t seed);

}  // namespace ehsa::campaign
