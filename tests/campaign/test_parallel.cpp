// The campaign's worker queue (src/campaign/parallel.hpp, internal): every item runs exactly
// once whatever the job count, each writes its own slot, and of several items that throw the
// lowest-numbered one's exception is rethrown, not the first in time or in the queue's order.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/parallel.hpp"

using ehsa::campaign::detail::run_queue;

TEST(CampaignQueueTest, EveryItemRunsOnceWhateverTheJobCount) {
  std::vector<int> order;
  for (int i = 29; i >= 0; --i) order.push_back(i);  // longest first: any order of the items
  for (int jobs : {1, 2, 3, 8}) {
    std::vector<int> runs(30, 0), value(30, -1);
    run_queue(jobs, order, [&](int i) {
      ++runs[static_cast<std::size_t>(i)];
      value[static_cast<std::size_t>(i)] = i * i;
    });
    for (int i = 0; i < 30; ++i) {
      EXPECT_EQ(runs[static_cast<std::size_t>(i)], 1) << "jobs " << jobs << " item " << i;
      EXPECT_EQ(value[static_cast<std::size_t>(i)], i * i);
    }
  }
}

TEST(CampaignQueueTest, TheLowestNumberedFailingItemIsReportedAndTheOthersStillRun) {
  const std::vector<int> order{7, 3, 9, 1, 5};  // 7 is queued before 3
  for (int jobs : {1, 2, 4}) {
    std::vector<int> ran(10, 0);
    try {
      run_queue(jobs, order, [&](int i) {
        ran[static_cast<std::size_t>(i)] = 1;
        if (i == 7 || i == 3) throw std::runtime_error("item " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "item 3") << "jobs " << jobs;
    }
    for (int i : order) EXPECT_EQ(ran[static_cast<std::size_t>(i)], 1) << i;
  }
}
