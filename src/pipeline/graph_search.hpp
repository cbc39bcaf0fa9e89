// Breadth-first search to a bounded depth over a ClusterGraph, shared by the stages that ask
// "does a short path already link these?" (close.cpp, border_lines.cpp). Internal.
#pragma once

#include "sharplines/graph.hpp"

#include <cstdint>
#include <vector>

namespace sharplines::detail {

// Sets stamp[v] = mark for every vertex v within `depth` edges of `source` (source included),
// and appends each to *reached when given. frontier and next are scratch, kept by the caller
// to avoid allocating per search.
inline void mark_within(const ClusterGraph& g, std::uint32_t source, int depth, std::vector<std::uint32_t>& stamp,
                        std::uint32_t mark, std::vector<std::uint32_t>& frontier, std::vector<std::uint32_t>& next,
                        std::vector<std::uint32_t>* reached = nullptr) {
  frontier.assign(1, source);
  stamp[source] = mark;
  if (reached) reached->push_back(source);
  for (int k = 0; k < depth && !frontier.empty(); ++k) {
    next.clear();
    for (std::uint32_t v : frontier)
      for (std::uint32_t w : g.neighbours[v])
        if (stamp[w] != mark) {
          stamp[w] = mark, next.push_back(w);
          if (reached) reached->push_back(w);
        }
    frontier.swap(next);
  }
}

}  // namespace sharplines::detail
