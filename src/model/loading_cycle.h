// The loading cycles of one body (docs/model.md §3.1), followed step by step from its specific
// contact energy e_c: a cycle starts when e_c reaches e_min and ends when it falls below again; the
// body breaks as soon as e_c exceeds its fracture energy during loading, and a cycle that ends
// without breakage damages it with its peak energy.
#ifndef CRUSH_MODEL_LOADING_CYCLE_H
#define CRUSH_MODEL_LOADING_CYCLE_H

#include <algorithm>

namespace crush::tavares {

class LoadingCycle {
 public:
  enum class Verdict {
    none,    // nothing to do this step
    breaks,  // e_c exceeds the fracture energy: break now, with energy()
    ended,   // a sub-critical cycle ended: damage with peak(), then reset()
  };

  // A fragment created inside its parent's contact holds, at its first step, elastic energy the
  // parent had already stored there: that part does not count. The offset follows the inherited
  // contact as it unloads (it is the lowest energy seen since) and is gone once the body is free,
  // so reloading counts from the lowest level and a later impact counts in full.
  void inherit(double specific_energy) { inherited_ = specific_energy; }

  // This step's specific contact energy (J/kg, 0 without contacts) against the fracture energy.
  Verdict update(double specific_energy, double fracture_energy, double e_min, bool breakable) {
    inherited_ = std::min(inherited_, std::max(specific_energy, 0.0));
    const double rise = specific_energy - inherited_ - energy_;
    energy_ = specific_energy - inherited_;
    if (rise > 0.0) {
      loaded_ += rise;
      largest_rise_ = std::max(largest_rise_, rise);
    }
    if (breakable && energy_ > fracture_energy) return Verdict::breaks;
    if (energy_ >= e_min) {
      loading_ = true;
      peak_ = std::max(peak_, energy_);
      return Verdict::none;
    }
    return loading_ ? Verdict::ended : Verdict::none;
  }

  // A cycle ended: the next one starts. The inherited offset stays while the inherited contact
  // lasts (it is the contact's energy, not the cycle's; clearing it would count that contact in
  // full at the next step, a jump of e_c by all of it).
  void reset() {
    loading_ = false;
    peak_ = 0.0;
    loaded_ = 0.0;
    largest_rise_ = 0.0;
  }

  // The body has no contact (and no cycle on): an inherited contact is over, and e_c is 0.
  void free() {
    inherited_ = 0.0;
    energy_ = 0.0;
  }

  bool loading() const { return loading_; }
  double peak() const { return peak_; }
  double energy() const { return energy_; }  // e_c of the last update, inherited part removed
  double inherited() const { return inherited_; }
  // Since the cycle began (the last reset): the energy loaded into the body's contacts, the sum
  // of every step's rise of e_c (J/kg; e_c itself for a smooth loading, more where the contacts
  // unload and reload), and the largest rise in one step (J/kg). An impact loads a body over many
  // steps; a rise of several times the fracture energy in one step has another cause.
  double loaded() const { return loaded_; }
  double largest_rise() const { return largest_rise_; }
  // For restart records.
  void restore(bool loading, double peak, double inherited, double energy, double loaded,
               double largest_rise) {
    loading_ = loading;
    peak_ = peak;
    inherited_ = inherited;
    energy_ = energy;
    loaded_ = loaded;
    largest_rise_ = largest_rise;
  }

 private:
  bool loading_ = false;
  double peak_ = 0.0;
  double inherited_ = 0.0;
  double energy_ = 0.0;
  double loaded_ = 0.0;
  double largest_rise_ = 0.0;
};

}  // namespace crush::tavares

#endif
