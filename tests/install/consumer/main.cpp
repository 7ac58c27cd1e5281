// A downstream rig project: links the installed libraries and calls compiled code of each:
// ehsa::sim loads the built-in plant configuration (YAML), ehsa::plant runs a short closed-loop
// step sequence, ehsa::core's engine is initialised and steps the plant's frames, ehsa::eval
// computes a prognostic metric.
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/prognostic_metrics.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/sim/params_config.hpp"

namespace {
ehsa::engine::PhmEngine g_engine;  // large: static storage, as on a target
}

int main() {
  try {
    // ehsa::sim: the embedded reference configuration through the YAML loader.
    const ehsa::plant::EhsaParams params = ehsa::sim::load_builtin_params();
    // ehsa::plant: 50 ms of the reference plant (CVODE) on a small position command.
    ehsa::plant::EhsaPlant plant(params, 1);
    ehsa::plant::PlantInputs in;
    in.pos_cmd_m = 1e-3;
    std::vector<ehsa::core::SensorFrame> frames;
    for (int i = 0; i < 50; ++i) frames.push_back(plant.step(in));
    if (!(plant.time_s() > 0.0) || !std::isfinite(frames.back().value[ehsa::core::kChPos])) {
      std::printf("consumer: FAILED: plant step\n");
      return 1;
    }
    // ehsa::core: the engine, initialised with a threshold, steps the plant's frames.
    ehsa::engine::EngineConfig ec = ehsa::engine::default_engine_config();
    ehsa::engine::FailureThreshold& t = ec.chains[0].failure;
    t.mean = t.lower = t.upper = 1e-12;
    if (g_engine.init(ec) != ehsa::core::Status::kOk) {
      std::printf("consumer: FAILED: engine init\n");
      return 1;
    }
    ehsa::engine::HealthReport r;
    for (const auto& f : frames) (void)g_engine.step(f, r);
    if (r.time_us != frames.back().time_us) {
      std::printf("consumer: FAILED: engine step\n");
      return 1;
    }
    // ehsa::eval: relative accuracy of a prediction 10 % off.
    const double ra =
        ehsa::eval::relative_accuracy(ehsa::eval::RulPrediction::point(100.0, 90.0), 200.0);
    if (!(std::fabs(ra - 0.9) < 1e-12)) {
      std::printf("consumer: FAILED: eval metric %g\n", ra);
      return 1;
    }
    std::printf("consumer: ok (plant %.3f s, pos %.3g m, %u frames to the engine, RA %.2f)\n",
                plant.time_s(), frames.back().value[ehsa::core::kChPos], static_cast<unsigned>(frames.size()), ra);
    return 0;
  } catch (const std::exception& e) {
    std::printf("consumer: FAILED: %s\n", e.what());
    return 1;
  }
}
