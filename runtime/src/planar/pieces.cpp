// Step 5 of the planar analysis: the pieces of the curves between their cuts, and the pieces that repeat
// earlier ones (the same arc traced twice), which are kept but counted once.
#include <algorithm>
#include <string>
#include <utility>

#include "planar/analysis.hpp"

namespace frontier::planar {
namespace {

// Whether the test points of a piece that lie on another (`on`, from the piece's begin to its end) are
// those nearest one of its ends, the begin if `from_begin`: on up to some point, and off beyond it.
bool on_only_near_end(const std::vector<bool>& on, bool from_begin) {
  const auto off = [&](std::size_t i) { return !on[from_begin ? i : on.size() - 1 - i]; };
  for (std::size_t i = 0; i + 1 < on.size(); ++i)
    if (off(i) && !off(i + 1)) return false;
  return true;
}

// Whether piece p leaves piece q (or q leaves p) from an end they share, with so close a contact there that
// test points near it lie on both (two singular curves that osculate where they meet, the distance
// between them growing like a high power of the distance from the vertex): two curves, not one traced
// twice, and both rightly kept. p_on_q and q_on_p are the test points of each on the other.
bool departs_from_shared_end(const PieceData& p, const PieceData& q, const std::vector<bool>& p_on_q,
                             const std::vector<bool>& q_on_p, double join) {
  for (const bool p_begin : {true, false}) {
    for (const bool q_begin : {true, false}) {
      const Vec& a = p_begin ? p.points.front() : p.points.back();
      const Vec& b = q_begin ? q.points.front() : q.points.back();
      if ((a - b).norm() <= join && on_only_near_end(p_on_q, p_begin) && on_only_near_end(q_on_p, q_begin))
        return true;
    }
  }
  return false;
}

PieceData make_piece(const Track& track, double t0, double t1) {
  PieceData piece;
  piece.track = track.index;
  piece.t0 = t0;
  piece.t1 = t1;
  piece.params.push_back(t0);
  // The samples strictly inside (t0, t1), reading a closed curve's samples a second time past its length.
  const double tol = kSameParameter * track.L;
  for (int lap = 0; lap < 2; ++lap) {
    const double shift = lap * track.L;
    for (double s : track.s) {
      const double t = s + shift;
      if (t > t0 + tol && t < t1 - tol && (lap == 0 || s > 0)) piece.params.push_back(t);
    }
    if (!track.closed) break;
  }
  piece.params.push_back(t1);
  for (double t : piece.params) {
    piece.points.push_back(track.at(t));
    piece.box.add(piece.points.back());
  }
  return piece;
}

// The closest point of a piece to x: its parameter and distance. When the polyline is farther than `give_up`
// (which must allow for the polyline's deviation from the curve) the curve is not consulted and the
// polyline's distance is returned.
std::pair<double, double> closest_on_piece(const Track& track, const PieceData& piece, const Vec& x,
                                           double give_up = kInf) {
  double best = kInf, t = piece.t0;
  for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
    const auto [dist, lambda] = segment_distance(x, piece.points[i], piece.points[i + 1]);
    if (dist < best) {
      best = dist;
      t = piece.params[i] + lambda * (piece.params[i + 1] - piece.params[i]);
    }
  }
  if (best > give_up) return {t, best};
  t = refine_closest(track, x, t, piece.t0, piece.t1);
  return {t, (track.at(t) - x).norm()};
}

// The cuts of a curve wrapped into its range, sorted and merged where they are the same parameter; an open
// curve's ends are no cuts.
std::vector<double> merged_cuts(const Track& track) {
  const double same = kSameParameter * track.L;
  std::vector<double> cuts;
  for (double c : track.cuts) {
    const double t = track.wrap(c);
    if (!track.closed &&
        (track.parameter_distance(t, 0) <= same || track.parameter_distance(t, track.L) <= same))
      continue;
    cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> merged;
  for (double c : cuts)
    if (merged.empty() || c - merged.back() > same) merged.push_back(c);
  if (track.closed && merged.size() > 1 && merged.front() + track.L - merged.back() <= same)
    merged.pop_back();
  return merged;
}

// The parameter ranges between consecutive cuts; a closed curve's last range runs past its length.
std::vector<std::pair<double, double>> ranges_between(const Track& track, const std::vector<double>& cuts) {
  std::vector<std::pair<double, double>> ranges;
  if (!track.closed) {
    double prev = 0;
    for (double c : cuts) {
      ranges.emplace_back(prev, c);
      prev = c;
    }
    ranges.emplace_back(prev, track.L);
  } else if (cuts.empty()) {
    ranges.emplace_back(0.0, track.L);
  } else {
    for (std::size_t i = 0; i < cuts.size(); ++i)
      ranges.emplace_back(cuts[i], i + 1 < cuts.size() ? cuts[i + 1] : cuts.front() + track.L);
  }
  return ranges;
}

constexpr int kOverlapPoints = 7;

// The test points of every piece, spread over its parameter, and how far its polyline strays from its curve.
struct OverlapTest {
  explicit OverlapTest(const PlanarAnalysis& analysis) : state(analysis) {
    const std::size_t n = state.pieces.size();
    test_points.resize(n);
    deviation.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const PieceData& P = state.pieces[k];
      const Track& track = state.tracks[P.track];
      for (int j = 0; j < kOverlapPoints; ++j)
        test_points[k].push_back(track.at(P.t0 + (P.t1 - P.t0) * (j + 0.5) / kOverlapPoints));
      for (double dv : track.dev) deviation[k] = std::max(deviation[k], dv);
    }
  }

  // Which test points of piece p lie on piece q.
  std::vector<bool> on_piece(int p, int q) const {
    const PieceData& Q = state.pieces[q];
    std::vector<bool> on;
    for (const Vec& x : test_points[p]) {
      const double d =
          closest_on_piece(state.tracks[Q.track], Q, x, 2 * deviation[q] + state.overlap()).second;
      on.push_back(d <= state.overlap());
    }
    return on;
  }

  const PlanarAnalysis& state;
  std::vector<std::vector<Vec>> test_points;
  std::vector<double> deviation;  // of the piece's polyline from its curve, at most
};

int count(const std::vector<bool>& on) { return static_cast<int>(std::count(on.begin(), on.end(), true)); }

// Piece k a duplicate of the earlier piece j: marked, with the way it runs along it.
void mark_duplicate(PlanarAnalysis& state, int k, int j) {
  const PieceData& P = state.pieces[k];
  const PieceData& Q = state.pieces[j];
  state.out.pieces[k].duplicate_of = j;
  const double tm = 0.5 * (P.t0 + P.t1);
  const double tq = closest_on_piece(state.tracks[Q.track], Q, state.tracks[P.track].at(tm)).first;
  state.flipped[k] = state.tracks[P.track].d(tm).dot(state.tracks[Q.track].d(tq)) < 0;
  state.duplicated[std::minmax(P.track, Q.track)].push_back(k);
}

// Whether piece k repeats an earlier piece that is no duplicate itself (then marked); a partial overlap on
// the way is noted.
void find_original(PlanarAnalysis& state, const OverlapTest& test, int k) {
  const PieceData& P = state.pieces[k];
  const double overlap = state.overlap();
  for (int j = 0; j < k; ++j) {
    if (state.out.pieces[j].duplicate_of >= 0) continue;
    const PieceData& Q = state.pieces[j];
    PlaneBox qb = Q.box;
    qb.inflate(overlap);
    if (!qb.overlaps(P.box)) continue;
    const std::vector<bool> p_mask = test.on_piece(k, j);
    const int p_on_q = count(p_mask);
    if (p_on_q == 0) continue;
    const std::vector<bool> q_mask = test.on_piece(j, k);
    const int q_on_p = count(q_mask);
    if (p_on_q == kOverlapPoints && q_on_p == kOverlapPoints) {
      mark_duplicate(state, k, j);
      return;
    }
    // Pieces not much larger than the tolerance lie within it of everything near them (a corner): no news.
    const bool tiny = std::min(P.box.extent(), Q.box.extent()) <= 10 * overlap;
    if (!tiny && (p_on_q >= 2 || q_on_p >= 2) && !departs_from_shared_end(P, Q, p_mask, q_mask, state.join)) {
      state.out.notes.push_back("piece " + std::to_string(k) + " of " + state.tracks[P.track].name() +
                                " partly overlaps piece " + std::to_string(j) + " of " +
                                state.tracks[Q.track].name() + " (" +
                                std::to_string(std::max(p_on_q, q_on_p)) + " of " +
                                std::to_string(kOverlapPoints) + " test points shared); both kept");
    }
  }
}

// One note per pair of curves whose pieces repeat each other.
void note_duplicates(PlanarAnalysis& state) {
  for (const auto& [key, list] : state.duplicated) {
    const std::string which = join_list(list, [](int k) { return std::to_string(k); });
    const std::string who = key.first == key.second
                                ? state.tracks[key.first].name() + " traces arcs of itself again"
                                : state.tracks[key.first].name() + " and " + state.tracks[key.second].name() +
                                      " trace the same arcs";
    state.out.notes.push_back(who + " (pieces " + which + " repeat earlier ones): each arc is counted once");
  }
}

// Contacts: one note per pair of curves, unless the pair's overlap was resolved into duplicate pieces.
void note_contacts(PlanarAnalysis& state) {
  std::map<std::pair<int, int>, std::pair<int, Vec>> by_pair;
  for (const Contact& c : state.contacts) {
    auto key = std::minmax(c.a, c.b);
    auto it = by_pair.find(key);
    if (it == by_pair.end()) {
      by_pair.emplace(key, std::make_pair(1, c.point));
    } else {
      ++it->second.first;
    }
  }
  for (const auto& [key, value] : by_pair) {
    if (state.duplicated.count(key)) continue;  // the overlap is explained: its pieces are recognised as one
    const std::string who = key.first == key.second
                                ? state.tracks[key.first].name() + " touches or overlaps itself"
                                : state.tracks[key.first].name() + " and " + state.tracks[key.second].name() +
                                      " touch tangentially or overlap";
    state.out.notes.push_back(who + " (" + std::to_string(value.first) + " contact points, e.g. " +
                              describe(value.second) + "); not cut there");
  }
}

}  // namespace

void cut_into_pieces(PlanarAnalysis& state) {
  for (Track& track : state.tracks) {
    if (track.degenerate) continue;
    track.cuts = merged_cuts(track);
    for (const auto& [t0, t1] : ranges_between(track, track.cuts)) {
      PieceData piece = make_piece(track, t0, t1);
      // A sliver between two cuts at (almost) the same point: its ends are one vertex for the loops.
      if (piece.box.extent() <= state.join) continue;
      state.pieces.push_back(std::move(piece));
    }
  }
  state.out.pieces.resize(state.pieces.size());
  for (std::size_t k = 0; k < state.pieces.size(); ++k) {
    const PieceData& piece = state.pieces[k];
    const Track& track = state.tracks[piece.track];
    PlanarPiece& result = state.out.pieces[k];
    result.curve = piece.track;
    // t0 < t1 <= t0 + L; past the length, t1 is read from the curve's start again.
    result.s_begin = track.wrap(piece.t0);
    result.s_end = piece.t1 <= track.L ? piece.t1 : piece.t1 - track.L;
    result.begin = piece.points.front();
    result.end = piece.points.back();
  }
}

void recognise_duplicates(PlanarAnalysis& state) {
  const OverlapTest test(state);
  state.flipped.assign(state.pieces.size(), false);
  for (int k = 0; k < static_cast<int>(state.pieces.size()); ++k) find_original(state, test, k);
  note_duplicates(state);
  note_contacts(state);
}

}  // namespace frontier::planar
