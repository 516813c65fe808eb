// report.html: one self-contained page with a run's numbers and plots (Chart.js from Debian's libjs-chart.js,
// inlined so the page opens offline).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ped::scenarios {

struct ReportSeries {
  std::string label;
  std::vector<double> x, y;
  bool points_only = false;  ///< markers without a line (e.g. a contact point)
  std::string color;         ///< CSS colour; empty = palette
};

struct ReportPlot {
  std::string title;
  std::string x_label, y_label;  ///< with units, e.g. "t [ms]"
  std::vector<ReportSeries> series;
  std::optional<std::pair<double, double>> shade_x;  ///< shaded x interval (e.g. the HIC15 window)
  std::string shade_label;
  bool equal_aspect = false;  ///< x and y in the same units at the same scale (trajectories, snapshots)
  /// More shaded x intervals, each in its own colour (e.g. one HIC15 window per compared run).
  struct Shade {
    double x0 = 0.0, x1 = 0.0;
    std::string label, color;  ///< CSS colour; empty = the default orange
  };
  std::vector<Shade> shades = {};
};

/// A titled part of a page: a paragraph, a table (first row: the header; `row_class` per further row, a CSS class
/// of the page: "yes" green, "no" red, "na" grey, "" none) and its plots.
struct ReportSection {
  std::string title, text;
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> row_class;
  std::vector<ReportPlot> plots;
};

struct Report {
  std::string title;
  std::string subtitle;
  std::vector<std::pair<std::string, std::string>> facts;  ///< headline numbers: name, value with unit
  /// A table of numbers side by side (first row: the header), e.g. the runs of `pedimpact compare`.
  std::vector<std::vector<std::string>> table;
  std::vector<ReportPlot> plots;
  std::vector<ReportPlot> snapshots;  ///< small multiples (kinematic snapshots)
  std::vector<ReportSection> sections;  ///< after the plots and snapshots
  std::string footer;
};

/// Writes the page (atomically). `chart_js` is the path of Chart.js's UMD build; a missing file is an InputError
/// naming the Debian package to install.
void write_report(const Report& r, const std::string& path,
                  const std::string& chart_js = "/usr/share/javascript/chart.js/chart.min.js");

/// Keeps at most `max_points` of a series (every k-th sample plus the extremes of each bucket), so pages stay light.
ReportSeries decimate(const ReportSeries& s, std::size_t max_points = 1500);

}  // namespace ped::scenarios
