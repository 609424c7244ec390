// The report engineers look at: one standalone HTML page of a comparison run.
//
// Contents: the verdict and the metric table (failing rows first and highlighted, each with the
// frequency or time of its worst value; every row in a collapsible full table), Bode magnitude and
// phase of full vs reduced vs discrete for a chosen input-output pair with the Nyquist frequency
// marked, the Hankel singular values with the kept/discarded cut and the a-priori bound
// 2·Σ(discarded σ), and for a chosen run and output the time responses and their errors against the
// full model. Plots zoom (drag; double click resets) and show values on hover.
//
// The page needs no network: the plotting library (verify/plot_library.hpp) and the data (as
// JSON) are inlined. Time series longer than 1000 samples are plotted at every k-th sample
// (stated under the plot), and plotted values carry 7 significant digits; the metrics are
// always computed from every sample at full precision. The page sets
// `data-plots` on <body> to the number of plots it drew and `data-errors` to the text of any
// script error, so a headless browser can check that it rendered.
#pragma once

#include <string>

#include "verify/comparison.hpp"

namespace rtmor {

// `title`: the page's title and heading (`rtmor compare` passes the spec's emit.name).
std::string html_report(const ComparisonResult& result, const std::string& title);

}  // namespace rtmor
