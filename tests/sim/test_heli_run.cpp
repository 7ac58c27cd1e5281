// The helicopter scenario writer (sim/heli_run.hpp) that ehsa-heli-sim and `ehsa-sim --system
// heli` share: one row per `every` samples on the sample grid, as many fields as the header,
// the truth columns the plant's own values, the same bytes for the same seed, and bad options
// or an unknown scenario refused before any row is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehsa/plant/heli/params.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/heli_run.hpp"

namespace ehsa::sim {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::size_t fields(const std::string& line) { return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

TEST(HeliRunTest, RowsOnTheGridWithEveryColumnAndRepeatableBits) {
  const plant::HeliParams p;
  HeliRunOptions o;
  o.duration_s = 0.02;
  o.every = 5;
  std::ostringstream a, b;
  const HeliRunSummary s = run_heli_scenario(p, "ground-check", o, a);
  (void)run_heli_scenario(p, "ground-check", o, b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(s.samples, 20);
  const std::vector<std::string> l = lines_of(a.str());
  ASSERT_EQ(l.size(), 5u);  // header + samples 5, 10, 15, 20
  EXPECT_EQ(l[0] + "\n", heli_csv_header());
  for (std::size_t i = 1; i < l.size(); ++i) {
    EXPECT_EQ(fields(l[i]), fields(l[0])) << l[i];
    EXPECT_DOUBLE_EQ(std::stod(l[i].substr(0, l[i].find(','))), 0.005 * static_cast<double>(i));
  }
}

TEST(HeliRunTest, BadOptionsAndUnknownScenarioWriteNothing) {
  const plant::HeliParams p;
  HeliRunOptions o;
  o.duration_s = 0.01;
  std::ostringstream out;
  o.csv_digits = 0;
  EXPECT_THROW((void)run_heli_scenario(p, "hover", o, out), ConfigError);
  o.csv_digits = 9;
  o.every = 0;
  EXPECT_THROW((void)run_heli_scenario(p, "hover", o, out), ConfigError);
  o.every = 1;
  EXPECT_THROW((void)run_heli_scenario(p, "cruise", o, out), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace ehsa::sim
