// The SVG plane figure: labels of markers that crowd together are set where they overlap nothing.
#include "output/svg_figure.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace {

struct LabelBox {
  double x0, y0, x1, y1;
};

// The box of every marker label in the document: its baseline's left end, font-size 11, at most 6.5 units
// a character (what the figure assumes).
std::vector<LabelBox> label_boxes(const std::string& svg) {
  std::vector<LabelBox> boxes;
  const std::regex text(R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" font-size="11">([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    boxes.push_back({x, y - 11, x + 6.5 * static_cast<double>((*it)[3].length()), y});
  }
  return boxes;
}

TEST(PlaneFigure, LabelsOfMarkersAtNearlyOnePlaceDoNotOverlap) {
  frontier::output::PlaneFigure figure(-1, 1, -1, 1, "title", "subtitle");
  const std::vector<Eigen::Vector2d> points = {{0, 0},     {1e-3, 0},    {0, 1e-3}, {-1e-3, 0},
                                               {0, -1e-3}, {2e-3, 2e-3}, {0.01, 0}, {0.5, 0.5}};
  for (std::size_t i = 0; i < points.size(); ++i) figure.marker(points[i], "red", std::to_string(10 + i));
  const std::vector<LabelBox> boxes = label_boxes(figure.str());
  ASSERT_EQ(boxes.size(), points.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const bool overlap = boxes[i].x0 < boxes[j].x1 && boxes[j].x0 < boxes[i].x1 &&
                           boxes[i].y0 < boxes[j].y1 && boxes[j].y0 < boxes[i].y1;
      EXPECT_FALSE(overlap) << "labels " << 10 + i << " and " << 10 + j;
    }
  }
}

TEST(PlaneFigure, ALoneLabelSitsUpAndRightOfItsMarkerWithoutALeader) {
  frontier::output::PlaneFigure figure(-1, 1, -1, 1, "title", "subtitle");
  figure.marker({0, 0}, "red", "7");
  const std::string svg = figure.str();
  const std::vector<LabelBox> boxes = label_boxes(svg);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].x0, figure.X(0) + 5, 1e-9);
  EXPECT_NEAR(boxes[0].y1, figure.Y(0) - 5, 1e-2);
  EXPECT_EQ(svg.find("stroke-width=\"0.5\""), std::string::npos);
}

}  // namespace
