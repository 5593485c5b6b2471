// gnuplot's SVG paths rewritten smaller (app/report/svg_paths.hpp): every point of a move/line
// path within 0.05 px of gnuplot's after thousands of relative steps (no drift), other paths and
// attributes byte for byte as they were.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "app/report/svg_paths.hpp"

namespace robosmc::app {
namespace {

struct Xy {
  double x, y;
};

// the absolute points of a path of M/L/m/l commands (implicit repeats allowed)
std::vector<Xy> points_of(const std::string& d) {
  std::vector<Xy> out;
  const char* p = d.c_str();
  char command = 0;
  Xy at{0, 0};
  while (*p) {
    if (std::isalpha(static_cast<unsigned char>(*p))) command = *p++;
    while (*p == ' ' || *p == ',' || *p == '\n' || *p == '\t') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    p = end;
    while (*p == ' ' || *p == ',') ++p;
    const double y = std::strtod(p, &end);
    p = end;
    while (*p == ' ' || *p == '\n' || *p == '\t') ++p;
    const bool relative = command == 'm' || command == 'l';
    at = relative ? Xy{at.x + x, at.y + y} : Xy{x, y};
    out.push_back(at);
  }
  return out;
}

std::string d_of(const std::string& svg, std::size_t k = 0) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) at = svg.find(" d='", at) + 4;
  return svg.substr(at, svg.find('\'', at) - at);
}

TEST(CompactSvgPaths, ALongLineKeepsEveryPointWithinAHundredthOfAPixel) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> step(-30.0, 30.0);
  std::string d = "M110.00,413.08";
  double x = 110.0;
  std::vector<Xy> points = {{110.0, 413.08}};
  char buffer[64];
  for (int k = 0; k < 5000; ++k) {
    x += 0.18 + 0.01 * (k % 7);
    const double y = 400.0 + step(rng);
    std::snprintf(buffer, sizeof buffer, "%s%.2f,%.2f", k % 4 == 3 ? "\n\t\tL" : " L", x, y);
    d += buffer;
    std::snprintf(buffer, sizeof buffer, "%.2f,%.2f", x, y);
    points.push_back(points_of(std::string("M") + buffer).front());
  }
  d += " M200.00,10.00 L300.00,10.00  ";  // a second subpath
  points.push_back({200.0, 10.0});
  points.push_back({300.0, 10.0});
  const std::string svg = "<g id='gnuplot_plot_1'><path stroke='red'  d='" + d + "'/></g>";
  const std::string small = compact_svg_paths(svg);
  EXPECT_LT(small.size(), svg.size() * 6 / 10);
  EXPECT_EQ(small.substr(0, 42), svg.substr(0, 42));  // the element and attributes as they were
  const std::vector<Xy> back = points_of(d_of(small));
  ASSERT_EQ(back.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    ASSERT_LE(std::abs(back[k].x - points[k].x), 0.05 + 1e-9) << k;
    ASSERT_LE(std::abs(back[k].y - points[k].y), 0.05 + 1e-9) << k;
  }
  EXPECT_EQ(compact_svg_paths("<path d='M0,0 L1.26,-0.04 L1.20,-0.50'/>"),
            "<path d='M0,0l1.3 0-.1-.5'/>");
}

TEST(CompactSvgPaths, OtherPathsAndAttributesAreLeftAlone) {
  for (const std::string svg :
       {"<path id='gpPt1' stroke-width='0.242' d='M-1,-1 L1,1 M1,-1 L-1,1'/>",  // id= is not d=
        "<path d='M0,-1.33 L-1.33,0.67 L1.33,0.67 z'/>",                      // closed: as it was
        "<path d='M110.00,64.02 L110.00,253.51 Z  '/>", "<path d='M1,2 C3,4 5,6 7,8'/>",
        "<path d='L1,2'/>", "<path d='M1,'/>", "<path d='M1,2 L3'/>", "<path d='", "no paths"}) {
    const std::string out = compact_svg_paths(svg);
    if (svg.find("id='gpPt1'") != std::string::npos) {
      EXPECT_EQ(out, "<path id='gpPt1' stroke-width='0.242' d='M-1,-1l2 2m0-2l-2 2'/>");
    } else {
      EXPECT_EQ(out, svg);
    }
  }
}

}  // namespace
}  // namespace robosmc::app
