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
    energy_ = specific_energy - inherited_;
    if (breakable && energy_ > fracture_energy) return Verdict::breaks;
    if (energy_ >= e_min) {
      loading_ = true;
      peak_ = std::max(peak_, energy_);
      return Verdict::none;
    }
    return loading_ ? Verdict::ended : Verdict::none;
  }

  void reset() {
    loading_ = false;
    peak_ = 0.0;
    inherited_ = 0.0;
  }

  bool loading() const { return loading_; }
  double peak() const { return peak_; }
  double energy() const { return energy_; }  // e_c of the last update, inherited part removed
  double inherited() const { return inherited_; }
  // For restart records.
  void restore(bool loading, double peak, double inherited) {
    loading_ = loading;
    peak_ = peak;
    inherited_ = inherited;
  }

 private:
  bool loading_ = false;
  double peak_ = 0.0;
  double inherited_ = 0.0;
  double energy_ = 0.0;
};

}  // namespace crush::tavares

#endif
