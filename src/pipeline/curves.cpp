#include "sharplines/curves.hpp"

#include <algorithm>
#include <cstdint>
#include <span>

namespace sharplines {

namespace {

// Visited flags per directed slot of the neighbour lists; marking an edge marks both slots.
struct EdgeMarks {
  const ClusterGraph& g;
  std::vector<std::size_t> slot;
  std::vector<std::uint8_t> used;
  explicit EdgeMarks(const ClusterGraph& graph) : g(graph), slot(graph.vertex_count() + 1, 0) {
    for (std::size_t v = 0; v < g.vertex_count(); ++v) slot[v + 1] = slot[v] + g.neighbours[v].size();
    used.assign(slot.back(), 0);
  }
  std::size_t index(std::uint32_t a, std::uint32_t b) const {
    const auto& n = g.neighbours[a];
    return slot[a] + static_cast<std::size_t>(std::lower_bound(n.begin(), n.end(), b) - n.begin());
  }
  bool is_used(std::uint32_t a, std::uint32_t b) const { return used[index(a, b)] != 0; }
  void mark(std::uint32_t a, std::uint32_t b) { used[index(a, b)] = used[index(b, a)] = 1; }
};

}  // namespace

Curves to_curves(const ClusterGraph& g, const Vec3& origin, std::span<const std::uint8_t> cut_at) {
  const std::size_t n = g.vertex_count();
  Curves out;
  constexpr std::uint32_t none = ~0u;
  std::vector<std::uint32_t> id(n, none);
  for (std::uint32_t v = 0; v < n; ++v)
    if (g.degree(v) > 0) {
      id[v] = static_cast<std::uint32_t>(out.positions.size());
      out.positions.push_back(g.position[v] + origin);
    }
  const auto is_cut = [&](std::uint32_t v) { return v < cut_at.size() && cut_at[v] != 0 && g.degree(v) == 2; };

  EdgeMarks marks(g);
  // Junctions are shared by the curves meeting there, so they do not decide the kind (a
  // border line ending on a sharp junction stays border), unless all are junctions. The
  // majority of the others does: a border line that closing bridged through a stray sharp
  // vertex or two stays border. Cut vertices count as junctions. chain[from..to], inclusive.
  const auto kind_of = [&](const std::vector<std::uint32_t>& chain, std::size_t from, std::size_t to) {
    bool all_border = true;
    std::size_t inner = 0, inner_border = 0;
    for (std::size_t i = from; i <= to; ++i) {
      const std::uint32_t v = chain[i];
      const bool border = g.kind[v] == CurveKind::border;
      all_border = all_border && border;
      if (g.degree(v) == 2 && !((i == from || i == to) && is_cut(v))) ++inner, inner_border += border;
    }
    return (inner > 0 ? 2 * inner_border > inner : all_border) ? CurveKind::border : CurveKind::sharp;
  };
  const auto emit = [&](const std::vector<std::uint32_t>& chain, std::size_t from, std::size_t to, bool closed,
                        CurveKind kind) {
    Curve c;
    c.closed = closed;
    for (std::size_t i = from; i <= to; ++i) c.vertices.push_back(id[chain[i]]);
    c.kind = kind;
    out.curves.push_back(std::move(c));
  };
  // A chain through cut vertices (cut_at: junctions the sharpness check left with two lines)
  // is cut there into pieces, and neighbouring pieces of one kind are joined again: a border
  // line that ran into a sharp one at such a junction stays two curves, each of its own kind,
  // sharing the vertex, instead of one of the majority's kind. A loop so cut is open curves.
  // Pieces of seq between the positions in bounds (increasing, first 0, last seq's last),
  // joined where their kinds agree; emitted (open) unless that leaves one piece: false then.
  std::vector<std::size_t> kept;
  std::vector<CurveKind> kinds;
  const auto emit_pieces = [&](const std::vector<std::uint32_t>& seq, const std::vector<std::size_t>& bounds) {
    kept.assign(1, bounds.front());
    kinds.assign(1, kind_of(seq, bounds[0], bounds[1]));
    for (std::size_t b = 1; b + 1 < bounds.size(); ++b) {
      const CurveKind k = kind_of(seq, bounds[b], bounds[b + 1]);
      if (k != kinds.back()) kept.push_back(bounds[b]), kinds.push_back(k);
    }
    kept.push_back(bounds.back());
    if (kinds.size() == 1) return false;
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) emit(seq, kept[k], kept[k + 1], false, kinds[k]);
    return true;
  };
  std::vector<std::uint32_t> seq;
  std::vector<std::size_t> bounds, at;
  auto finish = [&](std::vector<std::uint32_t>& chain, bool closed) {
    const std::size_t m = chain.size();
    at.clear();  // positions of the cut vertices in chain
    for (std::size_t i = 0; i < m; ++i)
      if (is_cut(chain[i]) && (closed || (i > 0 && i + 1 < m))) at.push_back(i);
    const auto whole = [&] { emit(chain, 0, m - 1, closed, kind_of(chain, 0, m - 1)); };
    if (at.empty()) return whole();
    if (!closed || g.degree(chain[0]) != 2) {  // from a junction (or an end) to one
      seq.assign(chain.begin(), chain.end());
      if (closed) seq.push_back(chain[0]);
      bounds.assign(1, 0);
      bounds.insert(bounds.end(), at.begin(), at.end());
      bounds.push_back(seq.size() - 1);
      if (!emit_pieces(seq, bounds)) whole();
      return;
    }
    // A loop without a junction: started at a cut where the kind changes (the piece ending
    // there and the one starting there differ), so that no piece runs round through its start.
    const std::size_t cuts = at.size();
    if (cuts == 1) return whole();  // one piece round the loop
    std::size_t start = cuts;
    for (std::size_t j = 0; j < cuts && start == cuts; ++j) {
      const std::size_t prev = at[(j + cuts - 1) % cuts], here = at[j], next = at[(j + 1) % cuts];
      seq.clear();  // the piece from prev round to here, then the one from here to next
      for (std::size_t i = prev;; i = (i + 1) % m) {
        seq.push_back(chain[i]);
        if (i == here && seq.size() > 1) break;
      }
      const std::size_t mid = seq.size() - 1;
      for (std::size_t i = (here + 1) % m;; i = (i + 1) % m) {
        seq.push_back(chain[i]);
        if (i == next) break;
      }
      if (kind_of(seq, 0, mid) != kind_of(seq, mid, seq.size() - 1)) start = j;
    }
    if (start == cuts) return whole();  // one kind all round
    seq.clear();
    for (std::size_t k = 0; k <= m; ++k) seq.push_back(chain[(at[start] + k) % m]);
    bounds.assign(1, 0);
    for (std::size_t j = 1; j < cuts; ++j) bounds.push_back((at[(start + j) % cuts] + m - at[start]) % m);
    bounds.push_back(m);
    if (!emit_pieces(seq, bounds)) whole();
  };

  std::vector<std::uint32_t> chain;
  // Walks from `start` through `first` along degree-2 vertices until a junction (or start).
  auto walk = [&](std::uint32_t start, std::uint32_t first) {
    chain.assign(1, start);
    std::uint32_t prev = start, cur = first;
    marks.mark(prev, cur);
    while (cur != start && g.degree(cur) == 2) {
      chain.push_back(cur);
      const std::uint32_t next = g.neighbours[cur][0] == prev ? g.neighbours[cur][1] : g.neighbours[cur][0];
      prev = cur, cur = next;
      marks.mark(prev, cur);
    }
    return cur;
  };

  for (std::uint32_t j = 0; j < n; ++j) {
    if (g.degree(j) == 2 || g.degree(j) == 0) continue;
    for (std::uint32_t w : g.neighbours[j]) {
      if (marks.is_used(j, w)) continue;
      const std::uint32_t end = walk(j, w);
      if (end == j) {
        finish(chain, true);  // back at its own junction: a loop, the junction listed once
      } else {
        chain.push_back(end);
        finish(chain, false);
      }
    }
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    if (g.degree(v) != 2 || marks.is_used(v, g.neighbours[v][0])) continue;
    walk(v, g.neighbours[v][0]);  // a loop of degree-2 vertices; v is its smallest unvisited one
    finish(chain, true);
  }
  return out;
}

}  // namespace sharplines
