#include "model/body_random.h"

namespace crush {
namespace {
constexpr std::uint64_t golden_gamma = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio, odd
}

std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t body_key(std::uint64_t seed, std::uint64_t body_id, std::uint64_t generation,
                       RandomStream stream) {
  std::uint64_t key = mix64(seed + golden_gamma);
  key = mix64(key ^ (body_id + golden_gamma));
  key = mix64(key ^ (generation + 2 * golden_gamma));
  return mix64(key ^ (static_cast<std::uint64_t>(stream) + 3 * golden_gamma));
}

double to_open_unit(std::uint64_t bits) {
  return (static_cast<double>(bits >> 12) + 0.5) * 0x1.0p-52;
}

BodyRng::result_type BodyRng::operator()() {
  state_ += golden_gamma;
  return mix64(state_);
}

double body_quantile(std::uint64_t seed, std::uint64_t body_id, std::uint64_t generation) {
  return BodyRng(seed, body_id, generation, RandomStream::strength).uniform();
}

}  // namespace crush
