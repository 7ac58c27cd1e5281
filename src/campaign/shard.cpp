#include "ehsa/campaign/shard.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include "ehsa/link/crc32.hpp"
#include "ehsa/sim/config_error.hpp"

namespace ehsa::campaign {

namespace {

constexpr char kMagic[16] = "EHSA-SHARD-v1\n";

// Structs written as bytes: plain data only. LifeHistory is written field by field; its size
// is pinned so that a new field cannot be left out of the file unnoticed.
static_assert(std::is_trivially_copyable_v<FlightRecord>);
static_assert(std::is_trivially_copyable_v<Flight>);
static_assert(std::is_trivially_copyable_v<HistoryMetrics>);
static_assert(std::is_trivially_copyable_v<FeatureThreshold>);
static_assert(std::is_trivially_copyable_v<engine::EngineConfig>);
static_assert(std::is_trivially_copyable_v<MetricsConfig>);
static_assert(sizeof(LifeHistory) == 80 + sizeof(std::vector<Flight>),
              "LifeHistory changed: write and read its new fields in shard.cpp");

// Changes when any struct written as bytes changes size: a file of another build is refused.
std::uint64_t layout_fingerprint() {
  std::uint64_t f = 1469598103934665603ull;
  for (std::uint64_t s : {sizeof(FlightRecord), sizeof(Flight), sizeof(HistoryMetrics),
                          sizeof(FeatureThreshold), sizeof(engine::EngineConfig),
                          sizeof(LifeHistory), sizeof(engine::HealthReport)}) {
    f = (f ^ s) * 1099511628211ull;
  }
  return f;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const char*>(p);
    buf_.insert(buf_.end(), b, b + n);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  const std::vector<char>& data() const { return buf_; }

 private:
  std::vector<char> buf_;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, std::string file) : b_(b), file_(std::move(file)) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  void bytes(void* p, std::size_t n) {
    if (n > b_.size() - at_) fail("truncated");
    std::memcpy(p, b_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = get<std::uint64_t>();
    if (n > (b_.size() - at_) / sizeof(T)) fail("truncated (a count beyond the file)");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n > 0) bytes(v.data(), v.size() * sizeof(T));
    return v;
  }
  std::string str() {
    const auto n = get<std::uint64_t>();
    if (n > b_.size() - at_) fail("truncated (a text beyond the file)");
    std::string s(static_cast<std::size_t>(n), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("shard file " + file_ + ": " + why);
  }

 private:
  const std::vector<char>& b_;
  std::string file_;
  std::size_t at_ = 0;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_threshold(const FeatureThreshold& a, const FeatureThreshold& b) {
  return a.threshold.units == b.threshold.units && same_bits(a.threshold.mean, b.threshold.mean) &&
         same_bits(a.threshold.sd, b.threshold.sd) && same_bits(a.threshold.lower, b.threshold.lower) &&
         same_bits(a.threshold.upper, b.threshold.upper) &&
         same_bits(a.temperature_exponent, b.temperature_exponent) &&
         same_bits(a.feature_temperature_exponent, b.feature_temperature_exponent) &&
         same_bits(a.feature_supply_exponent, b.feature_supply_exponent) &&
         same_bits(a.supply_exponent, b.supply_exponent) &&
         same_bits(a.supply_reference_pa, b.supply_reference_pa) &&
         same_bits(a.failure_indicator_mean, b.failure_indicator_mean) &&
         same_bits(a.failure_indicator_sd, b.failure_indicator_sd) &&
         same_bits(a.healthy_mean, b.healthy_mean) && same_bits(a.healthy_sd, b.healthy_sd) &&
         same_bits(a.failure_mean, b.failure_mean) && same_bits(a.failure_sd, b.failure_sd) &&
         a.samples == b.samples;
}

// The leakage chain's settings that the campaign's files and options decide (campaign_engine_
// config): those of the shards' run and those the merge's settings give must agree, or the
// summary would describe another campaign than the one that ran. Field by field (a struct's
// padding bytes are not comparable).
bool same_chain_settings(const engine::ChainConfig& a, const engine::ChainConfig& b) {
  return a.detector.baseline_count == b.detector.baseline_count &&
         same_bits(a.detector.confidence_level, b.detector.confidence_level) &&
         a.detector.persistence_k == b.detector.persistence_k &&
         a.detector.persistence_n == b.detector.persistence_n &&
         a.filter.particle_count == b.filter.particle_count &&
         a.filter.adaptation.enabled == b.filter.adaptation.enabled &&
         same_bits(a.indicator_noise_sd_per_sqrt_h, b.indicator_noise_sd_per_sqrt_h) &&
         same_bits(a.growth_noise_sd_per_sqrt_h, b.growth_noise_sd_per_sqrt_h) &&
         same_bits(a.measurement_sd_relative, b.measurement_sd_relative) &&
         same_bits(a.temperature_exponent, b.temperature_exponent) &&
         same_bits(a.feature_temperature_exponent, b.feature_temperature_exponent) &&
         same_bits(a.feature_supply_exponent, b.feature_supply_exponent) &&
         same_bits(a.supply_exponent, b.supply_exponent) &&
         same_bits(a.supply_reference_pa, b.supply_reference_pa) &&
         same_bits(a.prediction_dt_h, b.prediction_dt_h) && a.horizon_steps == b.horizon_steps &&
         a.growth_form == b.growth_form;
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return sim::ConfigError("--shard", 0, 0, "", "'" + text + "': " + why);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad("expected K/N, e.g. 2/4");
  const auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad("K and N must be whole numbers");
    return std::stoi(s);
  };
  const int k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (n < 1 || n > 10000) throw bad("N must be in [1, 10000]");
  if (k < 1 || k > n) throw bad("K must be in [1, N]");
  return ShardSpec{k - 1, n};
}

std::string shard_file_name(const ShardSpec& s) {
  return "shard-" + std::to_string(s.index + 1) + "-of-" + std::to_string(s.count) + ".bin";
}

void write_shard(const CampaignResult& r, const CampaignConfig& c, const std::string& path) {
  Writer w;
  w.bytes(kMagic, sizeof kMagic);
  w.put(layout_fingerprint());
  w.put(static_cast<std::int32_t>(c.shard_index));
  w.put(static_cast<std::int32_t>(c.shard_count));
  w.put(static_cast<std::int32_t>(c.degraded_histories));
  w.put(static_cast<std::int32_t>(c.healthy_histories));
  w.put(c.seed);
  w.put(r.threshold);
  w.put(r.engine_config);
  w.put(c.metrics);
  w.put(c.failure.leak_flow_limit_m3_s);
  w.put(c.failure.rated_dp_pa);
  std::vector<std::uint64_t> mine;
  for (std::size_t i = 0; i < r.histories.size(); ++i)
    if (i % static_cast<std::size_t>(c.shard_count) == static_cast<std::size_t>(c.shard_index))
      mine.push_back(i);
  w.put(static_cast<std::uint64_t>(mine.size()));
  for (std::uint64_t i : mine) {
    const HistoryResult& h = r.histories[i];
    w.put(i);
    w.put(h.history.id);
    w.put(h.history.degraded);
    w.put(h.history.shape);
    w.put(h.history.power_exponent);
    w.put(h.history.saturating_steepness);
    w.put(h.history.temp_class);
    w.put(h.history.dp_fault);
    w.put(h.history.dp_fault_h);
    w.put(h.history.dp_offset_pa);
    w.put(h.history.dp_drift_pa_per_h);
    w.put(h.history.onset_h);
    w.put(h.history.eol_h);
    w.vec(h.history.flights);
    w.vec(h.flights);
    w.put(h.metrics);
    w.put(h.failed);
    w.str(h.failure_message);
    w.put(static_cast<std::int64_t>(h.plant_samples));
  }
  const auto& d = w.data();
  const std::uint32_t crc =
      link::crc32(reinterpret_cast<const std::uint8_t*>(d.data()), d.size());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(d.data(), static_cast<std::streamsize>(d.size()));
  out.write(reinterpret_cast<const char*>(&crc), sizeof crc);
  out.close();
  if (!out) throw std::runtime_error("cannot write shard file " + path);
}

CampaignResult merge_shards(const std::vector<std::string>& paths, const CampaignConfig& c) {
  if (paths.empty()) throw std::runtime_error("merge: no shard files given");
  CampaignResult r;
  const std::size_t total =
      static_cast<std::size_t>(c.degraded_histories) + static_cast<std::size_t>(c.healthy_histories);
  r.histories.resize(total);
  std::vector<bool> filled(total, false);
  std::vector<bool> seen_shard;
  int count = -1;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("merge: cannot open shard file " + path);
    std::vector<char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Reader rd(b, path);
    if (b.size() < sizeof kMagic + sizeof(std::uint32_t) ||
        std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
      rd.fail("not a campaign shard file");
    std::uint32_t crc = 0;
    std::memcpy(&crc, b.data() + b.size() - sizeof crc, sizeof crc);
    b.resize(b.size() - sizeof crc);
    if (link::crc32(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()) != crc)
      rd.fail("CRC mismatch (damaged or truncated)");
    char magic[sizeof kMagic];
    rd.bytes(magic, sizeof magic);
    if (rd.get<std::uint64_t>() != layout_fingerprint())
      rd.fail("written by another build of ehsa-campaign (the layout differs)");
    const auto index = rd.get<std::int32_t>();
    const auto n = rd.get<std::int32_t>();
    const auto degraded = rd.get<std::int32_t>();
    const auto healthy = rd.get<std::int32_t>();
    const auto seed = rd.get<std::uint64_t>();
    if (degraded != c.degraded_histories || healthy != c.healthy_histories || seed != c.seed)
      rd.fail("another campaign (" + std::to_string(degraded) + " degraded, " +
              std::to_string(healthy) + " healthy, seed " + std::to_string(seed) +
              "; the merge's settings say " + std::to_string(c.degraded_histories) + ", " +
              std::to_string(c.healthy_histories) + ", " + std::to_string(c.seed) + ")");
    if (count == -1) {
      count = n;
      seen_shard.assign(static_cast<std::size_t>(n), false);
    } else if (n != count) {
      rd.fail("shard of " + std::to_string(n) + ", the others are of " + std::to_string(count));
    }
    if (index < 0 || index >= n || seen_shard[static_cast<std::size_t>(index)])
      rd.fail("shard " + std::to_string(index + 1) + " given twice or out of range");
    seen_shard[static_cast<std::size_t>(index)] = true;
    const auto threshold = rd.get<FeatureThreshold>();
    const auto engine_config = rd.get<engine::EngineConfig>();
    const auto metrics = rd.get<MetricsConfig>();
    const auto failure_limit = rd.get<double>();
    const auto failure_dp = rd.get<double>();
    if (path == paths.front()) {
      r.threshold = threshold;
      r.engine_config = engine_config;
    } else if (!same_threshold(threshold, r.threshold) ||
               !same_chain_settings(engine_config.chains[0], r.engine_config.chains[0])) {
      rd.fail("its failure threshold or engine settings differ from " + paths.front() +
              "'s (a run with other settings or parameters)");
    }
    if (!same_chain_settings(campaign_engine_config(c, threshold).chains[0],
                             engine_config.chains[0]) ||
        !same_bits(metrics.alpha_lambda_alpha, c.metrics.alpha_lambda_alpha) ||
        !same_bits(metrics.lambda, c.metrics.lambda) || !same_bits(metrics.beta, c.metrics.beta) ||
        !same_bits(metrics.horizon_alpha, c.metrics.horizon_alpha) ||
        !same_bits(failure_limit, c.failure.leak_flow_limit_m3_s) ||
        !same_bits(failure_dp, c.failure.rated_dp_pa))
      rd.fail("its run had other settings than the merge is given (give merge the run's "
              "--setting and --*-config options)");
    const auto histories = rd.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < histories; ++k) {
      const auto i = rd.get<std::uint64_t>();
      if (i >= total || filled[i] ||
          i % static_cast<std::uint64_t>(n) != static_cast<std::uint64_t>(index))
        rd.fail("history " + std::to_string(i) + " is not this shard's or came twice");
      filled[i] = true;
      HistoryResult& h = r.histories[i];
      h.history.id = rd.get<int>();
      h.history.degraded = rd.get<bool>();
      h.history.shape = rd.get<GrowthShape>();
      h.history.power_exponent = rd.get<double>();
      h.history.saturating_steepness = rd.get<double>();
      h.history.temp_class = rd.get<TempClass>();
      h.history.dp_fault = rd.get<bool>();
      h.history.dp_fault_h = rd.get<double>();
      h.history.dp_offset_pa = rd.get<double>();
      h.history.dp_drift_pa_per_h = rd.get<double>();
      h.history.onset_h = rd.get<double>();
      h.history.eol_h = rd.get<double>();
      h.history.flights = rd.vec<Flight>();
      h.flights = rd.vec<FlightRecord>();
      h.metrics = rd.get<HistoryMetrics>();
      h.failed = rd.get<bool>();
      h.failure_message = rd.str();
      h.plant_samples = static_cast<long>(rd.get<std::int64_t>());
    }
  }
  for (std::size_t s = 0; s < seen_shard.size(); ++s)
    if (!seen_shard[s])
      throw std::runtime_error("merge: shard " + std::to_string(s + 1) + " of " +
                               std::to_string(count) + " is missing");
  for (std::size_t i = 0; i < total; ++i)
    if (!filled[i])
      throw std::runtime_error("merge: history " + std::to_string(i) + " is in no shard file");
  r.aggregate = aggregate_metrics(r.histories);
  for (const auto& h : r.histories) r.plant_samples += h.plant_samples;
  return r;
}

}  // namespace ehsa::campaign
