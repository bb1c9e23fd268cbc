// The simulated run: robot path, sensor timing, noise, and the ScanSource
// (see dsc/sim/simulator.hpp, docs/simulator.md).
#include "dsc/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dsc/error.hpp"
#include "dsc/own_log.hpp"
#include "dsc/raster.hpp"

namespace dsc::sim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Random streams of one run (see rng.hpp).
enum Stream : std::uint64_t { kPath = 1, kSonar = 2, kLaser = 3, kOdometry = 4 };

// Rounding to the decimals the dsclog writer prints, so that the in-memory
// source and a replayed log agree exactly (see simulator.hpp).
// Adding 0.0 turns −0.0 into +0.0, so the log never prints "-0.0000".
double q(double v, double scale) noexcept { return std::round(v * scale) / scale + 0.0; }
Pose2 q_pose(const Pose2& p) noexcept { return Pose2{q(p.x, 1e4), q(p.y, 1e4), q(p.theta, 1e6)}; }

double wrap_angle(double a) noexcept { return std::remainder(a, kTwoPi); }

class SimSource final : public ScanSource {
 public:
  SimSource(const World& world, const SimOptions& options, std::uint64_t seed)
      : world_(world),
        caster_(world_),
        options_(options),
        path_(world.trajectory, seed),
        seed_(seed),
        sonar_rng_(seed, kSonar),
        laser_rng_(seed, kLaser),
        odom_rng_(seed, kOdometry),
        devices_(sim_devices(options)) {
    if (options.sonar.enabled && !(options.sonar.period > 0.0))
      throw ConfigError("sonar period must be > 0");
    if (options.laser.enabled && !(options.laser.period > 0.0))
      throw ConfigError("laser period must be > 0");
    std::uint16_t idx = 0;
    if (options.sonar.enabled) sonar_device_ = idx++;
    if (options.laser.enabled) laser_device_ = idx++;
    odom_ = path_.pose(0.0);
    last_true_ = odom_;
  }

  [[nodiscard]] const std::vector<Device>& devices() const override { return devices_; }

  bool next(Scan& out) override {
    const double ts = options_.sonar.enabled ? static_cast<double>(sonar_k_) * options_.sonar.period
                                             : std::numeric_limits<double>::infinity();
    const double tl = options_.laser.enabled ? static_cast<double>(laser_k_) * options_.laser.period
                                             : std::numeric_limits<double>::infinity();
    const double t = std::min(ts, tl);
    if (!(t <= path_.end_time())) return false;
    const bool sonar = ts <= tl;  // ties: sonar first (device order)
    const Pose2 truth = path_.pose(t);
    advance_odometry(truth);
    if (!world_.obstacles.empty()) place_obstacles(t);
    out.time = q(t, 1e6);
    out.robot_true = q_pose(truth);
    out.robot = q_pose(odom_);
    out.source_line = 0;
    if (sonar) {
      ++sonar_k_;
      out.device = sonar_device_;
      fire_sonar(truth, out.ranges);
    } else {
      ++laser_k_;
      out.device = laser_device_;
      fire_laser(truth, out.ranges);
    }
    return true;
  }

  [[nodiscard]] std::string description() const override {
    return "simulated " + world_.name + " (seed " + std::to_string(seed_) + ")";
  }

 private:
  // Odometry integrates the true motion between consecutive scans with noise
  // (simulator.hpp: SimOptions), starting at the true start pose.
  void advance_odometry(const Pose2& truth) {
    if (options_.odometry_translation == 0.0 && options_.odometry_rotation == 0.0) {
      odom_ = truth;
      last_true_ = truth;
      return;
    }
    // Motion in the frame of the previous true pose: rotate, translate, rotate.
    const double dx = truth.x - last_true_.x;
    const double dy = truth.y - last_true_.y;
    const double trans = std::hypot(dx, dy);
    const double rot1 = trans > 1e-12 ? wrap_angle(std::atan2(dy, dx) - last_true_.theta) : 0.0;
    const double rot2 = wrap_angle(truth.theta - last_true_.theta - rot1);
    const double n1 = odom_rng_.normal();
    const double n2 = odom_rng_.normal();
    const double trans_o = trans * (1.0 + options_.odometry_translation * n1);
    const double rot_o = rot1 + rot2 + options_.odometry_rotation * trans * n2;
    const double h = odom_.theta + rot1;
    odom_ = Pose2{odom_.x + trans_o * std::cos(h), odom_.y + trans_o * std::sin(h),
                  odom_.theta + rot_o};
    last_true_ = truth;
  }

  // The moving obstacles where they are at time t: the whole sonar ring
  // cycle and the whole laser scan are traced at their scan's time (as the
  // robot's pose is).
  void place_obstacles(double t) {
    discs_.clear();
    for (const Obstacle& ob : world_.obstacles) {
      if (const auto c = ob.centre(t)) discs_.push_back(Disc{*c, ob.radius, ob.material});
    }
    caster_.set_discs(discs_);
  }

  void fire_sonar(const Pose2& robot, std::vector<float>& ranges) {
    const Device& dev = devices_[sonar_device_];
    const SonarOptions& so = options_.sonar;
    ranges.resize(dev.beams.size());
    for (std::size_t i = 0; i < dev.beams.size(); ++i) {
      const SonarEcho e = trace_sonar(caster_, compose(robot, dev.beams[i]), so.physics);
      const double noise = sonar_rng_.normal();  // drawn for every ping: fixed stream layout
      double r = so.physics.max_range;
      if (e.echo) {
        const double sigma = std::max(so.noise_floor, so.noise_fraction * e.range);
        r = std::clamp(e.range + sigma * noise, so.physics.min_range, so.physics.max_range);
      }
      ranges[i] = static_cast<float>(q(r, 1e3));
    }
  }

  void fire_laser(const Pose2& robot, std::vector<float>& ranges) {
    const Device& dev = devices_[laser_device_];
    const LaserOptions& lo = options_.laser;
    ranges.resize(dev.beams.size());
    for (std::size_t i = 0; i < dev.beams.size(); ++i) {
      const LaserEcho e =
          trace_laser(caster_, compose(robot, dev.beams[i]), lo.physics, laser_rng_);
      const double noise = laser_rng_.normal();
      double r = lo.physics.max_range;
      if (e.echo) {
        r = std::clamp(e.range + lo.noise_sigma * noise, 0.0, lo.physics.max_range);
        if (lo.quantum > 0.0) r = std::round(r / lo.quantum) * lo.quantum;
      }
      ranges[i] = static_cast<float>(q(r, 1e3));
    }
  }

  World world_;
  RayCaster caster_;
  SimOptions options_;
  RobotPath path_;
  std::uint64_t seed_;
  Rng sonar_rng_, laser_rng_, odom_rng_;
  std::vector<Device> devices_;
  std::vector<Disc> discs_;
  std::uint16_t sonar_device_ = 0, laser_device_ = 0;
  std::uint64_t sonar_k_ = 0, laser_k_ = 0;
  Pose2 odom_, last_true_;
};

}  // namespace

// ---- robot path ------------------------------------------------------------

RobotPath::RobotPath(const Trajectory& tr, std::uint64_t seed) : tr_(tr) {
  if (!tr.waypoints.empty()) pieces_ = centre_line(tr);
  Rng rng(seed, kPath);
  tau_v_ = rng.uniform(4.0, 8.0);
  chi_v_ = rng.uniform(0.0, kTwoPi);
  lam1_ = rng.uniform(4.0, 8.0);
  phi1_ = rng.uniform(0.0, kTwoPi);
  lam2_ = rng.uniform(2.0, 3.0);
  phi2_ = rng.uniform(0.0, kTwoPi);
  tau1_ = rng.uniform(3.0, 6.0);
  psi1_ = rng.uniform(0.0, kTwoPi);
  tau2_ = rng.uniform(1.0, 2.0);
  psi2_ = rng.uniform(0.0, kTwoPi);
  // s(t) is strictly increasing (speed ≥ (1 − variation)·speed > 0): bisect
  // for s(T) = distance.
  double lo = 0.0;
  double hi = tr.distance / (tr.speed * (1.0 - tr.speed_variation)) + 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (distance(mid) < tr.distance ? lo : hi) = mid;
  }
  end_time_ = hi;
}

// v(t) = v0 (1 + ε sin(2π t/τ + χ))  ⇒  s(t) = v0 (t − ε τ/(2π) (cos(2π t/τ + χ) − cos χ)).
double RobotPath::distance(double t) const noexcept {
  const double eps = tr_.speed_variation;
  return tr_.speed *
         (t - eps * tau_v_ / kTwoPi * (std::cos(kTwoPi * t / tau_v_ + chi_v_) - std::cos(chi_v_)));
}

// Lateral offset y(s) = A (0.7 sin(2π s/λ1 + φ1) + 0.3 sin(2π s/λ2 + φ2)): the
// robot starts up to A off the centre line and weaves about it.
double RobotPath::lateral(double s) const noexcept {
  return tr_.lateral_wobble *
         (0.7 * std::sin(kTwoPi * s / lam1_ + phi1_) + 0.3 * std::sin(kTwoPi * s / lam2_ + phi2_));
}

double RobotPath::lateral_slope(double s) const noexcept {
  return tr_.lateral_wobble * (0.7 * kTwoPi / lam1_ * std::cos(kTwoPi * s / lam1_ + phi1_) +
                               0.3 * kTwoPi / lam2_ * std::cos(kTwoPi * s / lam2_ + phi2_));
}

// Heading = path direction + atan(dy/ds) + H (0.6 sin(2π t/τ1 + ψ1) + 0.4 sin(2π t/τ2 + ψ2)).
Pose2 RobotPath::pose(double t) const noexcept {
  const double s = distance(t);
  const double y = lateral(s);
  if (!pieces_.empty()) return pose_on_centre_line(t, s, y);
  const double c = std::cos(tr_.heading);
  const double sn = std::sin(tr_.heading);
  const double wob = tr_.heading_wobble * (0.6 * std::sin(kTwoPi * t / tau1_ + psi1_) +
                                           0.4 * std::sin(kTwoPi * t / tau2_ + psi2_));
  return Pose2{tr_.start.x + c * s - sn * y, tr_.start.y + sn * s + c * y,
               tr_.heading + std::atan(lateral_slope(s)) + wob};
}

// With waypoints: the centre-line point c(s) and tangent direction θ(s) of
// the piece holding s (a leg: c = p0 + (s − s0)·(cos θ0, sin θ0); an arc of
// curvature κ: θ = θ0 + κ (s − s0), c = p0 + ((sin θ − sin θ0)/κ,
// −(cos θ − cos θ0)/κ)); past the end the last leg goes on. The robot is at
// c + y·(−sin θ, cos θ), heading θ + atan2(y', 1 − κ y) + wobble.
Pose2 RobotPath::pose_on_centre_line(double t, double s, double y) const noexcept {
  std::size_t k = 0;
  while (k + 1 < pieces_.size() && s >= pieces_[k + 1].s0) ++k;
  const PathPiece& pc = pieces_[k];
  const double ds = s - pc.s0;
  double theta = pc.heading0;
  Point2 c{pc.p0.x + ds * std::cos(theta), pc.p0.y + ds * std::sin(theta)};
  if (pc.curvature != 0.0) {
    theta = pc.heading0 + pc.curvature * ds;
    c = Point2{pc.p0.x + (std::sin(theta) - std::sin(pc.heading0)) / pc.curvature,
               pc.p0.y - (std::cos(theta) - std::cos(pc.heading0)) / pc.curvature};
  }
  const double wob = tr_.heading_wobble * (0.6 * std::sin(kTwoPi * t / tau1_ + psi1_) +
                                           0.4 * std::sin(kTwoPi * t / tau2_ + psi2_));
  return Pose2{c.x - std::sin(theta) * y, c.y + std::cos(theta) * y,
               theta + std::atan2(lateral_slope(s), 1.0 - pc.curvature * y) + wob};
}

// ---- devices, source, truth, log -------------------------------------------

std::vector<Device> sim_devices(const SimOptions& o) {
  std::vector<Device> out;
  if (o.sonar.enabled) {
    if (o.sonar.transducers < 1) throw ConfigError("sonar needs at least one transducer");
    Device d;
    d.name = "sonar";
    d.kind = "sonar";
    d.min_range_m = o.sonar.physics.min_range;
    d.max_range_m = o.sonar.physics.max_range;
    for (int i = 0; i < o.sonar.transducers; ++i) {
      const double a = kTwoPi * i / o.sonar.transducers;
      d.beams.push_back(
          q_pose(Pose2{o.sonar.ring_radius * std::cos(a), o.sonar.ring_radius * std::sin(a), a}));
    }
    out.push_back(std::move(d));
  }
  if (o.laser.enabled) {
    if (!(o.laser.resolution > 0.0) || !(o.laser.fov >= 0.0)) {
      throw ConfigError("laser resolution must be > 0 and fov >= 0");
    }
    Device d;
    d.name = "laser";
    d.kind = "laser";
    d.min_range_m = 0.0;
    d.max_range_m = o.laser.physics.max_range;
    const int n = static_cast<int>(std::floor(o.laser.fov / o.laser.resolution + 1e-9)) + 1;
    // Quantized as the writer's `fan` line (9 decimals).
    const double first = q(o.laser.mount.theta - 0.5 * (n - 1) * o.laser.resolution, 1e9);
    const double step = q(o.laser.resolution, 1e9);
    const double mx = q(o.laser.mount.x, 1e4);
    const double my = q(o.laser.mount.y, 1e4);
    for (int i = 0; i < n; ++i) d.beams.push_back(Pose2{mx, my, first + i * step});
    out.push_back(std::move(d));
  }
  if (out.empty()) throw ConfigError("the simulator needs at least one enabled sensor");
  return out;
}

std::unique_ptr<ScanSource> make_source(const World& world, const SimOptions& options,
                                        std::uint64_t seed) {
  world.validate();
  return std::make_unique<SimSource>(world, options, seed);
}

GridGeometry default_geometry(const World& world, double size_m, double resolution) {
  return GridGeometry::centered(size_m, resolution, world.trajectory.start);
}

namespace {

// Crossing-number test (even-odd rule).
bool inside(const std::vector<Point2>& poly, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2 a = poly[i];
    const Point2 b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

LabelMap truth_map(const World& world, const GridGeometry& g) {
  LabelMap m(g);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Point2 c = g.center(CellCoord{x, y});
      for (const auto& poly : world.free_regions) {
        if (inside(poly, c)) {
          m.labels[g.index(CellCoord{x, y})] = CellLabel::free;
          break;
        }
      }
    }
  }
  // Wall cells: raster::walk_segment, the exact cell walk the laser model
  // uses (half-open cells; a cell touched only at a corner or at a segment's
  // end point is not crossed over a positive length and stays unmarked).
  for (const Wall& w : world.walls) {
    const double len = std::hypot(w.b.x - w.a.x, w.b.y - w.a.y);
    raster::walk_segment(
        g, w.a, (w.b.x - w.a.x) / len, (w.b.y - w.a.y) / len, len,
        [&](std::uint32_t cell, double, double) { m.labels[cell] = CellLabel::occupied; });
  }
  return m;
}

std::size_t write_log(const World& world, const SimOptions& options, std::uint64_t seed,
                      std::ostream& out) {
  auto src = make_source(world, options, seed);
  OwnLogWriter writer(out, src->devices(),
                      {{"generator", "dsconflict simulate"},
                       {"world", world.name},
                       {"seed", std::to_string(seed)},
                       {"pose", "odometry pose first, then true pose"}});
  Scan s;
  std::size_t n = 0;
  while (src->next(s)) {
    writer.write(s);
    ++n;
  }
  return n;
}

}  // namespace dsc::sim
