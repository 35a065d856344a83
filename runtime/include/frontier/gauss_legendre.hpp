// The 8-point Gauss-Legendre rule on [-1, 1], for integrals of smooth functions over a patch: exact for
// polynomials up to degree 15.
#pragma once

namespace frontier {

constexpr int kGaussLegendrePoints = 8;
constexpr double kGaussLegendreNodes[kGaussLegendrePoints] = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double kGaussLegendreWeights[kGaussLegendrePoints] = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

}  // namespace frontier
