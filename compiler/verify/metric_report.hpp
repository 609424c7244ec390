// The metrics of a regression run as a text table (for the terminal and CI logs) and as JSON
// (for tools).
//
// Table: one row per metric with the columns channel, signal, model, metric, value, limit,
// result (`pass`/`FAIL`; `-` as limit and `info` as result for metrics without a tolerance),
// worst at (the frequency in Hz or time in s of the worst value, verify/metric.hpp; `-` for
// averages), numbers in %.3e, then one line `compare: PASS` or `compare: FAIL (k of n limits
// exceeded: name, ...)` naming the failing metrics. The summary form (`rtmor compare
// --summary`) keeps only the failing rows and, per metric name, the row with the largest value
// (the first of equal ones), in the table's order, and says how many rows it left out; the last
// line is the same as the full table's, over all rows.
//
// JSON: {"pass": bool, "metrics": [{"channel", "signal", "model", "metric", "value", "limit",
// "pass", "worst_at_hz" or "worst_at_s" when known}, ...]}; "limit" is null when no tolerance is
// set and a value that is not finite (an unbounded error) is written as null, since JSON has no
// infinity.
#pragma once

#include <string>
#include <vector>

#include "verify/metric.hpp"

namespace rtmor {

enum class MetricRows { kAll, kSummary };

std::string format_metric_table(const std::vector<Metric>& metrics,
                                MetricRows rows = MetricRows::kAll);

std::string metrics_to_json(const std::vector<Metric>& metrics);

}  // namespace rtmor
