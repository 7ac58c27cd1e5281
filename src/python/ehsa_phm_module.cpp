// ehsa_phm: the Python module (pybind11) of the onboard engine, the EHSA plant and the seed 000
// campaign. Host-only glue: every computation is the C++ libraries' own; this file only moves
// numbers between numpy arrays and the engine's frames and reports, so Python results are the
// C++ results bit for bit (tests/python/test_module.py checks them against the determinism
// vectors that the x86-64, aarch64 and Cortex-M7 builds also reproduce).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/failure.hpp"
#include "ehsa/campaign/settings.hpp"
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"
#include "ehsa/plant/errors.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/params_config.hpp"
#include "ehsa/sim/run.hpp"
#include "ehsa/sim/scenario_config.hpp"
#include "report_fields.hpp"

namespace py = pybind11;

namespace {

using ehsa::core::SensorFrame;
using ehsa::core::Status;
using ehsa::engine::HealthReport;
using ehsa::engine::MultiChainEngine;

// "key=value" assignments of a settings dict {"leakage.k1_m3_s_pa": 2e-13} or nested dicts
// {"leakage": {"k1_m3_s_pa": 2e-13}}: the loaders' own override syntax, so a bad key or value
// gets the same error (file, key, value, limit) as on the command line.
void flatten(const py::handle& obj, const std::string& prefix, std::vector<std::string>& out) {
  if (py::isinstance<py::dict>(obj)) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(obj)) {
      const std::string key = py::str(item.first);
      flatten(item.second, prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  std::string value;
  if (py::isinstance<py::bool_>(obj)) {
    value = obj.cast<bool>() ? "true" : "false";
  } else if (py::isinstance<py::float_>(obj)) {
    value = py::str(py::repr(obj));  // shortest round-trip text of the double
  } else {
    value = py::str(obj);
  }
  out.push_back(prefix + "=" + value);
}

std::vector<std::string> assignments(const py::object& settings) {
  std::vector<std::string> out;
  if (!settings.is_none()) flatten(settings, "", out);
  return out;
}

ehsa::plant::EhsaParams plant_params(const py::object& params) {
  ehsa::plant::EhsaParams p = ehsa::sim::load_builtin_params();
  ehsa::sim::apply_param_overrides(p, assignments(params));
  return p;
}

// The seed 000 campaign configuration: the built-in (or given) campaign, life, BIT and engine
// files, then settings {"campaign": {...}, "life": {...}, "bit": {...}, "engine": {...}}.
ehsa::campaign::CampaignConfig campaign_config(const py::object& settings, const py::dict& files) {
  ehsa::campaign::CampaignFiles f;
  for (const auto& item : files) {
    const std::string k = py::str(item.first), v = py::str(item.second);
    if (k == "campaign") f.campaign = v;
    else if (k == "life") f.life = v;
    else if (k == "bit") f.bit = v;
    else if (k == "engine") f.engine = v;
    else throw std::invalid_argument("files: unknown key '" + k + "' (campaign, life, bit, engine)");
  }
  ehsa::campaign::SelectionConfig sc;
  ehsa::campaign::CampaignConfig c = ehsa::campaign::load_campaign_config(f, &sc);
  if (!settings.is_none()) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(settings)) {
      const std::string file = py::str(item.first);
      std::vector<std::string> a;
      flatten(item.second, "", a);
      for (const std::string& s : a) ehsa::campaign::apply_setting(c, sc, file + ":" + s);
    }
  }
  ehsa::campaign::check_settings(c, sc, "settings");
  return c;
}

class Engine {
 public:
  explicit Engine(const ehsa::engine::EngineConfig& c) : engine_(std::make_unique<MultiChainEngine>()) {
    for (std::uint32_t k = 0; k < c.chain_count && k < ehsa::engine::kMaxChains; ++k)
      if (c.chains[k].growth_form == ehsa::prognosis::GrowthForm::kShape)
        throw std::invalid_argument(
            "engine configuration refused: growth_form 'shape' (chain " + std::to_string(k) +
            ") runs on the shape-estimating engine, which this module does not wrap; "
            "run it with ehsa-campaign");
      else if (c.chains[k].growth_form == ehsa::prognosis::GrowthForm::kClogging)
        throw std::invalid_argument(
            "engine configuration refused: growth_form 'clogging' (chain " + std::to_string(k) +
            ") runs on the filter-clogging engine (PhmClogEngine), which this module does not "
            "wrap");
    const Status s = engine_->init(c);
    if (s != Status::kOk)
      throw std::invalid_argument(std::string("engine configuration refused: ") +
                                  ehsa::core::to_string(s));
  }

  std::uint32_t chain_count() const { return engine_->chain_count(); }

  // A chain's settings a caller needs to read its reports: the failure threshold (in feature or
  // indicator units), the prediction step and horizon.
  py::dict chain_settings(std::uint32_t chain) const {
    if (chain >= engine_->chain_count()) throw std::invalid_argument("chain: no such chain");
    const ehsa::engine::ChainConfig& c = engine_->config().chains[chain];
    py::dict d;
    d["failure_units"] = c.failure.units == ehsa::engine::ThresholdUnits::kFeature ? "feature" : "indicator";
    d["failure_mean"] = c.failure.mean;
    d["failure_lower"] = c.failure.lower;
    d["failure_upper"] = c.failure.upper;
    d["prediction_dt_h"] = c.prediction_dt_h;
    d["horizon_steps"] = c.horizon_steps;
    d["particles"] = c.filter.particle_count;
    return d;
  }

  // One frame: values[c] for channels 0 .. len - 1.
  py::tuple step(std::uint64_t time_us, double usage_h, py::array_t<double, py::array::c_style | py::array::forcecast> values,
                 py::object valid, int phase, int window_id, int flags) {
    SensorFrame f = frame_of(time_us, usage_h, values.data(), static_cast<std::size_t>(values.size()),
                             valid, phase, window_id, flags);
    HealthReport r;
    const Status s = engine_->step(f, r);
    return py::make_tuple(static_cast<int>(s), report_dict(r));
  }

  // n frames: arrays of length n (values: n x channels). Returns the n reports as arrays.
  py::array step_batch(py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast> time_us,
                      py::array_t<double, py::array::c_style | py::array::forcecast> usage_h,
                      py::array_t<double, py::array::c_style | py::array::forcecast> values,
                      py::object valid, py::object phase, py::object window_id, py::object flags,
                      py::object out_dict) {
    const auto n = static_cast<std::size_t>(time_us.size());
    if (usage_h.size() != time_us.size()) throw std::invalid_argument("usage_h: length differs from time_us");
    if (values.ndim() != 2 || static_cast<std::size_t>(values.shape(0)) != n)
      throw std::invalid_argument("values: shape must be (n, channels) with n = len(time_us)");
    const auto channels = static_cast<std::size_t>(values.shape(1));
    if (channels > ehsa::core::kMaxChannels)
      throw std::invalid_argument("values: more than 64 channels");
    // An optional per-frame column: None (nullptr data), or n integers. (A default array_t is
    // an empty array, not a null handle: None is tracked by the pointer, not by the array.)
    using IntArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
    struct Column {
      IntArray array;
      const std::int64_t* data = nullptr;
    };
    const auto column = [n](const py::object& o, const char* name) {
      Column c;
      if (o.is_none()) return c;
      c.array = IntArray::ensure(o);
      if (!c.array || static_cast<std::size_t>(c.array.size()) != n)
        throw std::invalid_argument(std::string(name) + ": must be None or an array of length n");
      c.data = c.array.data();
      return c;
    };
    const Column valid_a = column(valid, "valid");
    const Column phase_a = column(phase, "phase");
    const Column window_a = column(window_id, "window_id");
    const Column flags_a = column(flags, "flags");
    ReportRecords out(n, engine_->chain_count(), out_dict);
    {
      const std::uint64_t* t = time_us.data();
      const double* u = usage_h.data();
      const double* v = values.data();
      const std::int64_t* va = valid_a.data;
      const std::int64_t* pa = phase_a.data;
      const std::int64_t* wa = window_a.data;
      const std::int64_t* fa = flags_a.data;
      const ehsa::core::ChannelMask all =
          channels == 64 ? ~ehsa::core::ChannelMask{0} : (ehsa::core::ChannelMask{1} << channels) - 1;
      py::gil_scoped_release release;
      SensorFrame f;
      HealthReport r;
      for (std::size_t k = 0; k < n; ++k) {
        f.time_us = t[k];
        f.usage_h = u[k];
        f.phase = static_cast<ehsa::core::Phase>(pa ? pa[k] : 0);
        f.flags = static_cast<std::uint8_t>(fa ? fa[k] : 0);
        f.window_id = static_cast<std::uint16_t>(wa ? wa[k] : 0);
        f.channel_count = static_cast<std::uint16_t>(channels);
        f.valid = va ? static_cast<ehsa::core::ChannelMask>(va[k]) : all;
        std::memcpy(f.value, v + k * channels, channels * sizeof(double));
        const Status s = engine_->step(f, r);
        out.set(k, r, static_cast<std::int32_t>(s));
      }
    }
    return out.array();
  }

  // Features given directly (no frames); with finish, every pending prediction is run to its
  // end after each one (as the determinism vectors are recorded).
  py::array step_feature_batch(py::array_t<double, py::array::c_style | py::array::forcecast> usage_h,
                              py::array_t<double, py::array::c_style | py::array::forcecast> feature,
                              std::uint32_t chain, bool finish, py::object oil_temp_k) {
    if (usage_h.size() != feature.size()) throw std::invalid_argument("usage_h and feature differ in length");
    py::array_t<double, py::array::c_style | py::array::forcecast> temp;
    const double* tk = nullptr;  // none: NaN, the engine's "no temperature"
    if (!oil_temp_k.is_none()) {
      temp = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(oil_temp_k);
      if (!temp || temp.size() != feature.size())
        throw std::invalid_argument("oil_temp_k: must be None or an array of the features' length");
      tk = temp.data();
    }
    if (chain >= engine_->chain_count()) throw std::invalid_argument("chain: no such chain");
    const auto n = static_cast<std::size_t>(feature.size());
    ReportRecords out(n, engine_->chain_count(), py::none());
    {
      const double* u = usage_h.data();
      const double* x = feature.data();
      py::gil_scoped_release release;
      HealthReport r;
      for (std::size_t k = 0; k < n; ++k) {
        const Status s = engine_->feed_feature(chain, u[k], x[k], r,
                                               tk ? tk[k] : std::numeric_limits<double>::quiet_NaN());
        for (int i = 0; i < 100000 && finish && (r.status & ehsa::engine::kHealthPredictionPending); ++i)
          (void)engine_->continue_prediction(r);
        out.set(k, r, static_cast<std::int32_t>(s));
      }
    }
    return out.array();
  }

  py::dict end_window() {
    HealthReport r;
    (void)engine_->end_window(r);
    return report_dict(r);
  }
  py::dict continue_prediction() {
    HealthReport r;
    (void)engine_->continue_prediction(r);
    return report_dict(r);
  }

 private:
  static SensorFrame frame_of(std::uint64_t time_us, double usage_h, const double* v, std::size_t n,
                              const py::object& valid, int phase, int window_id, int flags) {
    if (n > ehsa::core::kMaxChannels) throw std::invalid_argument("values: more than 64 channels");
    SensorFrame f;
    f.time_us = time_us;
    f.usage_h = usage_h;
    f.phase = static_cast<ehsa::core::Phase>(phase);
    f.window_id = static_cast<std::uint16_t>(window_id);
    f.flags = static_cast<std::uint8_t>(flags);
    f.channel_count = static_cast<std::uint16_t>(n);
    f.valid = valid.is_none() ? (n == 64 ? ~ehsa::core::ChannelMask{0}
                                         : (ehsa::core::ChannelMask{1} << n) - 1)
                              : valid.cast<ehsa::core::ChannelMask>();
    std::memcpy(f.value, v, n * sizeof(double));
    return f;
  }
  std::unique_ptr<MultiChainEngine> engine_;
};

py::dict run_scenario(const std::string& name, double duration_s, std::uint64_t seed,
                      const py::object& params, const std::string& scenarios_path) {
  const ehsa::plant::EhsaParams p = plant_params(params);
  const ehsa::sim::ScenarioSet set = scenarios_path.empty()
                                         ? ehsa::sim::load_builtin_scenarios()
                                         : ehsa::sim::load_scenarios_file(scenarios_path);
  ehsa::sim::RunOptions o;
  o.duration_s = duration_s;
  o.seed = seed;
  std::vector<ScenarioRow> rows;
  (void)ehsa::sim::run_scenario(p, set.find(name), o, [&rows](const ehsa::sim::SampleRecord& r) {
    rows.push_back(scenario_row(r));
  });
  return scenario_columns(rows);
}

}  // namespace

PYBIND11_MODULE(ehsa_phm, m) {
  m.doc() = "ehsa-phm: onboard PHM engine, EHSA plant and seed 000 campaign (C++ core)";
  py::register_exception<ehsa::sim::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<ehsa::plant::ParameterError>(m, "ParameterError", PyExc_ValueError);
  py::register_exception<ehsa::plant::SolverError>(m, "SolverError", PyExc_RuntimeError);

  py::dict channels;
  const char* names[] = {"pos_cmd_m", "pos_m", "spool_m", "current_a", "dp_pa",
                         "p1_pa", "p2_pa", "oil_temp_k", "supply_pa"};
  for (int i = 0; i < ehsa::core::kEhsaChannelCount; ++i) channels[names[i]] = i;
  m.attr("EHSA_CHANNELS") = channels;
  m.attr("PHASE_IDLE") = 0;
  m.attr("PHASE_BIT") = 1;
  m.attr("PHASE_FLIGHT") = 2;
  m.attr("FRAME_WINDOW_END") = static_cast<int>(ehsa::core::kFrameWindowEnd);
  m.def("report_dtype", &report_dtype, py::arg("chains") = 1,
        "numpy dtype of the reports of step_batch for an engine with this many chains");
  m.attr("HEALTH_PREDICTION_PENDING") = static_cast<int>(ehsa::engine::kHealthPredictionPending);

  m.def("ehsa_frame_defaults", [] {
    const SensorFrame f = ehsa::core::pack(ehsa::core::EhsaSample{});
    std::vector<double> v(f.value, f.value + f.channel_count);
    py::array_t<double> values = vector_array<double>(v.size());
    std::memcpy(values.mutable_data(), v.data(), v.size() * sizeof(double));
    return py::make_tuple(values,
                          static_cast<std::uint64_t>(f.valid));
  }, "values and validity mask of a default EHSA frame (core::pack(EhsaSample{}))");

  py::class_<ehsa::core::Rng>(m, "Rng", "the core's seeded generator (core/rng.hpp)")
      .def(py::init<std::uint64_t, std::uint64_t>(), py::arg("seed"), py::arg("stream") = 0)
      .def("next_u64", &ehsa::core::Rng::next_u64)
      .def("uniform", [](ehsa::core::Rng& r) { return r.uniform(); })
      .def("normal", [](ehsa::core::Rng& r) { return r.normal(); });

  m.def("synthetic_history", [](std::uint64_t seed) {
    ehsa::eval::SyntheticHistoryConfig c;
    c.seed = seed;
    const auto h = ehsa::eval::make_synthetic_history(c);
    py::array_t<double> u = vector_array<double>(h.size()), x = vector_array<double>(h.size()),
                        d = vector_array<double>(h.size());
    for (std::size_t k = 0; k < h.size(); ++k) {
      u.mutable_data()[k] = h[k].usage_h;
      x.mutable_data()[k] = h[k].feature;
      d.mutable_data()[k] = h[k].true_indicator;
    }
    py::dict out;
    out["usage_h"] = u;
    out["feature"] = x;
    out["true_indicator"] = d;
    return out;
  }, py::arg("seed") = 1, "eval::make_synthetic_history with the default configuration");

  py::class_<Engine>(m, "Engine", "the onboard engine (engine::MultiChainEngine)")
      .def_static("synthetic", [](std::uint64_t seed) {
        return std::make_unique<Engine>(ehsa::eval::synthetic_engine_config(seed));
      }, py::arg("seed") = 7, "eval::synthetic_engine_config(seed): the engine of the determinism vectors")
      .def_static("campaign", [](const py::object& settings, const py::object& params, const py::dict& files,
                                 int jobs) {
        ehsa::campaign::CampaignConfig c = campaign_config(settings, files);
        const ehsa::plant::EhsaParams p = plant_params(params);
        const auto t = ehsa::campaign::map_failure_to_feature(
            p, c.bit, c.engine.front, c.failure, c.life.environment, c.threshold_samples, c.seed, jobs);
        return std::make_unique<Engine>(ehsa::campaign::campaign_engine_config(c, t));
      }, py::arg("settings") = py::none(), py::arg("params") = py::none(), py::arg("files") = py::dict(),
         py::arg("jobs") = 1,
         "the seed 000 campaign's engine: settings as {file: {key: value}} over config/*.yaml, "
         "the failure threshold mapped by the plant as the campaign does")
      .def_property_readonly("chain_count", &Engine::chain_count)
      .def("chain_settings", &Engine::chain_settings, py::arg("chain") = 0)
      .def("step", &Engine::step, py::arg("time_us"), py::arg("usage_h"), py::arg("values"),
           py::arg("valid") = py::none(), py::arg("phase") = 0, py::arg("window_id") = 0,
           py::arg("flags") = 0, "one frame -> (status code, report dict)")
      .def("step_batch", &Engine::step_batch, py::arg("time_us"), py::arg("usage_h"), py::arg("values"),
           py::arg("valid") = py::none(), py::arg("phase") = py::none(),
           py::arg("window_id") = py::none(), py::arg("flags") = py::none(),
           py::arg("out") = py::none(),
           "n frames (values: n x channels) -> structured array of n reports (the C++ layout; "
           "fields as views: r['usage_h'], r['chains']['rul_median_h'][:, 0], r['step_status']); "
           "out: the array of an earlier call with the same n, written again in place")
      .def("step_feature_batch", &Engine::step_feature_batch, py::arg("usage_h"), py::arg("feature"),
           py::arg("chain") = 0, py::arg("finish_predictions") = false,
           py::arg("oil_temp_k") = py::none(),
           "features given directly (a chain's feature per window, e.g. a campaign history's), "
           "with the window's oil temperature for the compensation -> structured array of reports")
      .def("end_window", &Engine::end_window)
      .def("continue_prediction", &Engine::continue_prediction);

  m.def("run_scenario", &run_scenario, py::arg("name"), py::arg("duration_s") = -1.0,
        py::arg("seed") = 1, py::arg("params") = py::none(), py::arg("scenarios_file") = "",
        "a plant scenario (config/scenarios.yaml) -> dict of numpy arrays, ehsa-sim's CSV columns");

  m.def("run_campaign", [](const std::string& out_dir, const py::object& settings,
                           const py::object& params, const py::dict& files, int jobs) {
    ehsa::campaign::CampaignConfig c = campaign_config(settings, files);
    c.jobs = jobs;
    const ehsa::plant::EhsaParams p = plant_params(params);
    ehsa::campaign::CampaignResult r;
    {
      py::gil_scoped_release release;
      r = ehsa::campaign::run_campaign(p, c);
    }
    std::filesystem::create_directories(out_dir);
    (void)ehsa::campaign::write_campaign(r, c, out_dir);
    std::ifstream in(out_dir + "/summary.json");
    std::stringstream text;
    text << in.rdbuf();
    return py::module_::import("json").attr("loads")(text.str());
  }, py::arg("out_dir"), py::arg("settings") = py::none(), py::arg("params") = py::none(),
     py::arg("files") = py::dict(), py::arg("jobs") = 1,
     "the seed 000 campaign (ehsa-campaign run) -> summary.json as a dict; CSVs in out_dir");
}
