// A model in the form its source stores it, for the commands that choose between the dense and
// the sparse path (hsv, reduce): dense when the file holds a dense A and no E (a MatrixMarket
// `array` A, every Adams export), sparse otherwise. Each path then gets its own form without a
// round trip through the other (io/load_model.hpp, reduce/balanced_truncation.hpp): a dense
// 1000-state A.mtx went array -> sparse (12 MB) -> dense again before the dense path.
#pragma once

#include <variant>

#include "model/state_space.hpp"

namespace rtmor {

using StoredModel = std::variant<StateSpace, SparseStateSpace>;

inline Index state_count(const StoredModel& model) {
  return std::visit([](const auto& m) { return m.states(); }, model);
}

}  // namespace rtmor
