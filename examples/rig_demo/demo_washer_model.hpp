// The washer model the demo runs, per loop rate: the headers `rtmor compile` generates at build
// time from models/washer_1dof/compile*.yaml (examples/rig_demo/CMakeLists.txt). Each generated
// class has its period as a compile-time constant, so there is one class per rate.
#pragma once

#include "Washer1Dof.hpp"
#include "Washer1Dof10kHz.hpp"
#include "Washer1Dof1kHz.hpp"
#include "Washer1Dof2kHz.hpp"

namespace rtmor::examples {

// The generated washer class for the loop rate RateHz (1000, 2000, 5000 or 10000).
template <int RateHz>
struct WasherModelFor;
template <>
struct WasherModelFor<1000> {
  using type = rig::washer::Washer1Dof1kHz;
};
template <>
struct WasherModelFor<2000> {
  using type = rig::washer::Washer1Dof2kHz;
};
template <>
struct WasherModelFor<5000> {
  using type = rig::washer::Washer1Dof;
};
template <>
struct WasherModelFor<10000> {
  using type = rig::washer::Washer1Dof10kHz;
};

template <int RateHz>
using WasherModel = typename WasherModelFor<RateHz>::type;

// The period the spec was compiled for must be the rate's; a spec edited to another sample
// time fails here rather than running the loop at the wrong period.
static_assert(WasherModel<1000>::kSamplePeriod == 1.0 / 1000);
static_assert(WasherModel<2000>::kSamplePeriod == 1.0 / 2000);
static_assert(WasherModel<5000>::kSamplePeriod == 1.0 / 5000);
static_assert(WasherModel<10000>::kSamplePeriod == 1.0 / 10000);

}  // namespace rtmor::examples
