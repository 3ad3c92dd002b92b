// Grouped bar charts: layout (axes, ticks, bars, labels, legend) on a Canvas, then writePng.
#include "facet/bench/Plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Raster.h"

namespace facet::bench {

namespace {

constexpr Color kBackground{255, 255, 255};
constexpr Color kInk{30, 30, 30};
constexpr Color kGrid{225, 225, 225};
constexpr Color kPalette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                              {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};

bool usable(double v, bool logScale) { return std::isfinite(v) && (logScale ? v > 0.0 : v >= 0.0); }

std::string formatNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// The y axis: a value-to-fraction mapping and the tick values, for linear (1-2-5 steps) or log (decades).
struct Axis {
    bool logScale = false;
    double lo = 0.0, hi = 1.0;  // in value units (log: powers of ten)
    std::vector<double> ticks;

    double fraction(double v) const {
        if (logScale) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
        return (v - lo) / (hi - lo);
    }
};

Axis makeAxis(const BarChart& chart) {
    Axis axis;
    axis.logScale = chart.logScale;
    double minV = INFINITY, maxV = -INFINITY;
    for (const BarSeries& s : chart.series)
        for (double v : s.values)
            if (usable(v, chart.logScale)) minV = std::min(minV, v), maxV = std::max(maxV, v);
    if (chart.logScale) {
        if (!(minV <= maxV)) minV = 1.0, maxV = 10.0;
        axis.lo = std::pow(10.0, std::floor(std::log10(minV)));
        axis.hi = std::pow(10.0, std::ceil(std::log10(maxV)));
        if (axis.hi <= axis.lo) axis.hi = axis.lo * 10.0;
        for (double t = axis.lo; t <= axis.hi * 1.0001; t *= 10.0) axis.ticks.push_back(t);
        return axis;
    }
    if (!(maxV > 0.0)) maxV = 1.0;
    // A 1, 2 or 5 times a power of ten step giving 4 to 10 ticks.
    double raw = maxV / 5.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) { step = m * magnitude; break; }
    axis.lo = 0.0;
    axis.hi = std::ceil(maxV * 1.05 / step) * step;
    for (int i = 0; i * step <= axis.hi * 1.0001; ++i) axis.ticks.push_back(i * step);
    return axis;
}

}  // namespace

Status writeBarChartPng(const std::string& path, const BarChart& chart, uint32_t width, uint32_t height) {
    if (width < 200 || height < 150 || width > 8192 || height > 8192)
        return makeError("writeBarChartPng: size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is outside 200x150 .. 8192x8192");
    if (chart.groups.empty() || chart.series.empty())
        return makeError("writeBarChartPng: the chart '" + chart.title + "' has no groups or no series");

    Canvas canvas(width, height, kBackground);
    Axis axis = makeAxis(chart);
    int legendWidth = 0;
    for (const BarSeries& s : chart.series) legendWidth = std::max(legendWidth, Canvas::textWidth(s.name, 2) + 40);
    legendWidth = std::min(legendWidth, int(width) / 3);
    int tickLabelWidth = 0;
    for (double t : axis.ticks) tickLabelWidth = std::max(tickLabelWidth, Canvas::textWidth(formatNumber(t), 2));
    int left = tickLabelWidth + 24, right = int(width) - legendWidth - 20, top = 70, bottom = int(height) - 60;
    if (right - left < 50 || bottom - top < 50) return makeError("writeBarChartPng: the image is too small for its labels");

    canvas.text((int(width) - Canvas::textWidth(chart.title, 3)) / 2, 16, chart.title, 3, kInk);
    canvas.text(left, top - 24, chart.yLabel, 2, kInk);

    auto yOf = [&](double v) { return bottom - int(std::lround(axis.fraction(v) * (bottom - top))); };
    for (double t : axis.ticks) {
        int y = yOf(t);
        canvas.hline(left + 1, right, y, kGrid);
        canvas.hline(left - 6, left, y, kInk);
        std::string label = formatNumber(t);
        canvas.text(left - 10 - Canvas::textWidth(label, 2), y - Canvas::textHeight(2) / 2, label, 2, kInk);
    }

    double groupWidth = double(right - left) / double(chart.groups.size());
    double barWidth = groupWidth * 0.8 / double(chart.series.size());
    for (size_t g = 0; g < chart.groups.size(); ++g) {
        double groupLeft = left + g * groupWidth + groupWidth * 0.1;
        for (size_t s = 0; s < chart.series.size(); ++s) {
            if (g >= chart.series[s].values.size() || !usable(chart.series[s].values[g], axis.logScale)) continue;
            double v = std::min(chart.series[s].values[g], axis.hi);
            int x0 = int(groupLeft + s * barWidth), x1 = std::max(int(groupLeft + (s + 1) * barWidth) - 1, x0 + 1);
            int y = axis.logScale && v < axis.lo ? bottom : yOf(v);
            canvas.fillRect(x0, y, x1, bottom, kPalette[s % std::size(kPalette)]);
        }
        // Group labels shrink to scale 1 when they would overlap their neighbours.
        const std::string& label = chart.groups[g];
        int scale = Canvas::textWidth(label, 2) <= int(groupWidth) - 4 ? 2 : 1;
        int center = int(left + (g + 0.5) * groupWidth);
        canvas.text(center - Canvas::textWidth(label, scale) / 2, bottom + 12, label, scale, kInk);
    }
    canvas.vline(left, top, bottom, kInk);
    canvas.hline(left, right, bottom, kInk);

    int legendX = right + 20, legendY = top;
    for (size_t s = 0; s < chart.series.size(); ++s) {
        int y = legendY + int(s) * 28;
        canvas.fillRect(legendX, y, legendX + 18, y + 18, kPalette[s % std::size(kPalette)]);
        canvas.text(legendX + 26, y + 2, chart.series[s].name, 2, kInk);
    }
    Status written = writePng(path, canvas.image());
    if (!written.ok()) return makeError("writeBarChartPng: " + written.message());
    return Status::success();
}

}  // namespace facet::bench
