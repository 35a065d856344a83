// Step 6 of the planar analysis: each piece outer boundary or interior barrier, by reachability just off its
// two sides; a duplicate takes its original's classification.
#include <algorithm>
#include <cmath>
#include <string>

#include "planar/analysis.hpp"

namespace frontier::planar {
namespace {

// The distance from x (a point of `piece`) to the nearest other curve, up to `reach`: the piece's own
// segments are left out, and so are curves within the overlap tolerance (the same arc traced again).
double clearance(const PlanarAnalysis& state, const PieceData& piece, const Vec& x, double reach) {
  double nearest = reach;
  const Track& own = state.tracks[piece.track];
  for (int k : state.grid->query(box_around(x, nearest))) {
    const Segment& seg = state.segments[k];
    const Track& B = state.tracks[seg.track];
    const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1], mid = 0.5 * (b0 + b1);
    if (B.index == own.index && ((mid > piece.t0 && mid < piece.t1) ||
                                 (own.closed && mid + own.L > piece.t0 && mid + own.L < piece.t1)))
      continue;
    const auto [polyline, lambda] = segment_distance(x, B.p[seg.i], B.p[seg.i + 1]);
    if (polyline - 2 * B.dev[seg.i] > nearest) continue;
    const double t = refine_closest(B, x, b0 + lambda * (b1 - b0), b0, b1);
    const double d = (B.at(t) - x).norm();
    if (d > state.overlap()) nearest = std::min(nearest, d);
  }
  return nearest;
}

// The fractions of a piece's length at which its sides are tested, the middle first.
std::vector<double> test_fractions(int count) {
  std::vector<double> fractions;
  for (int k = 0; k < count; ++k) fractions.push_back((k + 0.5) / count);
  std::stable_sort(fractions.begin(), fractions.end(),
                   [](double a, double b) { return std::fabs(a - 0.5) < std::fabs(b - 0.5); });
  return fractions;
}

// A piece's polyline with its length in the plane up to each point, and the curve parameter at a fraction of
// that length. Fractions of the plane length, not of the parameter: next to a fold the plane distance grows
// with the square of the parameter, and a parameter fraction would put a test point almost on the piece's
// end, where the offset would reach past the curve that meets it there.
struct PlaneLength {
  explicit PlaneLength(const PieceData& of) : piece(of), along{0.0} {
    for (std::size_t i = 0; i + 1 < piece.points.size(); ++i)
      along.push_back(along.back() + (piece.points[i + 1] - piece.points[i]).norm());
  }
  double total() const { return along.back(); }
  double parameter_at(double f) const {
    const double target = f * total();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(along.begin(), along.end(), target) - along.begin() - 1);
    const std::size_t j = std::min(i, along.size() - 2);
    const double w = along[j + 1] > along[j] ? (target - along[j]) / (along[j + 1] - along[j]) : 0.0;
    return piece.params[j] + std::clamp(w, 0.0, 1.0) * (piece.params[j + 1] - piece.params[j]);
  }

  const PieceData& piece;
  std::vector<double> along;
};

// How many test points beside a piece are reachable on either side, and how close to it they had to be.
struct SideCounts {
  int left = 0, right = 0, tested = 0;
  double smallest_offset = kInf;
};

SideCounts test_sides(const PlanarAnalysis& state, const PieceData& piece,
                      const std::vector<double>& fractions) {
  const PlanarWorkspaceOptions& options = state.options;
  const Track& track = state.tracks[piece.track];
  const PlaneLength length(piece);
  SideCounts counts;
  for (double f : fractions) {
    const double t = length.parameter_at(f);
    // The offset stays well below the distance to the piece's ends and to every other curve, so that the
    // test points are beside this piece and not beyond a curve that meets it at an end or runs close beside
    // it (a curve that leaves another tangentially is only ~d^2 away from it at a distance d from where it
    // leaves).
    const double reach = 4 * options.side_offset * state.scale;
    const double offset =
        std::min({options.side_offset * state.scale, 0.1 * std::min(f, 1 - f) * length.total(),
                  0.25 * clearance(state, piece, track.at(t), reach)});
    counts.smallest_offset = std::min(counts.smallest_offset, offset);
    Vec d = track.d(t);
    if (!(d.norm() > 0))
      d = track.at(t + 1e-6 * (piece.t1 - piece.t0)) - track.at(t - 1e-6 * (piece.t1 - piece.t0));
    if (!(d.norm() > 0)) continue;
    const Vec normal = Vec(-d.y(), d.x()).normalized();
    const Vec x = track.at(t);
    Eigen::VectorXd hint;
    const Eigen::VectorXd* hint_ptr = nullptr;
    if (track.curve->inputs) {
      hint = track.curve->inputs(track.wrap(t));
      hint_ptr = &hint;
    }
    counts.left += state.reachable(x + offset * normal, hint_ptr) ? 1 : 0;
    counts.right += state.reachable(x - offset * normal, hint_ptr) ? 1 : 0;
    ++counts.tested;
  }
  return counts;
}

// Piece k classified by the majority of its test points, with a note where they disagree or see nothing.
void classify(PlanarAnalysis& state, int k, const std::vector<double>& fractions) {
  const PieceData& piece = state.pieces[k];
  const std::string name = "piece " + std::to_string(k) + " of " + state.tracks[piece.track].name();
  const SideCounts c = test_sides(state, piece, fractions);
  if (c.smallest_offset < 1e-3 * state.options.side_offset * state.scale) {
    state.out.notes.push_back(name + " is only " + number(PlaneLength(piece).total()) +
                              " long: its sides are tested as close as " + number(c.smallest_offset));
  }
  PlanarPiece& result = state.out.pieces[k];
  result.reachable_left = 2 * c.left > c.tested;
  result.reachable_right = 2 * c.right > c.tested;
  if ((c.left != 0 && c.left != c.tested) || (c.right != 0 && c.right != c.tested)) {
    state.out.notes.push_back(name + ": reachability changes along it (left " + std::to_string(c.left) +
                              " of " + std::to_string(c.tested) + ", right " + std::to_string(c.right) +
                              " of " + std::to_string(c.tested) + " test points); the majority decides");
  }
  result.kind = result.reachable_left != result.reachable_right ? PieceKind::kOuter : PieceKind::kInterior;
  if (!result.reachable_left && !result.reachable_right) {
    state.out.notes.push_back(
        name +
        " is unreachable on both sides (a curve of zero thickness, or outside the workspace): "
        "treated as interior");
  }
}

}  // namespace

void classify_pieces(PlanarAnalysis& state) {
  const std::vector<double> fractions = test_fractions(state.options.classification_points);
  const int n = static_cast<int>(state.pieces.size());
  for (int k = 0; k < n; ++k)
    if (state.out.pieces[k].duplicate_of < 0) classify(state, k, fractions);
  for (int k = 0; k < n; ++k) {
    PlanarPiece& result = state.out.pieces[k];
    if (result.duplicate_of < 0) continue;
    const PlanarPiece& original = state.out.pieces[result.duplicate_of];
    result.kind = original.kind;
    result.reachable_left = state.flipped[k] ? original.reachable_right : original.reachable_left;
    result.reachable_right = state.flipped[k] ? original.reachable_left : original.reachable_right;
  }
}

}  // namespace frontier::planar
