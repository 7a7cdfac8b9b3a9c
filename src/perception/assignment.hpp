#pragma once
// Internal: the optimal assignment of rows to columns of a cost matrix (Hungarian
// method, Kuhn-Munkres with potentials), for naming found objects after expected ones.

#include <cstddef>
#include <vector>

namespace mog::perception::detail {

/// cost[r][c], rows <= columns: the column of each row minimising the total cost.
/// Deterministic (ties go to the lower column index).
std::vector<std::size_t> assign_rows(const std::vector<std::vector<double>>& cost);

}  // namespace mog::perception::detail
