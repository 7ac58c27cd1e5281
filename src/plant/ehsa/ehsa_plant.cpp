#include "ehsa/plant/ehsa/ehsa_plant.hpp"

#include <cstdint>
#include <string>
#include <utility>

#include "ehsa/plant/ehsa/ehsa_sampled_model.hpp"
#include "ehsa/plant/sampled_plant.hpp"

namespace ehsa::plant {

void reject_plant_input(const char* name, double v, double lo, double hi, const char* unit) {
  reject_param_value(std::string("input.") + name, v, ParamInfo{lo, hi, unit, "-"});
}

unsigned EhsaSampledModel::profile_dependencies(std::string_view path) const {
  if (path == "controller.sample_period_s" || path_starts_with(path, "integrator."))
    throw ParameterError(std::string(path), 0.0,
                         "profile target (the sample grid and the integrator settings change "
                         "with set_params, not along a profile)");
  unsigned deps = EhsaModel::dependencies(path);
  // The LVDT filters' discretisation; the channels' noise and ranges are read every sample.
  if (path == "sensors.rod_lvdt.bandwidth_hz" || path == "sensors.rod_lvdt.damping" ||
      path == "sensors.spool_lvdt.bandwidth_hz" || path == "sensors.spool_lvdt.damping")
    deps |= kDepSensors;
  return deps;
}

EhsaModel::State EhsaSampledModel::initial_state() {
  const PlantInputs in0;
  ModelInputs mi;
  mi.supply_pa = in0.supply_pa;
  mi.return_pa = in0.return_pa;
  mi.temp_k = in0.oil_temp_k;
  ode_.set_inputs(mi);
  const auto x0 = ode_.rest_state(in0.supply_pa, in0.return_pa);
  configure_sensors();
  rod_lvdt_.reset(x0[EhsaModel::kRodPos] - x0[EhsaModel::kCasePos]);
  spool_lvdt_.reset(x0[EhsaModel::kSpool]);
  last_rod_true_ = rod_lvdt_.value();
  last_spool_true_ = spool_lvdt_.value();
  measured_pos_m_ = last_rod_true_;
  last_cmd_m_ = last_rod_true_;
  return x0;
}

struct EhsaPlant::Impl : SampledPlant<EhsaSampledModel> {
  using SampledPlant::SampledPlant;
};

EhsaPlant::EhsaPlant(const EhsaParams& p, std::uint64_t seed) {
  validate(p);
  impl_ = std::make_unique<Impl>(p, seed);
}
EhsaPlant::~EhsaPlant() = default;
EhsaPlant::EhsaPlant(EhsaPlant&&) noexcept = default;
EhsaPlant& EhsaPlant::operator=(EhsaPlant&&) noexcept = default;

ehsa::core::SensorFrame EhsaPlant::step(const PlantInputs& in) { return impl_->step(in); }

void EhsaPlant::set_params(const EhsaParams& p) {
  validate(p);
  impl_->set_params(p);
}

void EhsaPlant::set_profiles(std::vector<ParameterProfile> profiles) { impl_->set_profiles(profiles); }

const EhsaParams& EhsaPlant::params() const { return impl_->params(); }
const PlantTruth& EhsaPlant::truth() const { return impl_->truth(); }
double EhsaPlant::time_s() const { return impl_->time_s(); }
double EhsaPlant::sample_period_s() const { return impl_->sample_period_s(); }
IntegratorStats EhsaPlant::stats() const { return impl_->stats(); }

}  // namespace ehsa::plant
