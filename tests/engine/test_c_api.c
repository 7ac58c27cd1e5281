/* The engine through its C interface, from a C translation unit: static storage, a synthetic
 * falling feature, then checks that the alarm latches and a RUL comes out. Prints
 * "c api: ok" on success (ctest matches it). */
#include <math.h>
#include <stdio.h>

#include "ehsa/engine/ehsa_engine.h"

#define CHECK(cond, msg)                                  \
  do {                                                    \
    if (!(cond)) {                                        \
      fprintf(stderr, "c api: FAILED: %s\n", msg);        \
      return 1;                                           \
    }                                                     \
  } while (0)

static _Alignas(64) unsigned char storage[1 << 20];
static _Alignas(64) unsigned char spare[1 << 20]; /* for the refused creations */

/* Deterministic noise in [-1, 1] (a 64-bit LCG): no libc rand(). */
static double noise(unsigned long long* s) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

int main(void) {
  ehsa_engine_config cfg;
  ehsa_engine* engine = NULL;
  ehsa_health_report r;
  unsigned long long s = 1;
  int k, rc;
  CHECK(ehsa_engine_storage_size() <= sizeof storage, "storage too small");
  CHECK(ehsa_engine_storage_align() <= 64, "alignment");
  CHECK(ehsa_engine_default_config(&cfg) == EHSA_OK, "default config");
  rc = ehsa_engine_create(storage, sizeof storage, &cfg, &engine);
  CHECK(rc == EHSA_INVALID_ARGUMENT && engine == NULL, "init must refuse an unset threshold");
  CHECK(ehsa_status_string(rc)[0] != '\0', "status string");

  cfg.chains[0].direction = EHSA_DIRECTION_FALLING; /* this synthetic feature falls with the fault */
  cfg.chains[0].failure_mean = cfg.chains[0].failure_lower = cfg.chains[0].failure_upper = 1.0e11; /* 50 % of 2e11 */
  cfg.chains[0].growth_rate_prior_sd = 0.02;
  cfg.chains[0].indicator_noise_sd_per_sqrt_h = 5e-4;
  cfg.chains[0].growth_noise_sd_per_sqrt_h = 1e-4;
  cfg.chains[0].particle_count = 500;
  cfg.chains[0].horizon_steps = 400;
  cfg.chains[0].prediction_dt_h = 5.0;
  CHECK(ehsa_engine_create(storage, sizeof storage, &cfg, &engine) == EHSA_OK, "create");
  CHECK(ehsa_engine_step_feature(engine, 0, 1.0, NAN, &r) == EHSA_NOT_FINITE, "NaN refused");

  for (k = 1; k <= 320; ++k) {
    const double t = 2.0 * k;
    const double d = t <= 240.0 ? 0.0 : 0.005 * exp(0.01 * (t - 240.0));
    const double f = 2.0e11 * (1.0 - d) * (1.0 + 0.01 * 1.7 * noise(&s));
    rc = ehsa_engine_step_feature(engine, 0, t, f, &r);
    CHECK(rc == EHSA_OK, "step_feature");
    while (r.status & (1u << 7)) CHECK(ehsa_engine_continue_prediction(engine, &r) == EHSA_OK,
                                       "continue");
  }
  CHECK(r.chains[0].alarm == 1, "alarm latched");
  CHECK(r.chains[0].alarm_usage_h > 240.0, "no alarm before the fault starts");
  CHECK(r.chains[0].rul_valid == 1, "rul valid");
  CHECK(r.chains[0].rul_lower_h <= r.chains[0].rul_median_h, "interval ordered");
  /* Error paths: every bad argument is refused with a code, nothing crashes. */
  CHECK(ehsa_engine_step(NULL, NULL, &r) == EHSA_INVALID_ARGUMENT, "null engine");
  CHECK(ehsa_engine_step_feature(NULL, 0, 1.0, 1.0, &r) == EHSA_INVALID_ARGUMENT, "null engine");
  CHECK(ehsa_engine_continue_prediction(engine, NULL) == EHSA_INVALID_ARGUMENT, "null report");
  CHECK(ehsa_engine_default_config(NULL) == EHSA_INVALID_ARGUMENT, "null config");
  CHECK(ehsa_engine_create(NULL, 0, &cfg, &engine) == EHSA_INVALID_ARGUMENT, "null storage");
  {
    static _Alignas(64) unsigned char small[64];
    ehsa_engine* other = NULL;
    ehsa_engine_config bad = cfg;
    CHECK(ehsa_engine_create(small, sizeof small, &cfg, &other) == EHSA_CAPACITY_EXCEEDED,
          "storage too small");
    CHECK(ehsa_engine_create(spare + 1, sizeof spare - 1, &cfg, &other) ==
              EHSA_INVALID_ARGUMENT, "misaligned storage");
    bad.chains[0].direction = 7;
    CHECK(ehsa_engine_create(spare, sizeof spare, &bad, &other) == EHSA_INVALID_ARGUMENT &&
              other == NULL, "bad direction");
  }
  CHECK(ehsa_status_string(-1)[0] == 'u', "unknown status text");
  {
    ehsa_sensor_frame f = {0};
    f.time_us = 1;
    f.channel_count = EHSA_EHSA_CHANNEL_COUNT;
    f.value[EHSA_CH_DP] = NAN;
    f.valid = 0x1FFu;
    CHECK(ehsa_engine_step(engine, &f, &r) == EHSA_NOT_FINITE, "NaN frame refused");
    CHECK(r.frames_rejected == 1, "and counted");
    CHECK(r.rejected_non_finite == 1, "under its cause");
  }
  {
    /* A finite dP far beyond the supply pressure: dropped by the range check, and the
     * defaults the C side sees are the C++ ones (a range around the 20.7 MPa supply). */
    ehsa_sensor_frame f = {0};
    ehsa_engine_config bad = cfg;
    ehsa_engine* other = NULL;
    int dp = -1, i;
    f.time_us = 2;
    f.channel_count = EHSA_EHSA_CHANNEL_COUNT;
    f.value[EHSA_CH_DP] = 1.0e9;
    f.value[EHSA_CH_OIL_TEMP] = 313.15;
    f.valid = 0x1FFu;
    for (i = 0; i < (int)cfg.screened_count; ++i)
      if (cfg.screened[i].channel == EHSA_CH_DP) dp = i;
    CHECK(dp >= 0 && cfg.screened[dp].role == EHSA_ROLE_REQUIRED, "dP screened");
    CHECK(cfg.screened[dp].limits.max > 2.07e7 && cfg.screened[dp].limits.min < -2.07e7,
          "dP range default");
    CHECK(ehsa_engine_step(engine, &f, &r) == EHSA_OUT_OF_RANGE, "dP out of range refused");
    CHECK((r.status & EHSA_HEALTH_FRAME_OUT_OF_RANGE) && r.rejected_range == 1 &&
              r.frames_rejected == 2 && r.channels == (1u << 4),
          "flagged, counted under its cause, channel named");
    CHECK(r.chain_count == 1, "one chain");
    bad.screened[dp].limits.min = bad.screened[dp].limits.max;
    CHECK(ehsa_engine_create(spare, sizeof spare, &bad, &other) == EHSA_INVALID_ARGUMENT,
          "empty dP range refused");
  }
  printf("c api: ok (alarm at %.0f h, RUL median %.0f h at %.0f h)\n", r.chains[0].alarm_usage_h,
         r.chains[0].rul_median_h, r.usage_h);
  ehsa_engine_destroy(engine);
  return 0;
}
