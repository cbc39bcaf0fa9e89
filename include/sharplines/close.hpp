// Step 6 of the method: G_closed (connect the endpoints, then prune what stays open).
#pragma once

#include "sharplines/graph.hpp"
#include "sharplines/params.hpp"

#include <cstddef>

namespace sharplines {

// What close_lines did, to measure the weakness above.
struct CloseStats {
  std::size_t joined_endpoints = 0;  // case 1 joins (endpoint to endpoint)
  std::size_t joined_lines = 0;      // case 2 joins (endpoint to a vertex of degree > 1)
  std::size_t open_endpoints = 0;    // endpoints left after joining
  std::size_t removed_vertices = 0;  // deleted by the final pruning (after any put back)
  double removed_length = 0.0;       // sum of the lengths of the deleted edges
  std::size_t kept_open_pieces = 0;  // pieces put back by keep_open_lines
};

// Joins endpoints, then prunes. Endpoints (degree 1 at that moment) are taken in id order;
// for each, N is the set of its n nearest other vertices (ties by id).
//  - Case 1, N holds another endpoint: join p to the closest endpoint q of N that no path
//    of d or fewer edges links to p (breadth-first search from p to depth d); if none
//    qualifies, p stays an endpoint.
//  - Case 2, N holds no endpoint: join p to the closest vertex of N of degree > 1 under the
//    same path condition, or leave it. There is no fall-back from case 1 to case 2.
// Afterwards vertices of degree < 2 are removed repeatedly, so every line is closed
// (unless keep_open_lines puts long open pieces back).
//
// Inputs:  pruned  G_pruned_branches (any graph works)
//          params  n >= 1, d >= 0 (resolved: automatic_close_params gives the automatic ones),
//                  the open-line option (params.hpp)
//          unit    the length min_open_length is counted in, in the graph's units (the
//                  pipeline passes the mean Delaunay edge)
// Output:  G_closed: every vertex of degree >= 2 (without keep_open_lines), renumbered in
//          increasing order; *stats filled when given
// Throws std::invalid_argument when n < 1 or d < 0.
LineGraph close_lines(const LineGraph& pruned, const CloseParams& params, double unit = 1.0,
                         CloseStats* stats = nullptr);

// Automatic n and d, derived from the pruned graph (the paper set them by hand per model).
// Rule: e = median edge length of `pruned` (the spacing of representatives along lines).
// The widest gaps to bridge come from step 5: it may cut a stub of up to d_max - 1 edges
// beyond a junction, plus the edge the spanning tree left out, so gaps reach about
// (d_max + 1) e. Let R = (d_max + 1) e and b = the median, over vertices of degree >= 1,
// of the number of other vertices within R (about 2 (d_max + 1) on a thin line, more where
// lines are wide or close together). Then n = b clamped to [2 d_max, 8 d_max], so that N
// reaches across such a gap even with the endpoint's own line filling half of N (the cap
// keeps degenerate graphs, where b explodes, cheap), and d = n + d_max: the n
// nearest vertices of the endpoint's own line are at most about n edges away, the extra
// d_max absorbs zigzag, and a join into its own line is refused. On a graph without edges:
// n = 2 d_max, d = 3 d_max. (Cube reference: n = 10 or 20 with d in 5..40 all closed it.)
// Returns `given` with n and d set by this rule where they are 0.
CloseParams automatic_close_params(const LineGraph& pruned, int d_max, CloseParams given = {});

}  // namespace sharplines
