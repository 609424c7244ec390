#include "paper_validation/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtmor::examples {
namespace {

constexpr double kWidth = 900, kPanelHeight = 260, kLeft = 80, kRight = 20, kTop = 40, kGap = 50,
                 kBottom = 50;

// `text` with the characters XML reserves replaced by entities.
std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Tick spacing of 1, 2 or 5 times a power of ten giving about five ticks over `range`.
double tick_step(double range) {
  const double raw = range / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw)
      return m * magnitude;
  }
  return 10 * magnitude;
}

// Indices kept when thinning n samples to at most `max_points`: each bucket's min and max of
// `values`, in time order.
std::vector<std::size_t> thinned(const std::vector<double>& values, int max_points) {
  const std::size_t n = values.size();
  std::vector<std::size_t> keep;
  const std::size_t buckets = std::max<std::size_t>(1, static_cast<std::size_t>(max_points) / 2);
  if (n <= 2 * buckets) {
    for (std::size_t i = 0; i < n; ++i)
      keep.push_back(i);
    return keep;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = b * n / buckets, end = (b + 1) * n / buckets;
    std::size_t lo = begin, hi = begin;
    for (std::size_t i = begin; i < end; ++i) {
      if (values[i] < values[lo])
        lo = i;
      if (values[i] > values[hi])
        hi = i;
    }
    keep.push_back(std::min(lo, hi));
    if (hi != lo)
      keep.push_back(std::max(lo, hi));
  }
  return keep;
}

}  // namespace

std::string render_svg(const Chart& chart) {
  if (chart.time.empty())
    throw std::invalid_argument("render_svg: no samples");
  const double height =
      kTop + static_cast<double>(chart.panels.size()) * (kPanelHeight + kGap) - kGap + kBottom;
  const double plot_width = kWidth - kLeft - kRight;
  const double t0 = chart.time.front(), t1 = chart.time.back();
  const double t_span = t1 > t0 ? t1 - t0 : 1.0;
  const auto x_of = [&](double t) { return kLeft + (t - t0) / t_span * plot_width; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.0f}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{}</text>\n",
      kWidth, height, kWidth / 2, escaped(chart.title));
  for (std::size_t p = 0; p < chart.panels.size(); ++p) {
    const Panel& panel = chart.panels[p];
    const double top = kTop + static_cast<double>(p) * (kPanelHeight + kGap);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : panel.series) {
      if (s.values.size() != chart.time.size())
        throw std::invalid_argument("render_svg: a series and the time axis differ in length");
      for (double v : s.values) {
        if (std::isfinite(v)) {
          lo = std::min(lo, v * panel.y_scale);
          hi = std::max(hi, v * panel.y_scale);
        }
      }
    }
    if (!(hi > lo)) {
      lo -= 1;
      hi += 1;
    }
    const double step = tick_step(hi - lo);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    const auto y_of = [&](double v) { return top + (hi - v) / (hi - lo) * kPanelHeight; };
    svg += fmt::format(
        "<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" fill=\"none\" "
        "stroke=\"#444\"/>\n",
        kLeft, top, plot_width, kPanelHeight);
    for (double v = lo; v <= hi + step / 2; v += step) {
      const double y = y_of(v);
      svg += fmt::format(
          "<line x1=\"{:.0f}\" y1=\"{:.1f}\" x2=\"{:.0f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>"
          "<text x=\"{:.0f}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n",
          kLeft, y, kLeft + plot_width, y, kLeft - 6, y + 4, std::abs(v) < step / 2 ? 0.0 : v);
    }
    const double t_step = tick_step(t_span);
    for (double t = std::ceil(t0 / t_step) * t_step; t <= t1 + t_step / 1e6; t += t_step) {
      const double x = x_of(t);
      svg += fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.0f}\" x2=\"{:.1f}\" y2=\"{:.0f}\" stroke=\"#ddd\"/>"
          "<text x=\"{:.1f}\" y=\"{:.0f}\" text-anchor=\"middle\">{:g}</text>\n",
          x, top, x, top + kPanelHeight, x, top + kPanelHeight + 16, t);
    }
    svg += fmt::format(
        "<text transform=\"translate({:.0f},{:.0f}) rotate(-90)\" text-anchor=\"middle\">{}"
        "</text>\n",
        22.0, top + kPanelHeight / 2, escaped(panel.y_label));
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      const Series& s = panel.series[k];
      std::string points;
      for (std::size_t i : thinned(s.values, chart.max_points)) {
        if (std::isfinite(s.values[i]))
          points +=
              fmt::format("{:.1f},{:.1f} ", x_of(chart.time[i]), y_of(s.values[i] * panel.y_scale));
      }
      svg += fmt::format(
          "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\" points=\"{}\"/>\n"
          "<line x1=\"{:.0f}\" y1=\"{:.0f}\" x2=\"{:.0f}\" y2=\"{:.0f}\" stroke=\"{}\" "
          "stroke-width=\"2\"/><text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
          escaped(s.colour), points, kLeft + 10, top + 16 + 16.0 * static_cast<double>(k),
          kLeft + 34, top + 16 + 16.0 * static_cast<double>(k), s.colour, kLeft + 40,
          top + 20 + 16.0 * static_cast<double>(k), escaped(s.label));
    }
  }
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"middle\">{}</text>\n</svg>\n",
                     kLeft + plot_width / 2, height - 12, escaped(chart.x_label));
  return svg;
}

}  // namespace rtmor::examples
