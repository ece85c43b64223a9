#include "delivered_timing.h"

namespace isoemp::editor {

const DeliveredTrajectory& DeliveredTiming::of(const std::shared_ptr<const Problem>& problem,
                                               const std::shared_ptr<const Snapshot>& result) {
  if (problem != problem_ || result != result_) {
    problem_ = problem;
    result_ = result;
    delivered_ = problem && result ? deliver(*problem, *result) : DeliveredTrajectory{};
  }
  return delivered_;
}

}  // namespace isoemp::editor
