// The Gramian-preserving bilinear map (analysis/bilinear_transform.hpp): inverse both ways, the
// frequency map ν = tan(ωT/2), and the Gramians kept (by Kronecker-form Lyapunov solves).
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/bilinear_transform.hpp"
#include "analysis/frequency_response.hpp"
#include "reduce/reduction_fixtures.hpp"

using namespace rtmor;

TEST_CASE("the bilinear map keeps the Gramians and the response, and is inverse both ways") {
  std::mt19937 rng(3);
  const Index n = 6;
  // A stable discrete model: a random matrix scaled into the unit disc.
  Matrix Ad = test::random_matrix(n, n, rng);
  Ad *= 0.9 / Ad.eigenvalues().cwiseAbs().maxCoeff();
  StateSpace d =
      test::make_model(Ad, test::random_matrix(n, 2, rng), test::random_matrix(3, n, rng), 0.05);
  d.D = test::random_matrix(3, 2, rng);
  const StateSpace c = bilinear_to_continuous(d);
  CHECK(!c.is_discrete());
  CHECK(c.A.eigenvalues().real().maxCoeff() < 0.0);
  CHECK((test::controllability_gramian(c) - test::controllability_gramian(d)).norm() <=
        1e-10 * test::controllability_gramian(d).norm());
  CHECK((test::observability_gramian(c) - test::observability_gramian(d)).norm() <=
        1e-10 * test::observability_gramian(d).norm());
  // G_d(e^{jωT}) = G_c(jν), ν = tan(ωT/2).
  for (const double w : {0.0, 3.0, 30.0}) {
    const double nu = std::tan(w * d.sample_time / 2);
    CHECK((FrequencyResponse(d).at_frequency(w) - FrequencyResponse(c).at_frequency(nu)).norm() <=
          1e-12);
  }
  const StateSpace back = bilinear_to_discrete(c, d.sample_time);
  CHECK(back.sample_time == d.sample_time);
  CHECK((back.A - d.A).norm() <= 1e-13);
  CHECK((back.B - d.B).norm() <= 1e-13);
  CHECK((back.C - d.C).norm() <= 1e-13);
  CHECK((back.D - d.D).norm() <= 1e-13);
}
