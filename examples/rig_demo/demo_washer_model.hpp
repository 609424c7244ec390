// The washer model the demo runs, per loop rate. Until `rtmor compile` generates it at build
// time, this is the hand-derived closed-form zoh reference of washer_1dof_closed_form.hpp.
#pragma once

#include "washer_1dof_closed_form.hpp"

namespace rtmor::examples {

template <int RateHz>
using WasherModel = Washer1DofClosedForm<RateHz>;

}  // namespace rtmor::examples
