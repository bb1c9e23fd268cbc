// Ray physics of the simulated sonar and laser (docs/simulator.md). These are
// the noise-free primitives the simulator uses per beam; tests call them with
// hand-built worlds.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "dsc/grid.hpp"
#include "dsc/sim/rng.hpp"
#include "dsc/sim/world.hpp"

namespace dsc::sim {

// Sonar transducer (Polaroid 6500 ranging module + 600-series transducer, as
// on the Nomad 200's ring; sources in docs/simulator.md).
struct SonarParams {
  double beam_half_angle = 12.5 * 3.14159265358979323846 / 180.0;  // radians (25° beam)
  int rays = 25;            // rays traced across the beam, evenly spaced, edges included
  double min_range = 0.15;  // metres: echoes sooner than this are blanked
  double max_range = 6.5;   // metres: later echoes are lost; "no echo" reads max_range
  int max_bounces = 2;      // specular bounces followed before a ray is given up
};

struct LaserParams {
  double max_range = 80.0;   // metres (SICK LMS200 "cm mode"; 8 for "mm mode")
  int max_glass_passes = 4;  // glass panes a beam may cross
};

// The first surface a ray hits, if any within max_distance.
struct RayHit {
  double distance = 0.0;       // metres along the ray
  std::uint32_t wall = 0;      // surface index: walls first, then the discs (RayCaster::set_discs)
  double cos_incidence = 1.0;  // |cos ψ|, ψ between the ray and the surface normal
  Point2 point;
  Point2 normal;               // unit normal of the surface at `point`
  std::uint32_t material = 0;  // index into World::materials
};

// A moving obstacle at one instant (Obstacle::centre): a disc.
struct Disc {
  Point2 centre;
  double radius = 0.0;
  std::uint32_t material = 0;
};

// Precomputed wall geometry for fast ray casting.
class RayCaster {
 public:
  explicit RayCaster(const World& world);
  // Nearest hit of the ray origin + t·(dx, dy), (dx, dy) a unit vector,
  // 1e-9 < t ≤ max_distance, ignoring surface `skip` (the one just left):
  // the walls, and the outside of each disc (a ray starting inside a disc
  // does not see it).
  [[nodiscard]] std::optional<RayHit> cast(Point2 origin, Point2 dir, double max_distance,
                                           std::uint32_t skip = kNoWall) const noexcept;
  // Unit normal of wall w.
  [[nodiscard]] Point2 normal(std::uint32_t w) const noexcept { return walls_[w].n; }
  // The moving obstacles at the instant of the next readings (replaces the
  // previous set; allocates only when the set grows). Their surface indices
  // follow the walls': walls().size() + k for discs[k].
  void set_discs(const std::vector<Disc>& discs) { discs_.assign(discs.begin(), discs.end()); }
  [[nodiscard]] const World& world() const noexcept { return *world_; }

  static constexpr std::uint32_t kNoWall = std::numeric_limits<std::uint32_t>::max();

 private:
  struct Seg {
    Point2 a;
    Point2 e;  // b − a
    Point2 n;  // unit normal
  };
  const World* world_;
  std::vector<Seg> walls_;
  std::vector<Disc> discs_;
};

// Result of one sonar ping without noise.
struct SonarEcho {
  bool echo = false;   // false: nothing returned within [min_range, max_range]
  double range = 0.0;  // metres (the one-way length of the echo path); max_range if no echo
  int bounces = 0;     // specular bounces on the path of the reported echo
};

// Traces a fan of `rays` rays across ±beam_half_angle about the transducer
// axis (pose.theta). Each ray travels until it hits a surface at incidence
// ψ ≤ the material's critical angle — then the echo comes back along the same
// path and the ray's range is the path length — or is mirrored up to
// max_bounces times, or leaves max_range. The reading is the shortest ray
// range: the Polaroid module reports the first echo above threshold.
[[nodiscard]] SonarEcho trace_sonar(const RayCaster& caster, const Pose2& transducer,
                                    const SonarParams& params) noexcept;

// Result of one laser beam without range noise.
struct LaserEcho {
  bool echo = false;
  double range = 0.0;    // metres; max_range if no echo
  int glass_passes = 0;  // panes crossed before the return
};

// Traces one laser beam along pose.theta: opaque surfaces return it; glass
// returns it within its return cone, otherwise lets it pass with its pass
// probability (one rng.uniform() per oblique glass hit) or returns it.
[[nodiscard]] LaserEcho trace_laser(const RayCaster& caster, const Pose2& beam,
                                    const LaserParams& params, Rng& rng) noexcept;

}  // namespace dsc::sim
