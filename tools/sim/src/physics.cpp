// Sonar and laser ray physics (see dsc/sim/physics.hpp, docs/simulator.md).
#include "dsc/sim/physics.hpp"

#include <algorithm>
#include <cmath>

namespace dsc::sim {

namespace {
constexpr double kEps = 1e-9;

double cross(Point2 a, Point2 b) noexcept { return a.x * b.y - a.y * b.x; }
}  // namespace

RayCaster::RayCaster(const World& world) : world_(&world) {
  walls_.reserve(world.walls.size());
  for (const Wall& w : world.walls) {
    const Point2 e{w.b.x - w.a.x, w.b.y - w.a.y};
    const double len = std::hypot(e.x, e.y);
    walls_.push_back(Seg{w.a, e, Point2{-e.y / len, e.x / len}});
  }
}

std::optional<RayHit> RayCaster::cast(Point2 o, Point2 d, double max_distance,
                                      std::uint32_t skip) const noexcept {
  // o + t·d = a + u·e  ⇒  t = ((a − o) × e) / (d × e),  u = ((a − o) × d) / (d × e).
  double best = max_distance;
  std::uint32_t best_wall = kNoWall;
  for (std::uint32_t i = 0; i < walls_.size(); ++i) {
    if (i == skip) continue;
    const Seg& s = walls_[i];
    const double den = cross(d, s.e);
    if (std::abs(den) < 1e-15) continue;  // parallel: a grazing ray never returns
    const Point2 ao{s.a.x - o.x, s.a.y - o.y};
    const double t = cross(ao, s.e) / den;
    if (t <= kEps || t > best) continue;
    const double u = cross(ao, d) / den;
    if (u < 0.0 || u > 1.0) continue;
    best = t;
    best_wall = i;
  }
  // Discs: |o + t·d − c|² = R² ⇔ t² + 2 b t + q = 0, b = (o − c)·d,
  // q = |o − c|² − R²; the ray enters at t = −b − √(b² − q) (outside: q > 0).
  std::uint32_t best_disc = kNoWall;
  for (std::uint32_t k = 0; k < discs_.size(); ++k) {
    const auto id = static_cast<std::uint32_t>(walls_.size()) + k;
    if (id == skip) continue;
    const Disc& c = discs_[k];
    const Point2 f{o.x - c.centre.x, o.y - c.centre.y};
    const double q = f.x * f.x + f.y * f.y - c.radius * c.radius;
    if (q <= 0.0) continue;  // the origin is inside (or on) the disc
    const double b = f.x * d.x + f.y * d.y;
    const double disc = b * b - q;
    if (b >= 0.0 || disc < 0.0) continue;  // moving away, or passing by
    const double t = -b - std::sqrt(disc);
    if (t <= kEps || t > best) continue;
    best = t;
    best_disc = k;
  }
  const Point2 p{o.x + best * d.x, o.y + best * d.y};
  if (best_disc != kNoWall) {
    const Disc& c = discs_[best_disc];
    const Point2 n{(p.x - c.centre.x) / c.radius, (p.y - c.centre.y) / c.radius};
    return RayHit{best,
                  static_cast<std::uint32_t>(walls_.size()) + best_disc,
                  std::abs(d.x * n.x + d.y * n.y),
                  p,
                  n,
                  c.material};
  }
  if (best_wall == kNoWall) return std::nullopt;
  const Point2 n = walls_[best_wall].n;
  return RayHit{best, best_wall, std::abs(d.x * n.x + d.y * n.y),
                p,    n,         world_->walls[best_wall].material};
}

SonarEcho trace_sonar(const RayCaster& caster, const Pose2& transducer,
                      const SonarParams& p) noexcept {
  const auto& materials = caster.world().materials;
  SonarEcho best{false, p.max_range, 0};
  const int n = std::max(p.rays, 1);
  for (int k = 0; k < n; ++k) {
    const double off = n == 1 ? 0.0 : -p.beam_half_angle + 2.0 * p.beam_half_angle * k / (n - 1);
    const double a = transducer.theta + off;
    Point2 o{transducer.x, transducer.y};
    Point2 d{std::cos(a), std::sin(a)};
    double path = 0.0;
    std::uint32_t skip = RayCaster::kNoWall;
    for (int bounce = 0; bounce <= p.max_bounces; ++bounce) {
      const double limit = std::min(p.max_range, best.echo ? best.range : p.max_range) - path;
      if (limit <= 0.0) break;
      const auto hit = caster.cast(o, d, limit, skip);
      if (!hit) break;
      path += hit->distance;
      const Material& m = materials[hit->material];
      // ψ ≤ ψc  ⇔  cos ψ ≥ cos ψc.
      if (hit->cos_incidence >= std::cos(m.sonar.critical_angle)) {
        if (path >= p.min_range && (!best.echo || path < best.range)) {
          best = SonarEcho{true, path, bounce};
        }
        break;
      }
      // Specular reflection: d' = d − 2 (d·n) n.
      const Point2 nrm = hit->normal;
      const double dn = d.x * nrm.x + d.y * nrm.y;
      d = Point2{d.x - 2.0 * dn * nrm.x, d.y - 2.0 * dn * nrm.y};
      o = hit->point;
      skip = hit->wall;
    }
  }
  return best;
}

LaserEcho trace_laser(const RayCaster& caster, const Pose2& beam, const LaserParams& p,
                      Rng& rng) noexcept {
  const auto& materials = caster.world().materials;
  Point2 o{beam.x, beam.y};
  const Point2 d{std::cos(beam.theta), std::sin(beam.theta)};
  double path = 0.0;
  std::uint32_t skip = RayCaster::kNoWall;
  for (int pass = 0; pass <= p.max_glass_passes; ++pass) {
    const auto hit = caster.cast(o, d, p.max_range - path, skip);
    if (!hit) break;
    path += hit->distance;
    const LaserSurface& s = materials[hit->material].laser;
    if (!s.glass || hit->cos_incidence >= std::cos(s.return_cone) ||
        rng.uniform() >= s.pass_probability) {
      return LaserEcho{true, path, pass};
    }
    o = hit->point;
    skip = hit->wall;
  }
  return LaserEcho{false, p.max_range, 0};
}

}  // namespace dsc::sim
