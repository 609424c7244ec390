// The SVG chart writer of examples/paper_validation: well-formed XML (checked by Expat), series
// thinned to the point budget without losing a one-sample spike, and refused bad input.
#include <doctest/doctest.h>

#include <expat.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "paper_validation/svg_chart.hpp"

using namespace rtmor::examples;

namespace {

bool well_formed(const std::string& xml) {
  XML_Parser parser = XML_ParserCreate(nullptr);
  const bool ok = XML_Parse(parser, xml.data(), static_cast<int>(xml.size()), 1) == XML_STATUS_OK;
  XML_ParserFree(parser);
  return ok;
}

// The number of "x,y" pairs in the n-th polyline of the SVG.
std::size_t points_of_polyline(const std::string& svg, int n) {
  std::size_t at = 0;
  for (int i = 0; i <= n; ++i)
    at = svg.find("<polyline", at + 1);
  const std::size_t begin = svg.find("points=\"", at) + 8;
  const std::size_t end = svg.find('"', begin);
  std::size_t pairs = 0;
  for (std::size_t i = begin; i < end; ++i)
    pairs += svg[i] == ',' ? 1U : 0U;
  return pairs;
}

}  // namespace

TEST_CASE("svg chart: well-formed, thinned to the budget, a one-sample spike kept") {
  Chart chart;
  chart.title = "X1 & X2 <test>";
  const int n = 10000;
  std::vector<double> a, b;
  for (int i = 0; i < n; ++i) {
    chart.time.push_back(i * 1e-3);
    a.push_back(std::sin(i * 1e-2));
    b.push_back(i == 4321 ? 5.0 : 0.0);  // a spike far above the sine
  }
  chart.panels.push_back({"y (mm)", 1e3, {{"sine", "#1f77b4", a}}});
  chart.panels.push_back({"spike", 1.0, {{"spike", "#d62728", b}}});
  chart.max_points = 500;
  // The title's & and < are escaped, or the XML would not parse.
  const std::string svg = render_svg(chart);
  CHECK(well_formed(svg));
  CHECK(points_of_polyline(svg, 0) <= 500);
  CHECK(points_of_polyline(svg, 1) <= 500);
  // The spike panel's y axis reaches 5 (the spike survived the thinning and set the range).
  CHECK(svg.find(">5</text>") != std::string::npos);
}

TEST_CASE("svg chart: a series and the time axis of different lengths are refused") {
  Chart chart;
  chart.time = {0, 1, 2};
  chart.panels.push_back({"y", 1.0, {{"s", "black", {1.0, 2.0}}}});
  CHECK_THROWS_AS(render_svg(chart), std::invalid_argument);
  chart.time.clear();
  CHECK_THROWS_AS(render_svg(chart), std::invalid_argument);
}
