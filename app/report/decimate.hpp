#pragma once
/// \file
/// A line's samples reduced to what a plot of it at a given width can show: per pixel column
/// of the time axis, its first and last sample and its smallest and largest value, in the order
/// they occur (M4: Jugel et al., "M4: a visualization-oriented time series data aggregation",
/// VLDB 2014: the line drawn through them sets the same pixels as the line through every
/// sample). A chattering signal keeps its envelope, filled, and a spike its height, which
/// every-k-th-sample decimation loses; a line with no more samples than columns is kept whole.
/// simplify() then drops what lies on a straight line to within half a pixel, which a smooth
/// stretch does.

#include <vector>

namespace robosmc::app {

struct Point {
  double t = 0.0;
  double v = 0.0;
};

/// The samples (t[k], v[k]) with t in [t_begin, t_end] and v finite (t non-decreasing), reduced
/// to at most 4 per bucket of `buckets` equal parts of [t_begin, t_end] (buckets >= 1): the
/// first sample, the first minimum and the first maximum, the last sample of each, in time order,
/// each sample once.
std::vector<Point> min_max_decimate(const std::vector<double>& t, const std::vector<double>& v,
                                    double t_begin, double t_end, int buckets);

/// `points` with every point dropped that lies within `tolerance` of the line its neighbours
/// left in draw (Ramer–Douglas–Peucker), distances measured after scaling t by `t_scale` and v
/// by `v_scale` (pixels per unit: a tolerance of half a pixel changes no pixel of the line).
/// The first and the last point stay.
std::vector<Point> simplify(const std::vector<Point>& points, double t_scale, double v_scale,
                            double tolerance);

}  // namespace robosmc::app
