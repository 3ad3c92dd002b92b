#pragma once
// Grouped bar charts as PNG files, for benchmark figures; no plotting tool needed.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"

namespace facet::bench {

/// One series of bars: one value per group, drawn in the same color in every group.
struct BarSeries {
    std::string name;            ///< legend entry
    std::vector<double> values;  ///< one per BarChart::groups entry (missing or NaN values draw no bar)
};

/// A grouped bar chart: groups along x, one bar per series in each group.
struct BarChart {
    std::string title;                ///< drawn at the top
    std::string yLabel;               ///< drawn above the y axis
    std::vector<std::string> groups;  ///< x labels
    std::vector<BarSeries> series;    ///< bars per group
    bool logScale = false;            ///< logarithmic y axis (values <= 0 draw no bar)
};

/// Renders the chart (axes, ticks with numbers, group labels, legend) and writes it as a PNG.
Status writeBarChartPng(const std::string& path, const BarChart& chart, uint32_t width = 1200,
                        uint32_t height = 700);

}  // namespace facet::bench
