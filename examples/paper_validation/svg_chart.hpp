// A time-series chart as a standalone SVG file (no script, no external resources), for the
// figures committed under docs/figures/: stacked panels sharing the time axis, each with its
// own y axis, grid, tick labels and legend. Long series are thinned to at most `max_points`
// per series by keeping each bucket's minimum and maximum, so peaks survive the thinning.
// Text (title, labels) is escaped for XML.
#pragma once

#include <string>
#include <vector>

namespace rtmor::examples {

struct Series {
  std::string label;
  std::string colour;  // any SVG colour, e.g. "#1f77b4"
  std::vector<double> values;
};

struct Panel {
  std::string y_label;
  double y_scale = 1.0;  // values are multiplied by this before plotting (e.g. 1e3 for mm)
  std::vector<Series> series;
};

struct Chart {
  std::string title;
  std::string x_label = "time (s)";
  std::vector<double> time;
  std::vector<Panel> panels;
  int max_points = 2000;
};

// The SVG text of the chart. Every series must have as many values as `time`.
std::string render_svg(const Chart& chart);

}  // namespace rtmor::examples
