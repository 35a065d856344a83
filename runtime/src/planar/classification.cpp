// Step 6 of the planar analysis: each piece outer boundary or interior barrier, by the reachability of the
// faces on its two sides (a few test points a face, see faces.hpp); a duplicate takes its original's
// classification.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "planar/analysis.hpp"
#include "planar/faces.hpp"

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

// One reachability test just off a piece, on its left (`left`) or right, at fraction f of its plane length.
struct SideTest {
  bool made = false;  // false where the piece has no direction to take a normal from
  bool reachable = false;
  double offset = 0;
};

// What every test of the classification reads: the analysis, the fractions of a side's length at which a face
// is tested, and each piece's length in the plane (built once: a piece is tested several times).
struct Tests {
  Tests(PlanarAnalysis& analysis, std::vector<double> at) : state(analysis), fractions(std::move(at)) {
    for (const PieceData& piece : state.pieces) lengths.emplace_back(piece);
  }

  PlanarAnalysis& state;
  const std::vector<double> fractions;
  std::vector<PlaneLength> lengths;
};

SideTest test_side(const Tests& tests, const HalfEdge& side, double f, ReachSearch search) {
  const PlanarAnalysis& state = tests.state;
  const PlanarWorkspaceOptions& options = state.options;
  const PlaneLength& length = tests.lengths[side.piece];
  const PieceData& piece = length.piece;
  const bool left = side.forward;
  const Track& track = state.tracks[piece.track];
  const double t = length.parameter_at(f);
  // The offset stays well below the distance to the piece's ends and to every other curve, so that the test
  // point is beside this piece and not beyond a curve that meets it at an end or runs close beside it (a
  // curve that leaves another tangentially is only ~d^2 away from it at a distance d from where it leaves).
  const double reach = 4 * options.side_offset * state.scale;
  SideTest test;
  test.offset = std::min({options.side_offset * state.scale, 0.1 * std::min(f, 1 - f) * length.total(),
                          0.25 * clearance(state, piece, track.at(t), reach)});
  Vec d = track.d(t);
  if (!(d.norm() > 0))
    d = track.at(t + 1e-6 * (piece.t1 - piece.t0)) - track.at(t - 1e-6 * (piece.t1 - piece.t0));
  if (!(d.norm() > 0)) return test;
  const Vec normal = Vec(-d.y(), d.x()).normalized();
  Eigen::VectorXd hint;
  const Eigen::VectorXd* hint_ptr = nullptr;
  if (track.curve->inputs) {
    hint = track.curve->inputs(track.wrap(t));
    hint_ptr = &hint;
  }
  test.made = true;
  test.reachable =
      state.reachable(track.at(t) + (left ? test.offset : -test.offset) * normal, hint_ptr, search);
  return test;
}

std::string side_name(const PlanarAnalysis& state, const HalfEdge& side) {
  return std::string(side.forward ? "left" : "right") + " of piece " + std::to_string(side.piece) + " of " +
         state.tracks[state.pieces[side.piece].track].name();
}

// What the tests say of one face: reachable by the majority of the tests beside its longest sides, and
// `mixed` when any side disagrees (a gap in its boundary joins two faces, or a test missed).
struct FaceVerdict {
  bool reachable = false, mixed = false;
  int tested = 0, reachable_tests = 0;
  double smallest_offset = kInf;
};

// The face of `cycle` tested at `fractions.size()` points beside its longest sides, the middles first (a face
// bounded by one closed curve is tested at several points along it); `primary` gets the sides whose middles
// were tested.
FaceVerdict test_face(const Tests& tests, const std::vector<HalfEdge>& sides, std::vector<bool>& primary) {
  const std::vector<double>& fractions = tests.fractions;
  FaceVerdict verdict;
  const int wanted = static_cast<int>(fractions.size());
  for (std::size_t j = 0; j < fractions.size() && verdict.tested < wanted; ++j) {
    for (std::size_t i = 0; i < sides.size() && verdict.tested < wanted; ++i) {
      const SideTest test = test_side(tests, sides[i], fractions[j], ReachSearch::kEverywhere);
      if (!test.made) continue;
      if (j == 0) primary[i] = true;
      verdict.smallest_offset = std::min(verdict.smallest_offset, test.offset);
      verdict.reachable_tests += test.reachable ? 1 : 0;
      ++verdict.tested;
    }
  }
  verdict.reachable = 2 * verdict.reachable_tests > verdict.tested;
  verdict.mixed = verdict.reachable_tests != 0 && verdict.reachable_tests != verdict.tested;
  return verdict;
}

// Every other side of the face tested once, at its middle, for agreement with the verdict. Beside a
// reachable face the test searches everywhere (it converges at once from the side's hint); beside an
// unreachable one, near the hint only, which is cheap and finds the reachable side of a gap.
bool sides_agree(const Tests& tests, const std::vector<HalfEdge>& sides, const std::vector<bool>& primary,
                 bool reachable) {
  const ReachSearch search = reachable ? ReachSearch::kEverywhere : ReachSearch::kNearHint;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    if (primary[i]) continue;
    const SideTest test = test_side(tests, sides[i], 0.5, search);
    if (test.made && test.reachable != reachable) return false;
  }
  return true;
}

// The sides of a face, longest first.
std::vector<HalfEdge> longest_first(const Tests& tests, const std::vector<HalfEdge>& cycle) {
  std::vector<HalfEdge> sides = cycle;
  std::stable_sort(sides.begin(), sides.end(), [&](const HalfEdge& a, const HalfEdge& b) {
    return tests.lengths[a.piece].total() > tests.lengths[b.piece].total();
  });
  return sides;
}

FaceVerdict classify_face(const Tests& tests, const std::vector<HalfEdge>& cycle) {
  PlanarAnalysis& state = tests.state;
  const std::vector<HalfEdge> sides = longest_first(tests, cycle);
  std::vector<bool> primary(sides.size(), false);
  FaceVerdict verdict = test_face(tests, sides, primary);
  if (!verdict.mixed) verdict.mixed = !sides_agree(tests, sides, primary, verdict.reachable);
  const std::string name = "the face on the " + side_name(state, cycle.front()) + " (" +
                           std::to_string(cycle.size()) + " piece sides)";
  if (verdict.tested > 0 && verdict.smallest_offset < 1e-3 * state.options.side_offset * state.scale) {
    state.out.notes.push_back(name + " is tested as close as " + number(verdict.smallest_offset) +
                              " to its boundary");
  }
  if (verdict.mixed) {
    state.out.notes.push_back(name +
                              ": its sides disagree on reachability (a gap in its boundary, or a missed "
                              "test); each side is classified by its own test points");
  }
  return verdict;
}

// A side of a mixed face, by the majority of its own test points.
bool side_reachable(const Tests& tests, const HalfEdge& side) {
  int tested = 0, reachable = 0;
  for (double f : tests.fractions) {
    const SideTest test = test_side(tests, side, f, ReachSearch::kEverywhere);
    if (!test.made) continue;
    ++tested;
    reachable += test.reachable ? 1 : 0;
  }
  return 2 * reachable > tested;
}

// Piece k's kind from the reachability of its two sides.
void set_kind(PlanarAnalysis& state, int k) {
  PlanarPiece& result = state.out.pieces[k];
  result.kind = result.reachable_left != result.reachable_right ? PieceKind::kOuter : PieceKind::kInterior;
  if (!result.reachable_left && !result.reachable_right) {
    state.out.notes.push_back(
        "piece " + std::to_string(k) + " of " + state.tracks[state.pieces[k].track].name() +
        " is unreachable on both sides (a curve of zero thickness, or outside the workspace): "
        "treated as interior");
  }
}

// The pieces before and after piece k along its curve (pieces of one curve are consecutive, in order; a
// closed curve wraps), -1 where there is none.
std::pair<int, int> curve_neighbours(const PlanarAnalysis& state, int k) {
  const int n = static_cast<int>(state.pieces.size());
  const int track = state.pieces[k].track;
  int first = k, last = k;
  while (first > 0 && state.pieces[first - 1].track == track) --first;
  while (last + 1 < n && state.pieces[last + 1].track == track) ++last;
  const bool closed = state.tracks[track].closed;
  int before = k > first ? k - 1 : (closed ? last : -1);
  int after = k < last ? k + 1 : (closed ? first : -1);
  if (before == k) before = -1;
  if (after == k) after = -1;
  return {before, after};
}

// A piece too short to be an edge lies inside one vertex of the arrangement, where its sides cannot be told
// from its curve's through that vertex: when the edges before and after it along its curve agree on both
// sides, it takes theirs. Its own test points would sit within a fraction of its length of a curve, where
// the inverse kinematics of the unreachable side creeps for every start.
bool takes_curves_sides(PlanarAnalysis& state, int k) {
  const auto [before, after] = curve_neighbours(state, k);
  if (before < 0 || after < 0) return false;
  std::pair<bool, bool> sides[2];
  for (int i = 0; i < 2; ++i) {
    const int j = i == 0 ? before : after;
    // A duplicate is classified with its original, later: its sides are the original's, flipped with it.
    const int edge = state.out.pieces[j].duplicate_of >= 0 ? state.out.pieces[j].duplicate_of : j;
    if (!is_edge(state, edge)) return false;
    const PlanarPiece& p = state.out.pieces[edge];
    sides[i] = edge != j && state.flipped[j] ? std::make_pair(p.reachable_right, p.reachable_left)
                                             : std::make_pair(p.reachable_left, p.reachable_right);
  }
  if (sides[0] != sides[1]) return false;
  state.out.pieces[k].reachable_left = sides[0].first;
  state.out.pieces[k].reachable_right = sides[0].second;
  return true;
}

}  // namespace

void classify_pieces(PlanarAnalysis& state) {
  const Tests tests(state, test_fractions(state.options.classification_points));
  const int n = static_cast<int>(state.pieces.size());
  const FaceCycles faces = trace_faces(state);
  std::vector<FaceVerdict> verdicts;
  for (const std::vector<HalfEdge>& cycle : faces.cycles) verdicts.push_back(classify_face(tests, cycle));
  // A side on a mixed face (or on none), by its own test points.
  const auto reachable = [&](int cycle, const HalfEdge& side) {
    return cycle < 0 || verdicts[cycle].mixed ? side_reachable(tests, side) : verdicts[cycle].reachable;
  };
  for (int k = 0; k < n; ++k) {
    if (state.out.pieces[k].duplicate_of >= 0 || !is_edge(state, k)) continue;
    state.out.pieces[k].reachable_left = reachable(faces.left[k], HalfEdge{k, true});
    state.out.pieces[k].reachable_right = reachable(faces.right[k], HalfEdge{k, false});
    set_kind(state, k);
  }
  for (int k = 0; k < n; ++k) {
    if (state.out.pieces[k].duplicate_of >= 0 || is_edge(state, k)) continue;
    if (!takes_curves_sides(state, k)) {
      state.out.pieces[k].reachable_left = side_reachable(tests, HalfEdge{k, true});
      state.out.pieces[k].reachable_right = side_reachable(tests, HalfEdge{k, false});
    }
    set_kind(state, k);
  }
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
