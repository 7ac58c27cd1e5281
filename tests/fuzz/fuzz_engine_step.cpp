// libFuzzer target: PhmEngine::step / step_feature / continue_prediction driven by arbitrary
// byte strings. The input is a program: byte 0 picks the configuration, then records of one
// opcode byte plus operands:
//   op 0: a BIT-like frame (spool and dP from int16 operands, phase and bit id from bytes),
//   op 1: a frame whose channels, clock and validity are raw bit patterns (NaN, Inf, denormals,
//         time going backwards, invalid channels: everything the link may deliver),
//   op 2: step_feature(usage += byte / 4 h, feature from a byte or raw bits),
//   op 3: continue_prediction().
// The engine is re-initialised per input, so every crash reproduces from its input alone.
// Besides ASan/UBSan it checks the engine's documented invariants after every call:
// Status within the enum, frames_rejected and feature_count never decrease, the alarm is
// latched, a frame flagged as dropped changes no feature, returns a non-kOk Status and is
// counted once under one cause, channel bits come with their channels, a tainted BIT run
// yields no feature and is counted once, probabilities stay in [0, 1].
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/eval/synthetic_history.hpp"

namespace {

namespace eng = ehsa::engine;
using ehsa::core::SensorFrame;
using ehsa::core::Status;

class Reader {
 public:
  Reader(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  std::uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(u8()) << (8 * k);
    return v;
  }
  double raw_double() {
    const std::uint64_t b = u64();
    double x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t i_ = 0;
};

// Configuration 0 is the reference one (1000 particles); configuration 1 is small enough that
// the fuzzer reaches detection and prognosis in a few hundred operations.
eng::EngineConfig make_config(int which) {
  eng::EngineConfig c = ehsa::eval::synthetic_engine_config(7);
  if (which == 1) {
    // The smallest baseline the 95 % empirical quantile accepts (N (1 - q) >= 1) and a short
    // window, so an alarm needs ~ 25 features.
    c.chains[0].detector.baseline_count = 20;
    c.chains[0].detector.window = 5;
    c.chains[0].filter.particle_count = 32;
    c.chains[0].horizon_steps = 20;
    c.prediction_budget = 100;
    c.chains[0].pressure_gain.settle_s = 0.002;
    c.chains[0].pressure_gain.gain.min_samples = 3;
    c.chains[0].pressure_gain.gain.min_dp_spread_pa = 1.0;
    c.chains[0].rul_summary.histogram_bins = 10;
  }
  return c;
}

eng::PhmEngine g_engine;  // large: static storage, as on target
eng::EngineConfig g_configs[2] = {make_config(0), make_config(1)};

bool valid_status(Status s) { return static_cast<int>(s) <= static_cast<int>(Status::kEmpty); }
bool in_unit(double p) { return !(p < 0.0) && !(p > 1.0); }  // NaN passes: checked elsewhere
// A probability that is a sum of n normalised weights: 1 up to the rounding of the sum
// (|error| <= n eps, rul_summary.hpp "1 up to rounding"); the first fuzz run found
// 1 + 3 ulp for rul_beyond_horizon with 32 particles. 1e-12 covers n = 1000 (2.2e-13).
bool in_unit_rounded(double p) { return !(p < -1e-12) && !(p > 1.0 + 1e-12); }

constexpr std::uint32_t kDropBits =
    eng::kHealthFrameNonFinite | eng::kHealthFrameInvalid | eng::kHealthFrameTimeBackwards |
    eng::kHealthFrameOutOfRange | eng::kHealthFrameJump | eng::kHealthFrameStuck |
    eng::kHealthFrameUsageInvalid;
constexpr std::uint32_t kChannelBits = eng::kHealthFrameOutOfRange | eng::kHealthFrameJump |
                                       eng::kHealthFrameStuck | eng::kHealthFrameReanchored |
                                       eng::kHealthOilTempRejected;
constexpr std::uint32_t kTaintBits = eng::kTaintReanchored | eng::kTaintStuck |
                                     eng::kTaintTimeGap | eng::kTaintBadShare |
                                     eng::kTaintNoTemperature;

std::uint32_t by_cause(const eng::HealthReport& r) {
  return r.rejected_invalid + r.rejected_non_finite + r.rejected_time + r.rejected_usage +
         r.rejected_range + r.rejected_jump + r.rejected_stuck;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const int which = in.u8() & 1;
  EHSA_FUZZ_CHECK(g_engine.init(g_configs[which]) == Status::kOk);  // both are valid
  eng::HealthReport r{};
  std::uint64_t time_us = 0;
  double usage_h = 0.0;
  std::uint32_t rejected = 0, features = 0, tainted = 0;
  bool alarm = false;
  for (int ops = 0; ops < 4096 && !in.empty(); ++ops) {
    const std::uint8_t op = in.u8() & 3;
    Status s = Status::kOk;
    bool frame_step = false;
    if (op == 0) {
      SensorFrame f = ehsa::core::pack(ehsa::core::EhsaSample{});
      time_us += 1000u + (in.u8() & 7u);
      f.time_us = time_us;
      const std::uint8_t ph = in.u8();
      f.phase = (ph & 1) ? ehsa::core::Phase::kBit : ehsa::core::Phase::kIdle;
      f.window_id = static_cast<std::uint16_t>(ph >> 4);
      f.value[ehsa::core::kChSpool] = 40e-6 * static_cast<std::int16_t>(in.u16()) / 32768.0;
      f.value[ehsa::core::kChDp] = 2e11 * f.value[ehsa::core::kChSpool] + 1e3 * static_cast<std::int16_t>(in.u16());
      f.value[ehsa::core::kChPos] = 0.01;
      f.usage_h = usage_h;
      frame_step = true;
      s = g_engine.step(f, r);
    } else if (op == 1) {
      SensorFrame f = ehsa::core::pack(ehsa::core::EhsaSample{});
      f.time_us = in.u64();
      f.value[ehsa::core::kChPosCmd] = in.raw_double();
      f.value[ehsa::core::kChPos] = in.raw_double();
      f.value[ehsa::core::kChSpool] = in.raw_double();
      f.value[ehsa::core::kChDp] = in.raw_double();
      f.value[ehsa::core::kChOilTemp] = in.raw_double();
      f.usage_h = in.raw_double();
      f.valid = static_cast<std::uint32_t>(in.u16());
      const std::uint8_t ph = in.u8();
      f.phase = static_cast<ehsa::core::Phase>(ph % 3);
      f.window_id = static_cast<std::uint16_t>(ph >> 2);
      frame_step = true;
      s = g_engine.step(f, r);
    } else if (op == 2) {
      const std::uint8_t b = in.u8();
      usage_h += b / 4.0;
      const double feature = (b & 0x80) ? in.raw_double() : 2e11 * (1.0 - (b & 0x7f) / 200.0);
      s = g_engine.step_feature(usage_h, feature, r);
    } else {
      s = g_engine.continue_prediction(r);
    }
    EHSA_FUZZ_CHECK(valid_status(s));
    EHSA_FUZZ_CHECK(r.frames_rejected >= rejected && r.chains[0].feature_count >= features);
    EHSA_FUZZ_CHECK(!(frame_step && (r.status & kDropBits)) || r.chains[0].feature_count == features);
    EHSA_FUZZ_CHECK(!alarm || r.chains[0].alarm);  // latched until init
    EHSA_FUZZ_CHECK(!r.chains[0].rul_valid || in_unit_rounded(r.chains[0].rul_beyond_horizon));
    EHSA_FUZZ_CHECK(in_unit(r.chains[0].confidence));
    EHSA_FUZZ_CHECK(static_cast<int>(r.chains[0].detector_state) <= 3);
    // A dropped frame says so in its Status and is counted exactly once, under one cause.
    EHSA_FUZZ_CHECK(!(frame_step && (r.status & kDropBits)) ||
                    (s != Status::kOk && r.frames_rejected == rejected + 1));
    EHSA_FUZZ_CHECK(by_cause(r) == r.frames_rejected);
    // Channel bits name their channels (a re-anchored usage clock names none); nothing else
    // names one.
    EHSA_FUZZ_CHECK(!(r.status & (kChannelBits & ~eng::kHealthFrameReanchored)) ||
                    r.channels != 0);
    EHSA_FUZZ_CHECK(r.channels == 0 ||
                    (r.status & (kChannelBits | eng::kHealthFrameInvalid)) != 0);
    EHSA_FUZZ_CHECK((r.channels & ~ehsa::core::kEhsaAllChannels) == 0);
    // A tainted run gives no feature and is counted once; taint causes are known bits.
    EHSA_FUZZ_CHECK(r.bits_tainted >= tainted);
    EHSA_FUZZ_CHECK(!(r.status & eng::kHealthBitTainted) ||
                    (!r.chains[0].feature_new && r.chains[0].feature_count == features &&
                     r.bits_tainted == tainted + 1 && r.bit_taint != 0));
    EHSA_FUZZ_CHECK((r.bit_taint & ~kTaintBits) == 0);
    rejected = r.frames_rejected;
    features = r.chains[0].feature_count;
    tainted = r.bits_tainted;
    alarm = r.chains[0].alarm;
  }
  return 0;
}
