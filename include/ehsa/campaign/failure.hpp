#pragma once
// The physical failure definition of internal leakage and its one-time mapping into feature
// space: the only prior knowledge the particle filter gets (seed 000 sec. 1).
//
// Requirement. The actuator fails its internal-leakage requirement when the leakage across the
// piston at the rated pressure difference exceeds a limit (the values and their sources:
// config/life.yaml's failure section; the reference limit, 0.30 l/min at 20.7 MPa, is a k1
// about 60 times the plant's healthy one). With eq. (1) and k2 = 0 the failure leakage is
// k1 = limit / rated dP. Consequences the model shows at that leakage (tests/campaign): the
// blocked-load pressure gain has lost more than a third of its healthy value, and holding a
// load needs a spool offset of Q_leak / K_q.
//
// Mapping. The BIT is simulated at the failure leakage over the environment's range (oil
// temperature, supply pressure, sensor noise). The particle filter's state is the noise-free
// indicator, so the hazard zone is the uncertainty of the MEAN feature at failure (a normal
// with the sweep's mean and standard error, truncated at +/- 3 standard errors); the BIT-to-BIT
// scatter around it is measurement noise, carried by the filter's measurement model (whose
// growth with the fault is taken from the same sweep, campaign_engine_config()).
// Temperature. The leak term of the feature is read through the valve's near-null flow gain,
// which depends on viscosity, so the indicator at failure falls with oil temperature; the
// sweep identifies the exponent p of (nu40/nu(T))^p that removes most of that scatter
// (a grid over [0, 1.5]), and the threshold is expressed in that compensated indicator.
// Supply pressure (supply_compensation): the healthy feature goes as 1 / p_s (the valve's null
// pressure sensitivity is proportional to p_s) and the leak term has its own dependence; the
// same sweep identifies both exponents, jointly with the temperature ones (a two-dimensional
// grid), and the threshold is then in the indicator compensated for both.
#include <cstdint>
#include <string>

#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/engine_config.hpp"

namespace ehsa::campaign {

// Values: config/life.yaml's failure section (campaign/settings.hpp).
struct FailureDefinition {
  double leak_flow_limit_m3_s = 0.0;  ///< leakage at the rated dP at failure (m^3/s)
  double rated_dp_pa = 0.0;           ///< rated supply (Pa)
  double k1_m3_s_pa() const { return leak_flow_limit_m3_s / rated_dp_pa; }
};

// Environment range of the pre/post-flight BIT (post-flight oil is warm; the BIT's cold lockout
// is 10 C). Values: config/life.yaml's environment section.
struct EnvironmentRange {
  double oil_temp_min_k = 0.0;     ///< (K)
  double oil_temp_max_k = 0.0;     ///< (K)
  double supply_nominal_pa = 0.0;  ///< (Pa)
  double supply_rel_sd = 0.0;      ///< relative sd of the supply pressure (1 sd)
};

struct FeatureThreshold {
  // For EngineConfig::failure: in indicator units, temperature-compensated with
  // temperature_exponent (when the sweep spans a temperature range), else in feature units.
  engine::FailureThreshold threshold;
  double temperature_exponent = 0.0;    ///< p of EngineConfig::temperature_exponent
  double feature_temperature_exponent = 0.0;  ///< q of ChainConfig::feature_temperature_exponent
  double feature_supply_exponent = 0.0;  ///< s_f of ChainConfig::feature_supply_exponent
  double supply_exponent = 0.0;          ///< s_i of ChainConfig::supply_exponent
  double supply_reference_pa = 0.0;      ///< p_ref: the environment's nominal supply (Pa)
  double failure_indicator_mean = 0.0;  ///< compensated indicator at failure, mean over BITs
  double failure_indicator_sd = 0.0;    ///< its BIT-to-BIT sd (the measurement noise there)
  double healthy_mean = 0.0;           ///< feature mean at the healthy leakage, same sweep
  double healthy_sd = 0.0;
  double failure_mean = 0.0;
  double failure_sd = 0.0;
  int samples = 0;
};

// The engine's BIT feature for one BIT run on a fresh plant at leakage k1 in `env`.
// NaN when the BIT did not produce a feature (e.g. cold lockout).
double bit_feature(const plant::EhsaParams& base, double k1_m3_s_pa, double oil_temp_k,
                   double supply_pa, const sim::BitConfig& bit,
                   const sim::EngineFrontSettings& engine, std::uint64_t seed);

// Runs `samples` BITs at the failure leakage and at the healthy leakage (k1 of `base`) with
// environment draws from `range`, on `jobs` threads (results independent of jobs).
// `engine`: the feature front end the engine computes the BIT feature with.
FeatureThreshold map_failure_to_feature(const plant::EhsaParams& base, const sim::BitConfig& bit,
                                        const sim::EngineFrontSettings& engine,
                                        const FailureDefinition& failure,
                                        const EnvironmentRange& range, int samples,
                                        std::uint64_t seed, int jobs,
                                        bool supply_compensation = false);

}  // namespace ehsa::campaign
