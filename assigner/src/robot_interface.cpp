#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::assigner {

const char* toString(GoalStatus s) {
  switch (s) {
    case GoalStatus::NoGoal:
      return "NO_GOAL";
    case GoalStatus::Pending:
      return "PENDING";
    case GoalStatus::Active:
      return "ACTIVE";
    case GoalStatus::Preempted:
      return "PREEMPTED";
    case GoalStatus::Succeeded:
      return "SUCCEEDED";
    case GoalStatus::Aborted:
      return "ABORTED";
    case GoalStatus::Rejected:
      return "REJECTED";
    case GoalStatus::Preempting:
      return "PREEMPTING";
    case GoalStatus::Recalling:
      return "RECALLING";
    case GoalStatus::Recalled:
      return "RECALLED";
    case GoalStatus::Lost:
      return "LOST";
  }
  return "UNKNOWN";
}

}  // namespace tmrrt::assigner
