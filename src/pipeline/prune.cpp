#include "sharplines/prune.hpp"

#include <algorithm>
#include <stdexcept>

namespace sharplines {

namespace {

constexpr std::uint32_t none = ~0u;

// Depth of every directed edge of the alive forest: depth[slot of (v, neighbours[v][k])].
// Two sweeps per tree (down then up, with the two best children kept at each vertex).
void branch_depths(const ClusterGraph& g, const std::vector<std::uint8_t>& alive,
                   const std::vector<std::size_t>& slot, std::vector<std::uint32_t>& depth) {
  const std::size_t n = g.vertex_count();
  std::vector<std::uint32_t> parent(n, none), down(n, 0), up(n, 0), order;
  std::vector<std::uint8_t> seen(n, 0);
  order.reserve(n);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (!alive[root] || seen[root]) continue;
    const std::size_t first = order.size();
    seen[root] = 1;
    stack.push_back(root);
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      order.push_back(v);
      for (std::uint32_t w : g.neighbours[v]) {
        if (!alive[w] || w == parent[v]) continue;
        if (seen[w]) throw std::invalid_argument("prune_branches: the graph is not a forest");
        seen[w] = 1;
        parent[w] = v;
        stack.push_back(w);
      }
    }
    // down[v]: longest path from v into its subtree. Children come after parents in order.
    for (std::size_t i = order.size(); i-- > first;) {
      const std::uint32_t v = order[i];
      if (parent[v] != none) down[parent[v]] = std::max(down[parent[v]], down[v] + 1);
    }
    // up[v]: depth of the branch from v through its parent (0 at the root: no such branch).
    for (std::size_t i = first; i < order.size(); ++i) {
      const std::uint32_t u = order[i];
      std::uint32_t best1 = 0, best2 = 0, best_child = none;
      for (std::uint32_t c : g.neighbours[u]) {
        if (!alive[c] || c == parent[u]) continue;
        const std::uint32_t val = down[c] + 1;
        if (val > best1) best2 = best1, best1 = val, best_child = c;
        else if (val > best2) best2 = val;
      }
      for (std::uint32_t c : g.neighbours[u]) {
        if (!alive[c] || c == parent[u]) continue;
        up[c] = 1 + std::max(up[u], c == best_child ? best2 : best1);
      }
    }
    for (std::size_t i = first; i < order.size(); ++i) {
      const std::uint32_t v = order[i];
      for (std::size_t k = 0; k < g.neighbours[v].size(); ++k) {
        const std::uint32_t w = g.neighbours[v][k];
        if (!alive[w]) continue;
        depth[slot[v] + k] = (w == parent[v]) ? up[v] : down[w] + 1;
      }
    }
  }
}

// Vertices of the branch of p through q on the alive graph, counted; `remove` kills them.
std::size_t visit_branch(const ClusterGraph& g, std::vector<std::uint8_t>& alive, std::uint32_t p,
                         std::uint32_t q, bool remove, std::vector<std::uint32_t>& stack) {
  std::vector<std::uint32_t> from;  // parent of each stacked vertex, to walk a tree without marks
  stack.assign(1, q);
  from.assign(1, p);
  std::size_t count = 0;
  while (!stack.empty()) {
    const std::uint32_t v = stack.back(), pv = from.back();
    stack.pop_back(), from.pop_back();
    ++count;
    for (std::uint32_t w : g.neighbours[v])
      if (alive[w] && w != pv) stack.push_back(w), from.push_back(v);
    if (remove) alive[v] = 0;
  }
  return count;
}

}  // namespace

LineGraph prune_branches(const LineGraph& forest, int d_max) {
  if (d_max < 1) throw std::invalid_argument("prune_branches: d_max must be at least 1");
  const LineGraph& g = forest;
  const std::size_t n = g.vertex_count();
  const auto long_depth = static_cast<std::uint32_t>(d_max);
  std::vector<std::size_t> slot(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) slot[v + 1] = slot[v] + g.neighbours[v].size();
  std::vector<std::uint32_t> depth(slot[n], 0), deg(n), stack;
  std::vector<std::uint8_t> alive(n, 1);
  for (std::size_t v = 0; v < n; ++v) deg[v] = static_cast<std::uint32_t>(g.neighbours[v].size());

  struct Branch { std::uint32_t q, depth; };
  std::vector<Branch> shorts;
  for (bool changed = true; changed;) {
    changed = false;
    branch_depths(g, alive, slot, depth);
    for (std::uint32_t p = 0; p < n; ++p) {
      if (!alive[p] || deg[p] <= 2) continue;
      shorts.clear();
      int longs = 0;
      for (std::size_t k = 0; k < g.neighbours[p].size(); ++k) {
        const std::uint32_t q = g.neighbours[p][k];
        if (!alive[q]) continue;
        if (depth[slot[p] + k] >= long_depth) ++longs;
        else shorts.push_back({q, depth[slot[p] + k]});
      }
      if (longs == 0 || shorts.empty() || (longs == 1 && shorts.size() < 2)) continue;
      std::uint32_t keep = none;
      if (longs == 1) {
        // Deepest short branch; ties to the larger branch, then the lower q (shorts is in
        // increasing q, so a strict comparison keeps the lower one).
        std::uint32_t best_depth = 0;
        for (const auto& b : shorts) best_depth = std::max(best_depth, b.depth);
        const auto tied = std::count_if(shorts.begin(), shorts.end(),
                                        [&](const Branch& b) { return b.depth == best_depth; });
        std::size_t best_size = 0;
        for (const auto& b : shorts) {
          if (b.depth != best_depth) continue;
          const std::size_t size = tied > 1 ? visit_branch(g, alive, p, b.q, false, stack) : 1;
          if (keep == none || size > best_size) keep = b.q, best_size = size;
        }
      }
      for (const auto& b : shorts) {
        if (b.q == keep) continue;
        visit_branch(g, alive, p, b.q, true, stack);
        --deg[p];
        changed = true;
      }
    }
  }
  return g.induced(alive);
}

}  // namespace sharplines
