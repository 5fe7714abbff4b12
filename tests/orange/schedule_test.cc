// The learning-rate schedules: the reference code's plateau cuts (x0.3 after 2 stale epochs, back
// to the best weights, stop at the fourth cut) and the paper's exponential decay with early
// stopping; NaN never counts as an improvement; the state survives a checkpoint.
#include "orange/schedule.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim::orange {
namespace {

using Action = Schedule::Action;

TEST(Schedule, PlateauCutsAfterTwoStaleEpochsAndStopsAtTheFourthCut) {
  Schedule s({});
  EXPECT_EQ(s.onEpochEnd(0, 1.0), Action::kContinue);
  EXPECT_TRUE(s.lastWasBest());
  EXPECT_EQ(s.onEpochEnd(1, 1.1), Action::kContinue);
  EXPECT_EQ(s.onEpochEnd(2, 1.2), Action::kCutAndRestore);
  EXPECT_NEAR(s.rate(), 0.002 * 0.3, 1e-12);
  EXPECT_EQ(s.bestEpoch(), 0);
  EXPECT_EQ(s.onEpochEnd(3, 0.9), Action::kContinue);  // improves: the count starts again
  EXPECT_EQ(s.bestEpoch(), 3);
  int epoch = 4, cuts = 1;
  Action a = Action::kContinue;
  while (a != Action::kStop) {
    a = s.onEpochEnd(epoch++, 2.0);
    if (a != Action::kContinue) ++cuts;
  }
  EXPECT_EQ(cuts, 4);
  EXPECT_EQ(epoch, 4 + 6);  // three more cuts, two stale epochs each
  EXPECT_EQ(s.stopReason(), "learning rate cut 4 times");
}

TEST(Schedule, ExponentialDecaysAndStopsEarly) {
  ScheduleOptions o;
  o.kind = ScheduleKind::kExponential;
  o.decay = 0.5;
  o.early_stop_patience = 3;
  Schedule s(o);
  EXPECT_EQ(s.onEpochEnd(0, 1.0), Action::kContinue);
  EXPECT_NEAR(s.rate(), 0.001, 1e-12);
  EXPECT_EQ(s.onEpochEnd(1, std::nan("")), Action::kContinue);
  EXPECT_FALSE(s.lastWasBest());
  EXPECT_EQ(s.onEpochEnd(2, 1.0), Action::kContinue);  // equal is not better
  EXPECT_EQ(s.onEpochEnd(3, 1.5), Action::kStop);
  EXPECT_EQ(s.bestEpoch(), 0);
  EXPECT_NEAR(s.rate(), 0.002 / 16, 1e-12);
}

TEST(Schedule, StopsAfterTheLastEpoch) {
  ScheduleOptions o;
  o.epochs = 2;
  Schedule s(o);
  EXPECT_EQ(s.onEpochEnd(0, 1.0), Action::kContinue);
  EXPECT_EQ(s.onEpochEnd(1, 0.5), Action::kStop);
  EXPECT_EQ(s.stopReason(), "2 epochs done");
}

TEST(Schedule, StateRoundTrips) {
  Schedule a({});
  a.onEpochEnd(0, 1.0);
  a.onEpochEnd(1, 2.0);
  Schedule b({});
  b.restore(a.state());
  EXPECT_EQ(a.onEpochEnd(2, 3.0), b.onEpochEnd(2, 3.0));  // both cut now
  EXPECT_EQ(a.rate(), b.rate());
  Schedule fresh({});
  Schedule c({});
  c.restore(fresh.state());  // an infinite best loss is stored as null
  EXPECT_TRUE(std::isinf(c.bestLoss()));
  EXPECT_EQ(parseSchedule("exponential"), ScheduleKind::kExponential);
}

}  // namespace
}  // namespace orangesim::orange
