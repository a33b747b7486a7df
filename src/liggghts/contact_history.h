// Named views over the per-contact history the two contact models keep in LIGGGHTS's contact
// history (one slice of doubles per model, registered by name with add_history_value): what each
// value is, instead of a position. Integers (a step number) are stored bit for bit in their
// double slot, so they stay exact whatever their size; flags are 0 or 1.
#ifndef CRUSH_LIGGGHTS_CONTACT_HISTORY_H
#define CRUSH_LIGGGHTS_CONTACT_HISTORY_H

#include <cstdint>
#include <cstring>

namespace LIGGGHTS {
class IContactHistorySetup;
}

namespace crush::glue {

// An integer kept in a double slot of the history, its 64 bits copied (0 reads as 0).
inline std::int64_t load_integer(const double &slot) {
  std::int64_t value;
  std::memcpy(&value, &slot, sizeof value);
  return value;
}
inline void store_integer(double &slot, std::int64_t value) { std::memcpy(&slot, &value, sizeof value); }

// The normal model hysteretic/linear: the overlap and force of the contact's last step, and that
// step (a contact whose last step is not the previous one starts afresh).
class NormalHistory {
 public:
  explicit NormalHistory(double *slice) : v_(slice) {}
  // Registers the slice (its names, none flipping sign when the pair is seen the other way);
  // returns its offset in the contact history.
  static int add(LIGGGHTS::IContactHistorySetup *hsetup);

  double overlap() const { return v_[kOverlap]; }
  double force() const { return v_[kForce]; }
  std::int64_t step() const { return load_integer(v_[kStep]); }
  // The contact was evaluated in this step or the previous one: its history goes on.
  bool continues(std::int64_t now) const { return step() == now - 1 || step() == now; }
  void store(double overlap, double force, std::int64_t now) {
    v_[kOverlap] = overlap;
    v_[kForce] = force;
    store_integer(v_[kStep], now);
  }
  void clear() { store(0.0, 0.0, 0); }

 private:
  static constexpr int kOverlap = 0, kForce = 1, kStep = 2;
  double *v_;
};

// The tangential model linear/coulomb: its spring force (3 components, flipping sign with the
// pair) and whether the contact slides.
class TangentialHistory {
 public:
  explicit TangentialHistory(double *slice) : v_(slice) {}
  static int add(LIGGGHTS::IContactHistorySetup *hsetup);

  const double *force() const { return v_ + kForce; }
  bool sliding() const { return v_[kSliding] != 0.0; }
  void store(const double force[3], bool sliding) {
    for (int k = 0; k < 3; ++k) v_[kForce + k] = force[k];
    v_[kSliding] = sliding ? 1.0 : 0.0;
  }
  void clear() {
    const double none[3] = {0.0, 0.0, 0.0};
    store(none, false);
  }

 private:
  static constexpr int kForce = 0, kSliding = 3;
  double *v_;
};

}  // namespace crush::glue

#endif
