// fx9 bench's chart, drawn by gnuplot (Debian's gnuplot-nox, its pngcairo terminal): one
// horizontal bar per figure on a logarithmic time axis, the median as the bar and the min..max
// range as an error bar, labelled with milliseconds and frames per second.
#pragma once

#include <string>
#include <vector>

namespace fx9_tools {

struct PlotBar {
  std::string label;
  double min_ms = 0, median_ms = 0, max_ms = 0;
  unsigned rgb = 0x4477aa;  // the bar's colour, 0xRRGGBB (one per group of figures)
};

// "" when gnuplot can be run, else how to get it (checked before a long bench starts).
std::string gnuplot_missing();

// Writes the chart to `png` (complete or not at all); "" or what failed, with gnuplot's message.
std::string plot_bench(const std::vector<PlotBar>& bars, const std::string& title,
                       const std::string& png);

}  // namespace fx9_tools
