#include <scene/ensemble_perturbation.hpp>

namespace granmix {

namespace {

//! SplitMix64's output function (Steele, Lea, Flood 2014): a bijective mix of 64 bits.
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double perturbation_unit(std::uint64_t member, std::int64_t gid, int component) {
  constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
  std::uint64_t key = mix64(member * kGolden + 1);
  key = mix64(key ^ (static_cast<std::uint64_t>(gid) * kGolden));
  key = mix64(key ^ (static_cast<std::uint64_t>(component) + 1));
  // The top 53 bits as a double in [0, 1), then onto [-1, 1).
  const double unit = static_cast<double>(key >> 11) * 0x1.0p-53;
  return 2.0 * unit - 1.0;
}

void perturb_velocities(HostParticles& particles, const EnsembleSpec& ensemble) {
  if (ensemble.velocity_perturbation == 0) return;
  for (int i = 0; i < particles.size(); ++i)
    for (int d = 0; d < 3; ++d)
      particles.v(i, d) += ensemble.velocity_perturbation * perturbation_unit(ensemble.member, particles.gid(i), d);
}

}  // namespace granmix
