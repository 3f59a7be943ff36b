#include "tmrrt/explore/fault_schedule.h"

#include <gtest/gtest.h>

namespace tmrrt::explore {
namespace {

TEST(FaultSchedule, ParsesEveryKind) {
  const FaultSchedule s =
      parseFaultSchedule("drop:2@120,mute:1@60-90,abort:3@30-60,slow:1x0.5,kidnap:2@100", 3);
  ASSERT_EQ(s.faults.size(), 5u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::Drop);
  EXPECT_EQ(s.faults[0].robot, 1u);  // robots are numbered from 1 in the spec
  EXPECT_DOUBLE_EQ(s.faults[0].start, 120.);
  EXPECT_EQ(s.faults[1].kind, FaultKind::Mute);
  EXPECT_DOUBLE_EQ(s.faults[1].start, 60.);
  EXPECT_DOUBLE_EQ(s.faults[1].end, 90.);
  EXPECT_EQ(s.faults[2].kind, FaultKind::Abort);
  EXPECT_EQ(s.faults[2].robot, 2u);
  EXPECT_EQ(s.faults[3].kind, FaultKind::Slow);
  EXPECT_DOUBLE_EQ(s.faults[3].factor, 0.5);
  EXPECT_EQ(s.faults[4].kind, FaultKind::Kidnap);
  EXPECT_TRUE(parseFaultSchedule("", 3).faults.empty());
}

TEST(FaultSchedule, MalformedItemsAreRefusedWithTheItem) {
  for (const char* bad :
       {"drop:4@10", "drop:0@10", "drop:2", "mute:1@90-60", "mute:1@60", "slow:1x0", "slow:1x2",
        "slow:1", "fly:1@3", "drop:x@1", "drop:1@-5", "drop1@5", "abort:1@a-b"}) {
    try {
      parseFaultSchedule(bad, 3);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(FaultSchedule, FaultsThatCannotHappenOrContradictAreRefused) {
  struct Case {
    const char* spec;
    const char* named;  ///< the item the error names
    const char* why;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"drop:1@1e308", "drop:1@1e308", "not before the time limit"},
           {"mute:1@1800-1900", "mute:1@1800-1900", "not before the time limit"},
           {"mute:1@10-50,mute:1@40-60", "mute:1@40-60", "overlaps 'mute:1@10-50'"},
           {"abort:2@10-50,abort:2@0-11", "abort:2@0-11", "overlaps"},
           {"drop:1@10,drop:1@20", "drop:1@20", "already has 'drop:1@10'"},
           {"slow:1x0.5,slow:1x0.6", "slow:1x0.6", "already has"}}) {
    try {
      parseFaultSchedule(c.spec, 3, 1800.);
      ADD_FAILURE() << "accepted " << c.spec;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("'") + c.named + "'"), std::string::npos) << what;
      EXPECT_NE(what.find(c.why), std::string::npos) << what;
    }
  }
  // Windows of one robot that only touch, of other robots or of other kinds are fine.
  EXPECT_EQ(parseFaultSchedule("mute:1@10-50,mute:1@50-60,mute:2@10-50,abort:1@10-50", 3, 1800.)
                .faults.size(),
            4u);
}

}  // namespace
}  // namespace tmrrt::explore
