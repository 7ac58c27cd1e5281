#pragma once
// The PHM engine configured for the leakage BIT of ehsa/campaign/bit.hpp: which samples feed
// the pressure-gain fit, the detector direction (the gain falls with leakage), and the failure
// threshold mapped from the physical failure definition (ehsa/campaign/failure.hpp).
#include "ehsa/campaign/bit.hpp"
#include "ehsa/engine/phm_engine.hpp"

namespace ehsa::campaign {

// Feature conditioning matched to BitConfig's pressure levels: the fit takes settled samples
// (|dP rate| < 1 MPa/s after the 5 Hz low-pass) between 2.5 and 13.5 MPa with the rod still.
engine::EngineConfig bit_engine_config(const BitConfig& bit);

}  // namespace ehsa::campaign
