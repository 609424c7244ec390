// LatencyHistogram against exact order statistics of the same samples.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rtmor/rt/latency_histogram.hpp"

using rtmor::rt::LatencyHistogram;

TEST_CASE(
    "histogram bins: every value lies in its bin, bins are contiguous and at most 1/32 wide") {
  for (std::int64_t v : {0LL, 1LL, 63LL, 64LL, 65LL, 100LL, 1000LL, 4095LL, 4096LL, 123456789LL,
                         (1LL << 40) + 12345}) {
    const std::size_t bin = LatencyHistogram::bin_of(v);
    CHECK(v <= LatencyHistogram::bin_upper_edge(bin));
    if (bin > 0)
      CHECK(v > LatencyHistogram::bin_upper_edge(bin - 1));
  }
  for (std::size_t i = 1; i + 1 < LatencyHistogram::kBins; ++i) {
    const auto lower = LatencyHistogram::bin_upper_edge(i - 1) + 1;
    const auto upper = LatencyHistogram::bin_upper_edge(i);
    REQUIRE(upper >= lower);
    CHECK(static_cast<double>(upper - lower + 1) <=
          std::max(1.0, static_cast<double>(lower) / 32.0));
    CHECK(LatencyHistogram::bin_of(lower) == i);
    CHECK(LatencyHistogram::bin_of(upper) == i);
  }
}

TEST_CASE("histogram percentiles match the exact order statistics within one bin") {
  std::mt19937_64 rng(42);
  std::lognormal_distribution<double> latency(std::log(20000.0), 0.8);  // ~20 us, long tail
  std::vector<std::int64_t> samples(100000);
  LatencyHistogram h;
  for (auto& s : samples) {
    s = static_cast<std::int64_t>(latency(rng));
    h.record(s);
  }
  std::sort(samples.begin(), samples.end());
  CHECK(h.count() == samples.size());
  CHECK(h.max() == samples.back());
  CHECK(h.min() == samples.front());
  for (double q : {0.5, 0.9, 0.99, 0.999}) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    const double exact = static_cast<double>(samples[rank - 1]);
    const double reported = static_cast<double>(h.percentile(q));
    // Reported is the upper edge of the bin holding the exact value: never below, at most
    // one bin (1/32 relative) above.
    CHECK(reported >= exact);
    CHECK(reported <= exact * (1.0 + 1.0 / 32.0) + 1.0);
  }
  h.reset();
  CHECK(h.count() == 0);
  CHECK(h.percentile(0.99) == 0);
}
