#pragma once

#include "timing/time_parameterization.h"

namespace isoemp {

// The clock's motion between path times begin and end (where it is at rest) averaged over a
// moving window of tau seconds, s_f(t) = (1 / tau) * integral of s over [t - tau, t]: the
// FIR filter of Biagiotti and Melchiorri ("FIR filters for online trajectory planning with
// time- and frequency-domain specifications", Control Eng. Practice 20, 2012). Its pace and
// acceleration stay within the clock's over the window, its jerk s''' = (s''(t) -
// s''(t - tau)) / tau within 2 max|s''| / tau, and it leaves and comes back to rest with zero
// acceleration, tau later. On a rest-to-rest motion under constant limits it turns the
// time-optimal profile into the jerk-limited optimum (the S-curve, tau = a / j). The clock's
// points before begin and after end are kept; step [s] samples the average (at most).
TimeParameterization moving_average(const TimeParameterization& clock, double begin, double end,
                                    double tau, double step);

}  // namespace isoemp
