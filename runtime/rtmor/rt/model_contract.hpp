// The compile-time check that a class follows the generated-model contract (docs/design.md,
// "The generated code contract"; written by `rtmor compile`):
//   using Scalar = double (or float);
//   static constexpr int kStates, kInputs, kOutputs;  static constexpr double kSamplePeriod;
//   void reset() noexcept;
//   void output(const Scalar* u, Scalar* y) noexcept;   // y = C x + D u
//   void update(const Scalar* u) noexcept;              // x = A x + B u
//   void step(const Scalar* u, Scalar* y) noexcept;     // output, then update
// The runtime is a template over any such class; a class that does not follow the contract
// fails at the static_assert with a message naming what is missing.
#pragma once

#include <type_traits>
#include <utility>

namespace rtmor::rt {

template <class Model>
constexpr bool check_model_contract() {
  using Scalar = typename Model::Scalar;
  static_assert(std::is_floating_point_v<Scalar>, "Model::Scalar must be float or double");
  static_assert(Model::kStates >= 0 && Model::kInputs > 0 && Model::kOutputs > 0,
                "Model::kStates/kInputs/kOutputs must be static constexpr sizes");
  static_assert(Model::kSamplePeriod > 0.0, "Model::kSamplePeriod must be a positive period");
  static_assert(noexcept(std::declval<Model&>().reset()), "Model::reset() must be noexcept");
  static_assert(noexcept(std::declval<Model&>().output(std::declval<const Scalar*>(),
                                                       std::declval<Scalar*>())),
                "Model::output(const Scalar*, Scalar*) must be noexcept");
  static_assert(noexcept(std::declval<Model&>().update(std::declval<const Scalar*>())),
                "Model::update(const Scalar*) must be noexcept");
  static_assert(
      noexcept(std::declval<Model&>().step(std::declval<const Scalar*>(), std::declval<Scalar*>())),
      "Model::step(const Scalar*, Scalar*) must be noexcept");
  return true;
}

}  // namespace rtmor::rt
