#pragma once
// Running the leakage BIT (ehsa/sim/bit.hpp) into the PHM engine, configured by
// sim::bit_engine_config (ehsa/sim/engine_config.hpp: which samples feed the pressure-gain
// fit, the detector direction; the failure threshold is mapped from the physical failure
// definition, ehsa/campaign/failure.hpp).
#include <cstdint>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/engine_config.hpp"

namespace ehsa::campaign {

// Ends a BIT run in the engine (PhmEngine::end_window()), then runs a pending prediction to
// completion. `report` holds the engine's report afterwards.
void close_bit(engine::PhmEngine& engine, engine::HealthReport& report);
void close_bit(engine::PhmShapeEngine& engine, engine::HealthReport& report);

// One BIT on a fresh plant at leakage k1 in the given environment, its frames fed to a fresh
// engine: the BIT's hold summary and the engine's feature (NaN when the BIT gave none, e.g.
// cold lockout).
struct BitRun {
  sim::BitResult bit;
  double engine_feature = 0.0;
};
BitRun run_bit_on_fresh_plant(const plant::EhsaParams& base, double k1_m3_s_pa,
                              double oil_temp_k, double supply_pa, const sim::BitConfig& bit,
                              const sim::EngineFrontSettings& engine, std::uint64_t seed);

}  // namespace ehsa::campaign
