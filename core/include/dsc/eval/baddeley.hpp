// Baddeley's Δ² metric (paper Eq. 6; Baddeley 1992) between two binary
// images of one raster, A (the binarized error image) and B (a conflict map):
//
//   Δ²(A, B) = sqrt( (1/N) Σ_{x ∈ X} ( min(d(x, A), c) − min(d(x, B), c) )² )
//
// d(x, I) is the Euclidean distance in pixels from x to the nearest set pixel
// of I (+∞ when I is empty, so min(d, c) = c), c a cut-off in pixels (the
// paper: 100), N = |X|.
//  * X = kUnion (default; the paper's wording, "the set of highlighted pixels
//    in either image"): the pixels set in A or in B.
//  * X = kAll: every pixel of the raster (Baddeley's original form).
// Both images empty: Δ² = 0 (they agree; with kUnion X is empty).
// One image empty (kUnion): every x ∈ X is a set pixel of the other image, so
// each term is (0 − c)² and Δ² = c.
// A pixel is set when its byte is != 0. Distances are exact (squared
// distances are integers, from the exact transform of distance_transform.hpp);
// the sum is taken in double in row-major pixel order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dsc/eval/distance_transform.hpp"

namespace dsc::eval {

enum class BaddeleyX { kUnion, kAll };

// Δ² of one reference image A against many images B, as the replay needs it
// (one binarized error image per sample, 355 conflict maps): the reference's
// distances are computed once by set_reference(); each delta2() computes B's
// distances only where X needs them. Allocates nothing once warmed up.
// Not thread-safe: one instance per thread.
class Baddeley {
 public:
  Baddeley() = default;

  // Sets A (width·height entries, row-major). Computes A's distance
  // transform over the whole raster (both modes: with kUnion a pixel of B may
  // lie anywhere). c > 0 and finite, width, height >= 0, a.size() ==
  // width·height (std::invalid_argument otherwise).
  void set_reference(std::span<const std::uint8_t> a, int width, int height, double c, BaddeleyX x);

  // Δ²(A, B) with the reference's raster, c and X. b has width·height entries
  // (std::invalid_argument otherwise).
  //  * B empty, or equal to A as a set: answered without a transform (kUnion:
  //    c or 0; kAll: from a sum kept by set_reference(), or 0).
  //  * kUnion: B's transform only over the bounding box of A ∪ B (every x ∈ X
  //    lies in it, and so does all of B, hence each x's nearest B pixel), and
  //    its row pass only in the rows holding a pixel of A \ B (for x ∈ B,
  //    d(x, B) = 0).
  //  * kAll: B's transform over the whole raster.
  [[nodiscard]] double delta2(std::span<const std::uint8_t> b);
  // The same when every set pixel of b has its index in [set_begin, set_end)
  // (e.g. a conflict map's IndicatorMap::nonzero): B's bounding box is then
  // searched there only. Pixels set outside the range are ignored.
  [[nodiscard]] double delta2(std::span<const std::uint8_t> b, std::size_t set_begin,
                              std::size_t set_end);

 private:
  int width_ = 0, height_ = 0;
  double c_ = 100.0;
  BaddeleyX x_ = BaddeleyX::kUnion;
  std::vector<std::uint8_t> a_;
  std::vector<float> da_;           // squared distances to A
  std::vector<float> db_;           // squared distances to B (scratch)
  std::vector<std::uint8_t> rows_;  // kUnion: rows of the box that need d(x, B)
  RasterRect a_box_;                // bounding box of A's set pixels (empty if none)
  double all_b_empty_sum_ = 0.0;    // kAll: Σ_x (min(d(x, A), c) − c)²
  DistanceTransform dt_;
};

// One-off form: Δ²(A, B) of two images of one raster.
[[nodiscard]] double baddeley_delta2(std::span<const std::uint8_t> a,
                                     std::span<const std::uint8_t> b, int width, int height,
                                     double c = 100.0, BaddeleyX x = BaddeleyX::kUnion);

}  // namespace dsc::eval
