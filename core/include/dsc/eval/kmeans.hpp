// 1-D k-means of the Error scores and the degraded threshold it implies
// (paper §3.3: k = 3 clusters, "the largest of which contained error values
// ... [of] accurate occupancy grids, with the other two reflecting
// inaccurate grids"; docs/design.md §5).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace dsc::eval {

struct Cluster {
  double lo = 0.0, hi = 0.0;  // smallest and largest member
  double mean = 0.0;
  std::size_t size = 0;
};

// The k-means clustering of xs into at most k clusters that minimizes the
// within-cluster sum of squares exactly (1-D clusters are intervals of the
// sorted values; dynamic programming, Wang & Song 2011, "Ckmeans.1d.dp"):
// deterministic, no initialisation to choose. Clusters sorted by value; fewer
// than k when xs has fewer than k distinct values (equal values always share a
// cluster). Ties between equally good splits: the split with the smallest
// first boundary (then the smallest second, and so on; "equally good" means
// within a relative 1e-12 of the computed sums, so that rounding does not
// break real ties; each cluster's Σ(x − mean)² is taken by Welford's update
// over its sorted distinct values). Empty xs: no cluster; k == 0 or a NaN:
// std::invalid_argument. O(k·m²) time for m distinct values, O(k·m) memory.
//
// Method: the values are sorted and merged into m distinct values with
// counts; E[c][j], the least sum of squares of the distinct values j..m−1 in
// c clusters, is E[1][j] = ssq(j, m−1) and
// E[c][j] = min_{i ≥ j} ssq(j, i) + E[c−1][i + 1] (the first cluster is j..i;
// the smallest i of the minimum is kept), computed for j = m−1 down to 0;
// the clustering is read from j = 0 forward.
[[nodiscard]] std::vector<Cluster> kmeans_1d(std::span<const double> xs, std::size_t k = 3);

// The degraded threshold of a clustering: midway between the upper edge of
// the largest cluster (most members; ties: the lower one) and the lower edge
// of the next cluster above it, (largest.hi + next.lo)/2. A sample is degraded
// when Error >= threshold. `clusters` sorted by value, as kmeans_1d() returns
// them. nullopt when no cluster lies above the largest one (then no sample
// is degraded), or there is no cluster.
[[nodiscard]] std::optional<double> degraded_threshold(std::span<const Cluster> clusters);

}  // namespace dsc::eval
