// Reproducible randomness per body, independent of the MPI decomposition: every random number a
// body needs is a pure function of (run seed, body id, generation, stream), computed by a
// counter-based hash (splitmix64), so a body gets the same strength however many ranks run.
#ifndef CRUSH_MODEL_BODY_RANDOM_H
#define CRUSH_MODEL_BODY_RANDOM_H

#include <cstdint>
#include <limits>

namespace crush {

// What a body's random numbers are for; each purpose has its own independent sequence.
enum class RandomStream : std::uint64_t {
  strength = 0,   // the strength quantile u of docs/model.md §3.2
  fragments = 1,  // fragment mass sampling when the body breaks (docs/model.md §3.6)
  geometry = 2,   // Voronoi seeds and other geometry of the breakage
  feed = 3,       // class, start point and orientation of a stream's k-th particle (the id is k)
};

// The splitmix64 finaliser: a bijective 64-bit mix with full avalanche.
std::uint64_t mix64(std::uint64_t x);

// Key of the sequence of (seed, body id, generation, stream): nested mixing, so no two distinct
// tuples collide by simple arithmetic (id + 1 vs generation + 1 and the like).
std::uint64_t body_key(std::uint64_t seed, std::uint64_t body_id, std::uint64_t generation,
                       RandomStream stream);

// Maps 64 random bits to a double strictly inside (0, 1): (top 52 bits + 0.5) / 2^52, every
// value exactly representable (53 bits would round the largest to 1).
double to_open_unit(std::uint64_t bits);

// Counter-based generator: the k-th draw is mix64(key + (k+1)·φ64), so a draw depends only on the
// key and its index. Satisfies UniformRandomBitGenerator, so <random> distributions accept it.
class BodyRng {
 public:
  using result_type = std::uint64_t;

  BodyRng(std::uint64_t seed, std::uint64_t body_id, std::uint64_t generation, RandomStream stream)
      : state_(body_key(seed, body_id, generation, stream)) {}

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()();
  double uniform() { return to_open_unit((*this)()); }  // in (0, 1)

 private:
  std::uint64_t state_;
};

// The strength quantile u ∈ (0, 1) of a body (docs/model.md §3.2): the first draw of its strength
// stream.
double body_quantile(std::uint64_t seed, std::uint64_t body_id, std::uint64_t generation);

}  // namespace crush

#endif
