#include "verify/metric_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

namespace rtmor {

namespace {

// "1.186 Hz", "0.5124 s", "-".
std::string worst_at(const Metric& m) {
  if (m.worst_hz)
    return fmt::format("{:.4g} Hz", *m.worst_hz);
  if (m.worst_s)
    return fmt::format("{:.4g} s", *m.worst_s);
  return "-";
}

// The rows of the summary: every failing one, and per metric name the one of largest value.
std::vector<bool> summary_rows(const std::vector<Metric>& metrics) {
  std::vector<bool> keep(metrics.size(), false);
  std::map<std::string, std::size_t> worst;  // metric name -> row
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    keep[i] = !metrics[i].pass;
    const auto [it, inserted] = worst.emplace(metrics[i].metric, i);
    if (!inserted && metrics[i].value > metrics[it->second].value)
      it->second = i;
  }
  for (const auto& [name, row] : worst)
    keep[row] = true;
  return keep;
}

}  // namespace

std::string format_metric_table(const std::vector<Metric>& metrics, MetricRows rows) {
  const std::vector<bool> keep = rows == MetricRows::kSummary
                                     ? summary_rows(metrics)
                                     : std::vector<bool>(metrics.size(), true);
  std::size_t wc = 7, ws = 6, wm = 6, wn = 6;
  for (const auto& m : metrics) {
    wc = std::max(wc, m.channel.size());
    ws = std::max(ws, m.signal.size());
    wm = std::max(wm, m.model.size());
    wn = std::max(wn, m.metric.size());
  }
  std::string out =
      fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {:>10}  {:>10}  {:<6}  {}\n", "channel", wc,
                  "signal", ws, "model", wm, "metric", wn, "value", "limit", "result", "worst at");
  std::vector<std::string> failing;
  std::size_t limited = 0, shown = 0;
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const Metric& m = metrics[i];
    limited += m.limit.has_value();
    if (!m.pass && std::find(failing.begin(), failing.end(), m.metric) == failing.end())
      failing.push_back(m.metric);
    if (!keep[i])
      continue;
    ++shown;
    const std::string limit = m.limit ? fmt::format("{:.3e}", *m.limit) : "-";
    const char* result = !m.limit ? (m.pass ? "info" : "FAIL") : (m.pass ? "pass" : "FAIL");
    out +=
        fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {:>10.3e}  {:>10}  {:<6}  {}\n", m.channel, wc,
                    m.signal, ws, m.model, wm, m.metric, wn, m.value, limit, result, worst_at(m));
  }
  if (shown < metrics.size())
    out += fmt::format(
        "({} of {} rows: the failing ones and the worst of each metric; without "
        "--summary every row)\n",
        shown, metrics.size());
  const auto failed = static_cast<std::size_t>(
      std::count_if(metrics.begin(), metrics.end(), [](const Metric& m) { return !m.pass; }));
  if (failing.empty()) {
    out += fmt::format("compare: PASS ({} limits checked)\n", limited);
  } else {
    std::string names;
    for (const auto& n : failing)
      names += (names.empty() ? "" : ", ") + n;
    out += fmt::format("compare: FAIL ({} of {} limits exceeded: {})\n", failed, limited, names);
  }
  return out;
}

std::string metrics_to_json(const std::vector<Metric>& metrics) {
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; };
  nlohmann::json list = nlohmann::json::array();
  for (const auto& m : metrics) {
    nlohmann::json record = {{"channel", m.channel},
                             {"signal", m.signal},
                             {"model", m.model},
                             {"metric", m.metric},
                             {"value", number(m.value)},
                             {"limit", m.limit ? number(*m.limit) : nullptr},
                             {"pass", m.pass}};
    if (m.worst_hz)
      record["worst_at_hz"] = number(*m.worst_hz);
    if (m.worst_s)
      record["worst_at_s"] = number(*m.worst_s);
    if (!m.reference.empty())
      record["reference"] = m.reference;
    list.push_back(std::move(record));
  }
  const nlohmann::json doc = {{"pass", all_pass(metrics)}, {"metrics", list}};
  return doc.dump(2) + "\n";
}

}  // namespace rtmor
