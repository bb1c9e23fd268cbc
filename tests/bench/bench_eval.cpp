// Benchmarks of the evaluation metrics (core/include/dsc/eval/):
//  * BM_Delta2/<x>/<b>  Baddeley::delta2 of one conflict map B against a
//                       reference A set once (x: 0 union, 1 whole raster;
//                       b: B's pixels, 0, ~50, ~300 or ~1500). The main job
//                       makes 300 samples × 355 points = 106,500 of these;
//                       target: < 5 s in all, ≤ ~40 µs per call on one core.
//  * BM_Delta2Identical B equal to A (the early out).
//  * BM_SetReference/<x> one reference: A's transform of the whole raster.
//  * BM_DistanceTransform the exact EDT of the whole raster (A's mask).
//  * BM_Otsu, BM_Binarize  of a 276 × 276 error image with ~3000 counted cells.
//  * BM_Kmeans/<n>      kmeans_1d(k = 3) of n Error scores.
//
// Workload: a 276 × 276 raster (the paper's 28 m grid at 0.1016 m) with a
// hallway-like band of 150 × 20 = 3000 observed cells (columns 63..212, rows
// 128..147). A: the band's two wall lines (rows 128 and 147, 300 pixels).
// B: ~50 pixels scattered in the band; ~300 (the wall lines one row inwards,
// 10% of them moved one column); ~1500 (each band cell with probability 1/2).
// Everything is built once, outside the timed loops, with a fixed seed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "dsc/eval/baddeley.hpp"
#include "dsc/eval/binarize.hpp"
#include "dsc/eval/distance_transform.hpp"
#include "dsc/eval/kmeans.hpp"

namespace {

using dsc::eval::Baddeley;
using dsc::eval::BaddeleyX;

constexpr int kW = 276, kH = 276;
constexpr int kBandX0 = 63, kBandX1 = 213, kBandY0 = 128, kBandY1 = 148;

using Image = std::vector<std::uint8_t>;

std::size_t at(int x, int y) {
  return static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x);
}

struct Workload {
  Image band, a;
  std::vector<Image> b;  // 0, ~50, ~300, ~1500 pixels
  std::vector<std::size_t> b_pixels;
  std::vector<float> error;  // error image
  std::vector<double> scores;

  Workload() : band(kW * kH, 0), a(kW * kH, 0) {
    std::mt19937 rng(1);
    for (int y = kBandY0; y < kBandY1; ++y) {
      for (int x = kBandX0; x < kBandX1; ++x) band[at(x, y)] = 1;
    }
    for (int x = kBandX0; x < kBandX1; ++x) {
      a[at(x, kBandY0)] = 1;
      a[at(x, kBandY1 - 1)] = 1;
    }
    std::uniform_int_distribution<int> bx(kBandX0, kBandX1 - 1), by(kBandY0, kBandY1 - 1);
    std::uniform_int_distribution<int> pct(0, 99);
    Image none(kW * kH, 0), sparse(kW * kH, 0), walls(kW * kH, 0), half(kW * kH, 0);
    for (int i = 0; i < 50; ++i) sparse[at(bx(rng), by(rng))] = 1;
    for (int x = kBandX0; x < kBandX1; ++x) {
      for (const int y : {kBandY0 + 1, kBandY1 - 2}) {
        const int nx = pct(rng) < 10 ? std::min(x + 1, kBandX1 - 1) : x;
        walls[at(nx, y)] = 1;
      }
    }
    for (int y = kBandY0; y < kBandY1; ++y) {
      for (int x = kBandX0; x < kBandX1; ++x) half[at(x, y)] = pct(rng) < 50 ? 1 : 0;
    }
    b = {none, sparse, walls, half};
    for (const Image& img : b) {
      std::size_t n = 0;
      for (auto v : img) n += v != 0 ? 1 : 0;
      b_pixels.push_back(n);
    }
    // Error image: counted band cells, most small errors, the walls large.
    error.assign(kW * kH, 0.0F);
    std::uniform_real_distribution<float> low(0.0F, 0.2F), high(0.6F, 1.0F);
    for (std::size_t i = 0; i < error.size(); ++i) {
      if (band[i] != 0) error[i] = a[i] != 0 ? high(rng) : low(rng);
    }
    // Error scores of 300 samples: three groups as in the paper's runs.
    std::normal_distribution<double> ok(150.0, 30.0), bad(450.0, 60.0), worse(900.0, 80.0);
    for (int i = 0; i < 300; ++i)
      scores.push_back(i % 10 < 7 ? ok(rng) : i % 10 < 9 ? bad(rng) : worse(rng));
  }
};

const Workload& workload() {
  static const Workload w;
  return w;
}

BaddeleyX mode(std::int64_t x) { return x == 0 ? BaddeleyX::kUnion : BaddeleyX::kAll; }

void BM_Delta2(benchmark::State& state) {
  const Workload& w = workload();
  const auto& b = w.b[static_cast<std::size_t>(state.range(1))];
  Baddeley metric;
  metric.set_reference(w.a, kW, kH, 100.0, mode(state.range(0)));
  double sum = 0.0;
  for (auto _ : state) {
    sum += metric.delta2(b);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["b_pixels"] =
      static_cast<double>(w.b_pixels[static_cast<std::size_t>(state.range(1))]);
  state.counters["delta2"] = metric.delta2(b);
}
BENCHMARK(BM_Delta2)
    ->ArgNames({"all", "b"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMicrosecond);

void BM_Delta2Identical(benchmark::State& state) {
  const Workload& w = workload();
  Baddeley metric;
  metric.set_reference(w.a, kW, kH, 100.0, BaddeleyX::kUnion);
  for (auto _ : state) benchmark::DoNotOptimize(metric.delta2(w.a));
}
BENCHMARK(BM_Delta2Identical)->Unit(benchmark::kMicrosecond);

void BM_SetReference(benchmark::State& state) {
  const Workload& w = workload();
  Baddeley metric;
  for (auto _ : state) {
    metric.set_reference(w.a, kW, kH, 100.0, mode(state.range(0)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SetReference)->ArgName("all")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_DistanceTransform(benchmark::State& state) {
  const Workload& w = workload();
  dsc::eval::DistanceTransform dt;
  std::vector<float> out(kW * kH);
  for (auto _ : state) {
    dt.squared(w.a, kW, kH, std::span<float>(out));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);
}
BENCHMARK(BM_DistanceTransform)->Unit(benchmark::kMicrosecond);

void BM_Otsu(benchmark::State& state) {
  const Workload& w = workload();
  double level = 0.0;
  for (auto _ : state) {
    level = dsc::eval::otsu_level(w.error, w.band);
    benchmark::DoNotOptimize(level);
  }
  state.counters["level"] = level;
}
BENCHMARK(BM_Otsu)->Unit(benchmark::kMicrosecond);

void BM_Binarize(benchmark::State& state) {
  const Workload& w = workload();
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    dsc::eval::binarize(w.error, w.band, 0.5, out);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Binarize)->Unit(benchmark::kMicrosecond);

void BM_Kmeans(benchmark::State& state) {
  const Workload& w = workload();
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::span<const double> xs(w.scores.data(), n);
  for (auto _ : state) benchmark::DoNotOptimize(dsc::eval::kmeans_1d(xs, 3));
}
BENCHMARK(BM_Kmeans)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
