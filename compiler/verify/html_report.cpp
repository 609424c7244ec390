#include "verify/html_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "verify/metric_report.hpp"
#include "verify/plot_library.hpp"

namespace rtmor {
namespace {

using nlohmann::json;

// A plot of 1000 points per series is as smooth as a screen shows, and keeps a report of a
// 4-output model with 8 runs near 1 MB, small enough to commit beside the spec.
constexpr Index kMaxPlottedSamples = 1000;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// A plotted value: 7 significant digits (a plot cannot show more; the metrics are computed
// from the full-precision samples), about half the characters of a round-trip double.
json plotted(double v) {
  if (!std::isfinite(v))
    return json(nullptr);
  return json(std::stod(fmt::format("{:.7g}", v)));
}

// Phase in degrees along the frequency grid, unwrapped so that a plot shows no ±360° jumps.
std::vector<double> unwrapped_phase_deg(const std::vector<std::complex<double>>& g) {
  std::vector<double> out;
  double previous = 0, offset = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double p = std::arg(g[k]) * 180.0 / std::numbers::pi;
    if (k > 0) {
      while (p + offset - previous > 180.0)
        offset -= 360.0;
      while (p + offset - previous < -180.0)
        offset += 360.0;
    }
    previous = p + offset;
    out.push_back(previous);
  }
  return out;
}

json bode_series(const std::vector<Eigen::MatrixXcd>& response, Index i, Index j) {
  std::vector<std::complex<double>> g;
  for (const auto& m : response)
    g.push_back(m(i, j));
  json magnitude = json::array();
  for (const auto& z : g)
    magnitude.push_back(std::abs(z) > 0 ? plotted(std::abs(z)) : json(nullptr));
  json phase = json::array();
  for (double p : unwrapped_phase_deg(g))
    phase.push_back(plotted(p));
  return {{"mag", magnitude}, {"phase", phase}};
}

json column(const Matrix& y, Index c, Index stride) {
  json out = json::array();
  if (y.size() == 0)
    return out;
  for (Index k = 0; k < y.rows(); k += stride)
    out.push_back(plotted(y(k, c)));
  return out;
}

json report_data(const ComparisonResult& r, const std::string& title) {
  json d;
  d["title"] = title;
  d["pass"] = r.pass;
  d["inputs"] = r.input_names;
  d["outputs"] = r.output_names;
  d["full_order"] = r.full_order;
  d["reduced_order"] = r.reduced_order;
  d["nyquist_hz"] = r.nyquist_hz;
  json freq = json::array();
  for (Index k = 0; k < r.frequency_hz.size(); ++k)
    freq.push_back(r.frequency_hz(k));
  d["freq"] = freq;

  json pairs = json::array();
  for (Index j = 0; j < static_cast<Index>(r.input_names.size()); ++j) {
    for (Index i = 0; i < static_cast<Index>(r.output_names.size()); ++i) {
      pairs.push_back({{"name", r.output_names[static_cast<std::size_t>(i)] + " / " +
                                    r.input_names[static_cast<std::size_t>(j)]},
                       {"full", bode_series(r.full_response, i, j)},
                       {"reduced", bode_series(r.reduced_response, i, j)},
                       {"discrete", bode_series(r.discrete_response, i, j)}});
    }
  }
  d["pairs"] = pairs;

  json hsv = json::array();
  for (Index k = 0; k < r.reduction.hsv.size(); ++k)
    hsv.push_back(number(r.reduction.hsv(k)));
  d["hsv"] = hsv;
  d["hsv_kept"] = r.reduction.stable_order;
  d["kept_unstable"] = r.reduction.kept_unstable;
  d["error_bound"] = number(r.reduction.error_bound);

  json runs = json::array();
  for (const auto& run : r.runs) {
    if (run.full.size() == 0)
      continue;  // the full model's time response was not computed (result.notes says why)
    const Index n = run.full.rows();
    const Index stride = std::max<Index>(1, (n + kMaxPlottedSamples - 1) / kMaxPlottedSamples);
    json t = json::array();
    for (Index k = 0; k < n; k += stride)
      t.push_back(plotted(static_cast<double>(k) * run.input.dt));
    json outputs = json::array();
    for (Index c = 0; c < run.full.cols(); ++c) {
      outputs.push_back({{"full", column(run.full, c, stride)},
                         {"reduced", column(run.reduced, c, stride)},
                         {"discrete", column(run.discrete, c, stride)}});
    }
    runs.push_back({{"name", run.input.name}, {"stride", stride}, {"t", t}, {"y", outputs}});
  }
  d["runs"] = runs;

  // The same records as the JSON file of `rtmor compare --json`.
  d["metrics"] = json::parse(metrics_to_json(r.metrics))["metrics"];
  return d;
}

// Text safe inside <script>: "</" would end the element, so it is written "<\/" (the same
// string in JSON).
std::string script_safe(std::string text) {
  std::size_t pos = 0;
  while ((pos = text.find("</", pos)) != std::string::npos) {
    text.replace(pos, 2, "<\\/");
    pos += 3;
  }
  return text;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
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

constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1200px; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.verdict { display: inline-block; padding: 0.2em 0.8em; border-radius: 4px; color: white; }
.pass { background: #2e7d32; } .fail { background: #c62828; }
table { border-collapse: collapse; font-size: 0.85em; }
td, th { border: 1px solid #ddd; padding: 2px 8px; text-align: left; }
td.num { text-align: right; font-family: monospace; }
tr.failrow { background: #ffebee; }
.plot { width: 100%; height: 320px; margin-bottom: 0.5em; }
.row { display: flex; gap: 2%; } .row > div { flex: 1; }
.note { font-size: 0.85em; color: #555; }
)css";

constexpr const char* kScript = R"js(
(function () {
  var errors = [];
  window.addEventListener('error', function (e) {
    errors.push(String(e.message));
    document.body.setAttribute('data-errors', errors.join('; '));
  });
  var D = JSON.parse(document.getElementById('report-data').textContent);
  var plots = 0;
  var colors = ['#1565c0', '#ef6c00', '#2e7d32'];
  function fmt(v) { return v === null ? 'unbounded' : Number(v).toExponential(3); }
  function vline(x, color) {
    return function (ctx, area, g) {
      if (x === null || x <= 0) return;
      var px = g.toDomXCoord(x);
      ctx.save(); ctx.strokeStyle = color; ctx.setLineDash([6, 4]); ctx.beginPath();
      ctx.moveTo(px, area.y); ctx.lineTo(px, area.y + area.h); ctx.stroke(); ctx.restore();
    };
  }
  function graph(id, rows, labels, options) {
    var o = Object.assign({labels: labels, legend: 'always', colors: colors, strokeWidth: 1.3,
                           labelsSeparateLines: false, connectSeparatedPoints: false,
                           xRangePad: 8, yRangePad: 8, axes: {y: {axisLabelWidth: 70}}}, options);
    var g = new Dygraph(document.getElementById(id), rows, o);
    plots += 1;
    return g;
  }
  function rowsOf(x, series) {
    var rows = [];
    for (var k = 0; k < x.length; ++k) {
      var r = [x[k]];
      for (var s = 0; s < series.length; ++s) {
        var v = series[s][k];
        r.push(v === undefined ? null : v);
      }
      rows.push(r);
    }
    return rows;
  }

  // Summary and metric tables.
  var verdict = document.getElementById('verdict');
  verdict.textContent = D.pass ? 'PASS' : 'FAIL';
  verdict.className = 'verdict ' + (D.pass ? 'pass' : 'fail');
  function fillTable(id, metrics) {
    var body = document.getElementById(id);
    metrics.forEach(function (m) {
      var tr = document.createElement('tr');
      if (!m.pass) tr.className = 'failrow';
      [m.channel, m.signal, m.model, m.metric].forEach(function (t) {
        var td = document.createElement('td'); td.textContent = t; tr.appendChild(td);
      });
      [fmt(m.value), m.limit === null ? '-' : fmt(m.limit)].forEach(function (t) {
        var td = document.createElement('td'); td.className = 'num'; td.textContent = t;
        tr.appendChild(td);
      });
      var td = document.createElement('td');
      td.textContent = m.limit === null ? 'info' : (m.pass ? 'pass' : 'FAIL');
      tr.appendChild(td);
      var at = document.createElement('td');
      at.className = 'num';
      // Where the worst value is (verify/metric.hpp), 4 digits as in the text table.
      var place = function (v, unit) {
        return v === null ? '-' : Number(v).toPrecision(4) + ' ' + unit;
      };
      at.textContent = 'worst_at_hz' in m ? place(m.worst_at_hz, 'Hz') :
                       'worst_at_s' in m ? place(m.worst_at_s, 's') : '-';
      tr.appendChild(at);
      body.appendChild(tr);
    });
  }
  // Worst value of each (metric, model) over channels and signals: the summary.
  var worst = {};
  D.metrics.forEach(function (m) {
    var key = m.metric + '|' + m.model;
    var v = m.value === null ? Infinity : m.value;
    if (!(key in worst) || v > worst[key].v || !m.pass) {
      if (!(key in worst) || worst[key].m.pass || !m.pass) worst[key] = {v: v, m: m};
    }
  });
  var summary = Object.keys(worst).map(function (k) { return worst[k].m; });
  summary.sort(function (a, b) { return (a.pass - b.pass) || (a.limit === null) - (b.limit === null); });
  fillTable('summary-body', summary);
  fillTable('metrics-body', D.metrics.slice().sort(function (a, b) { return a.pass - b.pass; }));

  // Bode plots.
  var nyq = D.nyquist_hz > 0 ? D.nyquist_hz : null;
  document.getElementById('nyquist').textContent = nyq ?
      'Nyquist frequency of the discrete model: ' + nyq.toPrecision(4) + ' Hz (dashed red line).' :
      'No discrete model: the spec has no discretize section.';
  var pairSelect = document.getElementById('pair');
  D.pairs.forEach(function (p, i) {
    var o = document.createElement('option'); o.value = i; o.textContent = p.name;
    pairSelect.appendChild(o);
  });
  var labels = ['f [Hz]', 'full', 'reduced', 'discrete'];
  function bodeRows(p, what) {
    return rowsOf(D.freq, [p.full[what], p.reduced[what], p.discrete[what]]);
  }
  var p0 = D.pairs[0];
  // xRangePad must stay 0 on a logarithmic x axis: dygraphs 2.2 pads it linearly and the
  // padded range goes negative, which blanks the plot.
  var mag = graph('bode-mag', bodeRows(p0, 'mag'), labels,
      {logscale: true, axes: {x: {logscale: true}, y: {axisLabelWidth: 70}}, ylabel: '|G|', xRangePad: 0, underlayCallback: vline(nyq, '#c62828')});
  var phase = graph('bode-phase', bodeRows(p0, 'phase'), labels,
      {axes: {x: {logscale: true}, y: {axisLabelWidth: 70}}, ylabel: 'phase [deg]', xlabel: 'frequency [Hz]',
       xRangePad: 0, underlayCallback: vline(nyq, '#c62828')});
  pairSelect.addEventListener('change', function () {
    var p = D.pairs[pairSelect.value];
    mag.updateOptions({file: bodeRows(p, 'mag')});
    phase.updateOptions({file: bodeRows(p, 'phase')});
  });

  // Hankel singular values.
  if (D.hsv.length > 0) {
    var kept = [], dropped = [], idx = [];
    D.hsv.forEach(function (s, i) {
      idx.push(i + 1); kept.push(i < D.hsv_kept ? s : null); dropped.push(i < D.hsv_kept ? null : s);
    });
    graph('hsv', rowsOf(idx, [kept, dropped]), ['index', 'kept', 'discarded'],
        {logscale: true, drawPoints: true, pointSize: 3, strokeWidth: 0, ylabel: 'σ',
         xlabel: 'index (stable part)', underlayCallback: vline(D.hsv_kept + 0.5, '#555')});
    document.getElementById('hsv-note').textContent =
        D.hsv_kept + ' of ' + D.hsv.length + ' stable states kept (cut: dashed line), ' +
        D.kept_unstable + ' marginal/unstable kept exactly; bound ‖G−Gr‖∞ ≤ 2Σσ_discarded = ' +
        fmt(D.error_bound) + '.';
  } else {
    document.getElementById('hsv').style.display = 'none';
    document.getElementById('hsv-note').textContent = 'No Hankel singular values were reported.';
  }

  // Time responses.
  var runSelect = document.getElementById('run'), outSelect = document.getElementById('output');
  D.runs.forEach(function (r, i) {
    var o = document.createElement('option'); o.value = i; o.textContent = r.name; runSelect.appendChild(o);
  });
  D.outputs.forEach(function (n, i) {
    var o = document.createElement('option'); o.value = i; o.textContent = n; outSelect.appendChild(o);
  });
  function timeRows(r, c) {
    var y = r.y[c];
    var er = [], ed = [];
    for (var k = 0; k < r.t.length; ++k) {
      er.push(y.reduced[k] - y.full[k]);
      ed.push(y.discrete.length ? y.discrete[k] - y.full[k] : null);
    }
    return {resp: rowsOf(r.t, [y.full, y.reduced, y.discrete]), err: rowsOf(r.t, [er, ed])};
  }
  function timeNote(r) {
    return r.stride > 1 ? 'Plotted every ' + r.stride + 'th sample; metrics use every sample.' : '';
  }
  if (D.runs.length > 0) {
    var t0 = timeRows(D.runs[0], 0);
    var resp = graph('time', t0.resp, ['t [s]', 'full', 'reduced', 'discrete'],
        {ylabel: 'output', showRangeSelector: true});
    var err = graph('time-err', t0.err, ['t [s]', 'reduced − full', 'discrete − full'],
        {ylabel: 'error', xlabel: 'time [s]', colors: [colors[1], colors[2]]});
    document.getElementById('time-note').textContent = timeNote(D.runs[0]);
    var redraw = function () {
      var r = D.runs[runSelect.value], t = timeRows(r, outSelect.value);
      resp.updateOptions({file: t.resp}); err.updateOptions({file: t.err});
      document.getElementById('time-note').textContent = timeNote(r);
    };
    runSelect.addEventListener('change', redraw);
    outSelect.addEventListener('change', redraw);
  }
  document.body.setAttribute('data-plots', String(plots));
})();
)js";

}  // namespace

std::string html_report(const ComparisonResult& result, const std::string& title) {
  const std::string data = script_safe(report_data(result, title).dump());
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<title>" + html_escape(title) + "</title>\n";
  page += "<style>\n" + std::string(dygraphs_stylesheet()) + "\n</style>\n";
  page += "<style>" + std::string(kStyle) + "</style>\n";
  // The library is code, not data, so it cannot be escaped; it contains no "</script" (checked by
  // tests/verify/test_html_report.cpp), which is all the HTML parser looks for inside <script>.
  page += "<script>\n" + std::string(dygraphs_script()) + "\n</script>\n";
  page += "</head>\n<body>\n";
  page += fmt::format(
      "<h1>rtmor compare: {}</h1>\n<p><span id=\"verdict\"></span> full model: {} states, "
      "reduced: {} states, inputs: {}, outputs: {}.</p>\n",
      html_escape(title), result.full_order, result.reduced_order, result.input_names.size(),
      result.output_names.size());
  if (!result.time_reference.empty())
    page += "<p class=\"note\">Full model's time responses: " + html_escape(result.time_reference) +
            ".</p>\n";
  for (const std::string& note : result.notes)
    page += "<p class=\"note\">" + html_escape(note) + ".</p>\n";
  page += R"html(
<h2>Summary (worst value of each metric)</h2>
<table><thead><tr><th>channel</th><th>signal</th><th>model</th><th>metric</th><th>value</th>
<th>limit</th><th>result</th><th>worst at</th></tr></thead><tbody id="summary-body"></tbody></table>
<details><summary>All metrics</summary>
<table><thead><tr><th>channel</th><th>signal</th><th>model</th><th>metric</th><th>value</th>
<th>limit</th><th>result</th><th>worst at</th></tr></thead><tbody id="metrics-body"></tbody></table></details>
<h2>Frequency response</h2>
<p>Input-output pair: <select id="pair"></select> <span class="note" id="nyquist"></span></p>
<div id="bode-mag" class="plot"></div>
<div id="bode-phase" class="plot"></div>
<h2>Hankel singular values</h2>
<div id="hsv" class="plot"></div>
<p class="note" id="hsv-note"></p>
<h2>Time responses</h2>
<p>Run: <select id="run"></select> Output: <select id="output"></select>
<span class="note" id="time-note"></span></p>
<div id="time" class="plot"></div>
<div id="time-err" class="plot"></div>
<p class="note">Drag to zoom, double-click to reset; hover for values. Plots: dygraphs
(MIT licence), inlined.</p>
)html";
  page += "<script type=\"application/json\" id=\"report-data\">" + data + "</script>\n";
  page += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace rtmor
