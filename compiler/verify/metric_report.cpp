#include "verify/metric_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace rtmor {

std::string format_metric_table(const std::vector<Metric>& metrics) {
  std::size_t wc = 7, ws = 6, wm = 6, wn = 6;
  for (const auto& m : metrics) {
    wc = std::max(wc, m.channel.size());
    ws = std::max(ws, m.signal.size());
    wm = std::max(wm, m.model.size());
    wn = std::max(wn, m.metric.size());
  }
  std::string out =
      fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {:>10}  {:>10}  {}\n", "channel", wc, "signal",
                  ws, "model", wm, "metric", wn, "value", "limit", "result");
  std::vector<std::string> failing;
  std::size_t limited = 0;
  for (const auto& m : metrics) {
    const std::string limit = m.limit ? fmt::format("{:.3e}", *m.limit) : "-";
    const char* result = !m.limit ? (m.pass ? "info" : "FAIL") : (m.pass ? "pass" : "FAIL");
    out += fmt::format("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {:>10.3e}  {:>10}  {}\n", m.channel, wc,
                       m.signal, ws, m.model, wm, m.metric, wn, m.value, limit, result);
    limited += m.limit.has_value();
    if (!m.pass && std::find(failing.begin(), failing.end(), m.metric) == failing.end())
      failing.push_back(m.metric);
  }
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
    if (!m.reference.empty())
      record["reference"] = m.reference;
    list.push_back(std::move(record));
  }
  const nlohmann::json doc = {{"pass", all_pass(metrics)}, {"metrics", list}};
  return doc.dump(2) + "\n";
}

}  // namespace rtmor
