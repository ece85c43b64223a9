#pragma once

#include <memory>

#include "report/delivered_trajectory.h"

namespace isoemp::editor {

// The delivered timing of the view's result (what export writes), computed once per result:
// the editor's verdict, pace plot, playback clock and Simulate all use it.
class DeliveredTiming {
 public:
  // The timing of `result` under `problem`; recomputed only when either changed.
  const DeliveredTrajectory& of(const std::shared_ptr<const Problem>& problem,
                                const std::shared_ptr<const Snapshot>& result);

 private:
  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const Snapshot> result_;
  DeliveredTrajectory delivered_;
};

}  // namespace isoemp::editor
