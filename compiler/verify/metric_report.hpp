// The metrics of a regression run as a text table (for the terminal and CI logs) and as JSON
// (for tools).
//
// Table: one row per metric with the columns channel, signal, model, metric, value, limit,
// result (`pass`/`FAIL`; `-` as limit and `info` as result for metrics without a tolerance),
// numbers in %.3e, then one line `compare: PASS` or `compare: FAIL (k of n limits exceeded:
// name, ...)` naming the failing metrics.
//
// JSON: {"pass": bool, "metrics": [{"channel", "signal", "model", "metric", "value", "limit",
// "pass"}, ...]}; "limit" is null when no tolerance is set and a value that is not finite (an
// unbounded error) is written as null, since JSON has no infinity.
#pragma once

#include <string>
#include <vector>

#include "verify/metric.hpp"

namespace rtmor {

std::string format_metric_table(const std::vector<Metric>& metrics);

std::string metrics_to_json(const std::vector<Metric>& metrics);

}  // namespace rtmor
