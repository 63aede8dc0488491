#include "stt/world.hpp"

#include <cmath>
#include <limits>

namespace stt {
namespace {

// splitmix64: a counter-based generator, so a draw depends only on its key, never on how many
// draws came before (the plant simulator and stt-sim must agree bit for bit).
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double UnitOpen(std::uint64_t bits) {  // uniform in (0, 1)
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double StandardNormal(std::uint64_t key) {
  const double u1 = UnitOpen(Mix(key));
  const double u2 = UnitOpen(Mix(key ^ 0xD1B54A32D192ED03ull));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace

std::vector<Obstacle> TrueObstaclesAt(const std::vector<Obstacle>& initial, double t_s) {
  std::vector<Obstacle> out = initial;
  for (Obstacle& o : out) o.center = o.center + t_s * o.velocity;
  return out;
}

std::vector<ObstacleMeasurement> MeasureObstacles(const std::vector<Obstacle>& truth, double t_s,
                                                  std::int64_t k, double sigma,
                                                  std::uint64_t seed) {
  std::vector<ObstacleMeasurement> out;
  out.reserve(truth.size());
  for (const Obstacle& o : truth) {
    ObstacleMeasurement m;
    m.id = o.id;
    m.t = t_s;
    m.radius = o.radius;
    m.position = o.center;
    if (sigma > 0.0) {
      for (Eigen::Index i = 0; i < o.center.size(); ++i) {
        const std::uint64_t key =
            Mix(Mix(Mix(seed) ^ static_cast<std::uint64_t>(k)) ^
                (static_cast<std::uint64_t>(o.id) << 2 | static_cast<std::uint64_t>(i)));
        m.position[i] += sigma * StandardNormal(key);
      }
    }
    out.push_back(m);
  }
  return out;
}

double Clearance(const Vec& x, const std::vector<Obstacle>& truth) {
  double out = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : truth) out = std::min(out, (x - o.center).norm() - o.radius);
  return out;
}

}  // namespace stt
