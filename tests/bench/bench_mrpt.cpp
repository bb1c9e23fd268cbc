// Same-run comparison with MRPT's occupancy grid mapper (issue 13) on a real
// log: the 1,988 scans of MIT CSAIL with raw odometry (mit-csail.clf, read by
// dsc::CarmenReader), inserted
//  * into mrpt::maps::COccupancyGridMap2D (8-bit log-odds cells,
//    insertObservation of a CObservation2DRangeScan), and
//  * into our fusion grid through laser_beam (both DS states, CellUpdate
//    records: what a run does), first with no indicator, then with all 11
//    indicators observing every scan (the runner's per-scan observe): given
//    only the eventful records, as the replay gives them when every
//    indicator says Observed::kEventfulUpdates (BM_Dsc/1), and given every
//    record (BM_Dsc/3, the path before the indicators could say so),
// with the same geometry in both: 0.1016 m cells, an 80 m square grid centred
// on the first pose, ranges used up to 8 m, a range ≥ 32 m (the FLASER
// sentinel) is invalid and clears free space up to 8 m (MRPT's
// considerInvalidRangesAsFreeSpace; laser_beam `no_echo: free`).
//
// Each benchmark iteration inserts the whole log into a fresh grid (the
// grid's construction is not timed); the counter `scans_per_s` is the
// throughput. After the benchmarks the program prints the ratios to MRPT and
// how far the two maps agree on which cells are occupied and free (our
// BetP(O) = mO + mΘ/2 against MRPT's p(occupied) = 1 − getCell(), both
// against 0.5; cells
// neither mapper updated are left out).
//
// The log: $DSC_CSAIL_LOG, else <shared data>/mit-csail/mit-csail.clf; the
// program says so and exits 0 when it is missing. Plugins come from the
// default search path (the build tree's plugins).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dsc/beam_neighbours.hpp>
#include <dsc/carmen.hpp>
#include <dsc/fusion_grid.hpp>
#include <dsc/indicator.hpp>
#include <dsc/params.hpp>
#include <dsc/registry.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "csail_log.hpp"

namespace {

using csail::fnv1a;
using csail::kFnvBasis;
using csail::kGridSize;
using csail::kNoEcho;
using csail::kResolution;
using csail::kUsedRange;
using csail::laser_model;
using csail::Log;
using csail::log_path;
using csail::plugin;
using csail::the_log;

// ---------------------------------------------------------------- MRPT ----

std::unique_ptr<mrpt::maps::COccupancyGridMap2D> mrpt_grid(const dsc::GridGeometry& g) {
  const double x0 = g.origin().x;
  const double y0 = g.origin().y;
  auto grid = std::make_unique<mrpt::maps::COccupancyGridMap2D>(
      static_cast<float>(x0), static_cast<float>(x0 + g.width() * g.resolution()),
      static_cast<float>(y0), static_cast<float>(y0 + g.height() * g.resolution()),
      static_cast<float>(g.resolution()));
  grid->insertionOptions.maxDistanceInsertion = static_cast<float>(kUsedRange);
  grid->insertionOptions.considerInvalidRangesAsFreeSpace = true;
  return grid;
}

// The log's scans as MRPT observations (built once: the comparison times
// insertion, not conversion). A CARMEN front laser's beams share one mount
// point and are evenly spaced, counter-clockwise.
struct MrptScans {
  std::vector<mrpt::obs::CObservation2DRangeScan> obs;
  std::vector<mrpt::poses::CPose3D> robot;
};

const MrptScans& mrpt_scans() {
  static const MrptScans m = [] {
    const Log& l = the_log();
    MrptScans out;
    const auto& beams = l.device.beams;
    const double first = beams.front().theta;
    const double last = beams.back().theta;
    for (const dsc::Scan& s : l.scans) {
      mrpt::obs::CObservation2DRangeScan o;
      o.aperture = static_cast<float>(last - first);
      o.rightToLeft = true;
      o.maxRange = static_cast<float>(kNoEcho);
      o.sensorPose = mrpt::poses::CPose3D(beams.front().x, beams.front().y, 0.0,
                                          0.5 * (first + last), 0.0, 0.0);
      o.resizeScan(s.ranges.size());
      for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        const float r = s.ranges[i];
        const bool valid = std::isfinite(r) && r >= l.device.min_range_m && r < kNoEcho;
        o.setScanRange(i, valid ? r : static_cast<float>(kNoEcho));
        o.setScanRangeValidity(i, valid);
      }
      out.obs.push_back(std::move(o));
      out.robot.emplace_back(s.robot.x, s.robot.y, 0.0, s.robot.theta, 0.0, 0.0);
    }
    return out;
  }();
  return m;
}

std::map<std::string, double>& rates() {
  static std::map<std::string, double> r;
  return r;
}

void BM_Mrpt(benchmark::State& state) {
  const MrptScans& m = mrpt_scans();
  for (auto _ : state) {
    state.PauseTiming();
    auto grid = mrpt_grid(the_log().geometry);
    state.ResumeTiming();
    for (std::size_t i = 0; i < m.obs.size(); ++i) grid->insertObservation(m.obs[i], m.robot[i]);
    benchmark::DoNotOptimize(grid.get());
    state.PauseTiming();
    grid.reset();
    state.ResumeTiming();
  }
  state.counters["scans_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * m.obs.size()), benchmark::Counter::kIsRate);
}

// ----------------------------------------------------------- dsconflict ----

const std::vector<std::string>& indicator_names() {
  static const std::vector<std::string> names = {
      "total",   "angular_resolution", "range_resolution", "update_rate",        "maximum_increase",
      "average", "average_sequence",   "frequency",        "increase_frequency", "gambino",
      "area"};
  return names;
}

// The 11 indicators, reset for a run on `g` whose update counts are `counts`
// (the fusion grid's).
std::vector<std::unique_ptr<dsc::Indicator>> indicators(const dsc::GridGeometry& g,
                                                        const dsc::SensorTraits& traits,
                                                        std::span<const std::uint32_t> counts) {
  dsc::IndicatorContext ctx;
  ctx.geometry = g;
  ctx.sensors.push_back(traits);
  ctx.update_counts = counts;
  std::vector<std::unique_ptr<dsc::Indicator>> out;
  for (const std::string& name : indicator_names()) {
    const dsc::LoadedPlugin& p = plugin(dsc::PluginKind::kIndicator, name);
    out.push_back(p.create_indicator(dsc::default_fixed_params(p.info->schema)));
    out.back()->reset(ctx);
  }
  return out;
}

// The replay's per-scan work (core/src/experiment/replay.cpp, integrate_scan):
// neighbouring returns, rasterize, combine with records; then observe. As in
// the replay, with indicators that all say Observed::kEventfulUpdates the
// grid writes only the eventful records (eventful_only; clear it to give
// them every record).
struct OurMapper {
  const Log& log;
  std::unique_ptr<dsc::SensorModel> model;
  dsc::FusionGrid grid;
  std::vector<dsc::CellEvidence> evidence;
  std::vector<dsc::CellUpdate> buffer;       // one scan's records, sized once
  std::span<const dsc::CellUpdate> updates;  // the last scan's records
  dsc::BeamEnds ends;
  std::vector<std::unique_ptr<dsc::Indicator>> observers;
  bool records = true;         // false: the replay without indicator or attribution
  bool eventful_only = false;  // records of the eventful updates only
  bool count_conflicting = false;
  std::uint64_t conflicting = 0;          // updates with Con > 0 (when counted)
  std::uint64_t record_hash = kFnvBasis;  // FNV-1a of every record's bytes (when counted)
  // FNV-1a of the bytes of the records flagged CellUpdate::kEventful, and their
  // number (when counted): with eventful_only, the same as record_hash.
  std::uint64_t eventful_hash = kFnvBasis;
  std::uint64_t eventful = 0;
  // Per indicator: the time spent in its observe() (when timed).
  bool time_observers = false;
  std::vector<double> observe_seconds;

  OurMapper(const Log& l, bool with_indicators) : OurMapper(l, with_indicators, l.geometry) {}
  OurMapper(const Log& l, bool with_indicators, const dsc::GridGeometry& g)
      : log(l), model(laser_model(g)), grid(g) {
    evidence.resize(model->max_cells_per_reading());
    buffer.resize(l.device.beams.size() * model->max_cells_per_reading());
    if (with_indicators) {
      observers = indicators(g, model->traits(), grid.update_counts());
      eventful_only = std::ranges::all_of(observers, [](const auto& ind) {
        return ind->observed() == dsc::Observed::kEventfulUpdates;
      });
      observe_seconds.assign(observers.size(), 0.0);
    }
  }

  void insert(const dsc::Scan& scan, std::uint32_t& reading_index) {
    std::size_t made = 0;
    ends.compute(scan.robot, log.device, scan.ranges);
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      const double range = scan.ranges[b];
      if (!std::isfinite(range) || range < log.device.min_range_m) continue;
      dsc::Reading r;
      r.pose = ends.pose(b);  // dsc::compose(scan.robot, log.device.beams[b])
      r.direction = ends.direction(b);
      r.no_echo = range >= kNoEcho;
      r.range = r.no_echo ? kNoEcho : range;
      r.index = reading_index++;
      ends.fill(b, r);
      const std::size_t n = model->rasterize(r, std::span<dsc::CellEvidence>(evidence));
      const auto cells = std::span<const dsc::CellEvidence>(evidence).first(n);
      const auto slots = std::span<dsc::CellUpdate>(buffer).subspan(made);
      if (!records) {
        grid.apply(cells);
      } else if (eventful_only) {
        made += grid.apply_eventful_into(0, r.index, cells, slots);
      } else {
        made += grid.apply_into(0, r.index, cells, slots);
      }
    }
    updates = std::span<const dsc::CellUpdate>(buffer).first(made);
    if (time_observers) {
      observe_timed();
    } else {
      for (auto& ind : observers) ind->observe(updates);
    }
    if (count_conflicting) count_records();
  }

  void observe_timed() {
    for (std::size_t i = 0; i < observers.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      observers[i]->observe(updates);
      observe_seconds[i] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }

  void count_records() {
    for (const dsc::CellUpdate& u : updates) {
      conflicting += u.con > 0.0 ? 1 : 0;
      if ((u.flags & dsc::CellUpdate::kEventful) != 0) {
        ++eventful;
        eventful_hash = fnv1a(eventful_hash, &u, sizeof u);
      }
    }
    record_hash = fnv1a(record_hash, updates.data(), updates.size() * sizeof(dsc::CellUpdate));
  }

  std::size_t insert_all(std::size_t max_scans = static_cast<std::size_t>(-1)) {
    std::uint32_t reading_index = 0;
    const std::size_t n = std::min(max_scans, log.scans.size());
    for (std::size_t i = 0; i < n; ++i) insert(log.scans[i], reading_index);
    return n;
  }
};

void BM_Dsc(benchmark::State& state) {
  const Log& l = the_log();
  // 0: records, no indicator; 1: all 11 indicators on the eventful records
  // (the replay's path); 2: no indicator and no records (what the replay does
  // when nothing reads them); 3: all 11 indicators on every record.
  const bool with_indicators = state.range(0) == 1 || state.range(0) == 3;
  std::int64_t updates = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto mapper = std::make_unique<OurMapper>(l, with_indicators);
    mapper->records = state.range(0) != 2;
    if (state.range(0) == 3) mapper->eventful_only = false;
    state.ResumeTiming();
    mapper->insert_all();
    updates += static_cast<std::int64_t>(mapper->grid.total_updates());
    state.PauseTiming();
    mapper.reset();
    state.ResumeTiming();
  }
  state.counters["scans_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * l.scans.size()), benchmark::Counter::kIsRate);
  state.counters["cells_per_scan"] =
      static_cast<double>(updates) / static_cast<double>(state.iterations() * l.scans.size());
}

// Cost growth (issue 13, Deliver 4), 1: the replay with all 11 indicators
// over the first N scans of the log (N = a quarter, half, all): time per
// scan should not grow with N.
void BM_DscScans(benchmark::State& state) {
  const Log& l = the_log();
  const auto n = std::min(static_cast<std::size_t>(state.range(0)), l.scans.size());
  for (auto _ : state) {
    state.PauseTiming();
    auto mapper = std::make_unique<OurMapper>(l, true);
    state.ResumeTiming();
    mapper->insert_all(n);
    state.PauseTiming();
    mapper.reset();
    state.ResumeTiming();
  }
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}

// Cost growth, 2: evaluating every indicator at P parameter points (the first
// P values of its first swept parameter, any other swept parameter at its
// first value) after the whole log, on square grids of S m centred on the
// first pose. Counters: observed cells, grid cells, (point × grid cell)
// evaluations per second. evaluate() runs over the whole grid, so its cost follows grid cells
// × points, not observed cells.
struct Evaluated {
  std::unique_ptr<OurMapper> mapper;
  std::vector<std::vector<std::vector<double>>> points;  // indicator → point → values
  std::size_t observed = 0;
};

const Evaluated& evaluated(int size_m) {
  static std::map<int, Evaluated> cache;
  auto it = cache.find(size_m);
  if (it != cache.end()) return it->second;
  const Log& l = the_log();
  const dsc::Pose2 first = l.scans.front().robot;
  const auto g = dsc::GridGeometry::centered(size_m, kResolution, {first.x, first.y});
  Evaluated e;
  e.mapper = std::make_unique<OurMapper>(l, true, g);
  e.mapper->insert_all();
  for (const std::uint32_t c : e.mapper->grid.update_counts()) e.observed += c > 0 ? 1 : 0;
  for (const std::string& name : indicator_names()) {
    const dsc::LoadedPlugin& p = plugin(dsc::PluginKind::kIndicator, name);
    std::vector<std::vector<double>> sweeps;
    for (const auto& spec : p.info->schema.params) {
      if (spec.swept) sweeps.push_back(dsc::default_sweep(spec));
    }
    std::vector<std::vector<double>> pts;
    for (std::size_t k = 0; k < 16; ++k) {
      std::vector<double> v;
      for (std::size_t j = 0; j < sweeps.size(); ++j) {
        v.push_back(j == 0 ? sweeps[0][k % sweeps[0].size()] : sweeps[j].front());
      }
      pts.push_back(std::move(v));
    }
    e.points.push_back(std::move(pts));
  }
  return cache.emplace(size_m, std::move(e)).first->second;
}

void BM_Evaluate(benchmark::State& state) {
  const int size_m = static_cast<int>(state.range(0));
  const auto points = static_cast<std::size_t>(state.range(1));
  const Evaluated& e = evaluated(size_m);
  dsc::IndicatorMap map;
  map.resize(e.mapper->grid.geometry().cell_count());
  for (auto _ : state) {
    for (std::size_t i = 0; i < e.mapper->observers.size(); ++i) {
      for (std::size_t k = 0; k < points; ++k) {
        e.mapper->observers[i]->evaluate(dsc::ParamPoint{e.points[i][k]}, map);
        benchmark::DoNotOptimize(map.suspect.data());
      }
    }
  }
  const auto cells = static_cast<double>(e.mapper->grid.geometry().cell_count());
  const double evals =
      static_cast<double>(state.iterations() * points * e.mapper->observers.size());
  state.counters["observed_cells"] = static_cast<double>(e.observed);
  state.counters["grid_cells"] = cells;
  // (point × grid cell) evaluations per second; 1e9 / this = ns each.
  state.counters["point_cells_per_s"] =
      benchmark::Counter(evals * cells, benchmark::Counter::kIsRate);
}

// Captures each benchmark's scans/s for the ratios.
class RateReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // Keyed by the name without "/min_time:…"; the best of the repetitions.
    for (const Run& r : runs) {
      const auto it = r.counters.find("scans_per_s");
      if (it != r.counters.end() && r.run_type == Run::RT_Iteration) {
        std::string name = r.benchmark_name();
        name = name.substr(0, name.find("/min_time:"));
        double& best = rates()[name];
        best = std::max(best, it->second.value);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

// The bits of two grids' states and update counts are the same.
bool same_grid(const dsc::FusionGrid& a, const dsc::FusionGrid& b) {
  return std::equal(a.cells().begin(), a.cells().end(), b.cells().begin(),
                    [](const dsc::CellState& x, const dsc::CellState& y) {
                      // Bit-identity, so the object representation is compared.
                      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
                      return std::memcmp(&x, &y, sizeof x) == 0;
                    }) &&
         std::ranges::equal(a.update_counts(), b.update_counts());
}

// The eventful-only path against `ours` (every record, counted): its records
// must be the eventful subset of ours bit for bit, its grid ours.
void print_eventful_records(const OurMapper& ours) {
  OurMapper compact(ours.log, false);
  compact.eventful_only = true;
  compact.count_conflicting = true;
  compact.insert_all();
  std::printf(
      "  eventful records: %llu of %llu (%.1f %%), FNV-1a %016llx; written alone: %016llx, %s; "
      "final grid %s\n",
      static_cast<unsigned long long>(ours.eventful),
      static_cast<unsigned long long>(ours.grid.total_updates()),
      100.0 * static_cast<double>(ours.eventful) / static_cast<double>(ours.grid.total_updates()),
      static_cast<unsigned long long>(ours.eventful_hash),
      static_cast<unsigned long long>(compact.record_hash),
      compact.record_hash == ours.eventful_hash && compact.eventful == ours.eventful
          ? "the same records"
          : "DIFFERENT records",
      same_grid(compact.grid, ours.grid) ? "bit-identical" : "DIFFERENT");
}

// The time each indicator's observe() takes over the whole log on the
// eventful records (one run, steady_clock around every call).
void print_observe_times() {
  OurMapper timed(the_log(), true);
  timed.time_observers = true;
  timed.insert_all();
  std::printf("\nobserve() over the whole log, %s records, ms per indicator\n",
              timed.eventful_only ? "eventful" : "all");
  double sum = 0.0;
  for (std::size_t i = 0; i < timed.observers.size(); ++i) {
    std::printf("  %-20s %8.1f\n", indicator_names()[i].c_str(), 1e3 * timed.observe_seconds[i]);
    sum += timed.observe_seconds[i];
  }
  std::printf("  %-20s %8.1f\n", "all 11", 1e3 * sum);
}

// Which cells the two mappers call occupied / free after the whole log.
void print_agreement() {
  const Log& l = the_log();
  auto theirs = mrpt_grid(l.geometry);
  const MrptScans& m = mrpt_scans();
  for (std::size_t i = 0; i < m.obs.size(); ++i) theirs->insertObservation(m.obs[i], m.robot[i]);
  OurMapper ours(l, false);
  ours.count_conflicting = true;
  ours.insert_all();
  const dsc::GridGeometry& g = l.geometry;
  long both_occ = 0, both_free = 0, we_occ_they_free = 0, we_free_they_occ = 0;
  long only_ours = 0, only_theirs = 0;
  const float eps = 1e-3F;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const std::uint32_t i = g.index({x, y});
      const bool we_known = ours.grid.update_counts()[i] > 0;
      const dsc::Mass s = ours.grid.cell(i).shafer();
      const double betp = s.o + 0.5 * s.theta;
      const dsc::Point2 c = g.center({x, y});
      // getCell() is MRPT's probability that the cell is free (isStaticCell:
      // getCell ≤ threshold is an obstacle).
      const float p = 1.0F - theirs->getCell(theirs->x2idx(c.x), theirs->y2idx(c.y));
      const bool they_known = std::fabs(p - 0.5F) > eps;
      if (!we_known && !they_known) continue;
      if (we_known != they_known) {
        (we_known ? only_ours : only_theirs)++;
        continue;
      }
      const bool we_o = betp > 0.5;
      const bool they_o = p > 0.5F;
      if (we_o && they_o)
        ++both_occ;
      else if (!we_o && !they_o)
        ++both_free;
      else if (we_o)
        ++we_occ_they_free;
      else
        ++we_free_they_occ;
    }
  }
  std::uint64_t grid_hash = kFnvBasis;
  for (const dsc::CellState& c : ours.grid.cells()) {
    grid_hash = fnv1a(grid_hash, &c, sizeof c);
  }
  const auto counts = ours.grid.update_counts();
  grid_hash = fnv1a(grid_hash, counts.data(), counts.size_bytes());
  std::printf("\nFingerprints (FNV-1a): final grid %016llx, records %016llx\n",
              static_cast<unsigned long long>(grid_hash),
              static_cast<unsigned long long>(ours.record_hash));
  print_eventful_records(ours);
  OurMapper quiet(l, false);  // without records: the same grid
  quiet.records = false;
  quiet.insert_all();
  std::printf("  final grid without records: %s\n",
              same_grid(quiet.grid, ours.grid) ? "bit-identical" : "DIFFERENT");
  const long both = both_occ + both_free + we_occ_they_free + we_free_they_occ;
  std::printf(
      "\nAgreement after the whole log (cells known to both: %ld)\n"
      "  same label: %.2f %% (occupied in both %ld, free in both %ld)\n"
      "  occupied here, free in MRPT: %ld; free here, occupied in MRPT: %ld\n"
      "  known to one mapper only: ours %ld, MRPT %ld\n"
      "  our updates with Con > 0: %.1f %% of %llu\n",
      both, 100.0 * static_cast<double>(both_occ + both_free) / static_cast<double>(both), both_occ,
      both_free, we_occ_they_free, we_free_they_occ, only_ours, only_theirs,
      100.0 * static_cast<double>(ours.conflicting) /
          static_cast<double>(ours.grid.total_updates()),
      static_cast<unsigned long long>(ours.grid.total_updates()));
}

// Bytes per grid cell: the heap each part allocates for this grid (mallinfo2
// before and after), divided by the number of cells.
void print_memory() {
  const Log& l = the_log();
  const double cells = static_cast<double>(l.geometry.cell_count());
  const auto heap = [] { return static_cast<double>(mallinfo2().uordblks + mallinfo2().hblkhd); };
  double before = heap();
  auto grid = std::make_unique<dsc::FusionGrid>(l.geometry);
  std::printf("\nBytes per cell (%.0f cells)\n  fusion grid (both states + update count): %.1f\n",
              cells, (heap() - before) / cells);
  auto model = laser_model(l.geometry);
  dsc::IndicatorContext ctx;
  ctx.geometry = l.geometry;
  ctx.sensors.push_back(model->traits());
  ctx.update_counts = grid->update_counts();
  for (const std::string& name : indicator_names()) {
    const dsc::LoadedPlugin& p = plugin(dsc::PluginKind::kIndicator, name);
    before = heap();
    auto ind = p.create_indicator(dsc::default_fixed_params(p.info->schema));
    ind->reset(ctx);
    std::printf("  %-20s %.1f\n", name.c_str(), (heap() - before) / cells);
  }
}

}  // namespace

BENCHMARK(BM_Mrpt)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Dsc)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DscScans)->Arg(497)->Arg(994)->Arg(1988)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Evaluate)->ArgsProduct({{20, 40, 80}, {1, 4, 16}})->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (!std::filesystem::exists(log_path())) {
    std::printf("bench_mrpt: skipped, no log at %s (set DSC_CSAIL_LOG)\n", log_path().c_str());
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("log: %s, %zu scans, grid %d x %d cells of %.4f m\n", log_path().c_str(),
              the_log().scans.size(), the_log().geometry.width(), the_log().geometry.height(),
              kResolution);
  RateReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& r = rates();
  const auto get = [&](const char* k) {
    const auto it = r.find(k);
    return it == r.end() ? 0.0 : it->second;
  };
  const double mrpt = get("BM_Mrpt");
  if (mrpt > 0.0) {
    std::printf("\nScans per second, ratio to MRPT\n");
    std::printf("  MRPT insertObservation          %9.0f  1\n", mrpt);
    std::printf("  laser_beam, no indicator        %9.0f  %.3f\n", get("BM_Dsc/0"),
                get("BM_Dsc/0") / mrpt);
    std::printf("  laser_beam, all 11 indicators   %9.0f  %.3f\n", get("BM_Dsc/1"),
                get("BM_Dsc/1") / mrpt);
    std::printf("  the same, every record observed %9.0f  %.3f\n", get("BM_Dsc/3"),
                get("BM_Dsc/3") / mrpt);
    std::printf("  laser_beam, no indicator, no records %4.0f  %.3f\n", get("BM_Dsc/2"),
                get("BM_Dsc/2") / mrpt);
  }
  print_agreement();
  print_observe_times();
  print_memory();
  benchmark::Shutdown();
  return 0;
}
