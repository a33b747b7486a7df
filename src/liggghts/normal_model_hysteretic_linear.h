// Normal contact model `hysteretic/linear` (docs/model.md §2.1, §2.2): hysteretic linear spring
// of Walton–Braun type, no viscous term. Stiffness from Young's modulus and the body size L (the
// volume-equivalent diameter of the body from its mass and density, so a multisphere body has the
// stiffness of its whole body, whatever its number of spheres): K_i = E_i·L_i·softening, pairs
// 1/K_nl = 1/K_i + 1/K_j, walls 1/K_nl = 1/(E_p·L_p) + 1/(E_w·L_p) (both times softening);
// K_nu = K_nl/e².
//
// Properties (fix property/global): youngsModulus peratomtype, coefficientRestitution
// peratomtypepair (0 < e ≤ 1), optional residualForceFactor scalar λ (0 ≤ λ < 1, default 0) and
// stiffnessSoftening scalar (0 < f ≤ 1, default 1).
// History per contact (crush::glue::NormalHistory): overlap and force of the previous step and
// the step they belong to, an integer kept exactly (a contact whose history is not from the
// previous step starts afresh: first touch); then what it hands on to the tangential model and
// the energy tally (crush::glue::ContactHandOver).
// Birth overlap (docs/model.md §3.6): a pair contact first seen within kBirthSteps of the birth of a
// fragment sphere (per-atom property crushBirthStep, set by fix breakage/tavares for every
// fragment sphere that does not carry on a contact of its parent) and deeper than two steps of
// approach explain was created overlapping, not loaded: its force starts from zero at that
// overlap, F(s − s_birth).
#ifndef CRUSH_LIGGGHTS_NORMAL_MODEL_HYSTERETIC_LINEAR_H
#define CRUSH_LIGGGHTS_NORMAL_MODEL_HYSTERETIC_LINEAR_H

#include <string>

#include <algorithm>
#include <cstdint>

#include "atom.h"
#include "contact_models.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "global_properties.h"
#include "normal_model_base.h"
#include "update.h"

#include "liggghts/contact_history.h"
#include "liggghts/hysteretic_contact.h"
#include "model/contact_law.h"
#include "model/text.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<HYSTERETIC_LINEAR> : public NormalModelBase {
 public:
  NormalModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *owner)
      : NormalModelBase(lmp, hsetup, owner) {
    history_offset_ = crush::glue::NormalHistory::add(hsetup);
    hand_over_ = crush::glue::ContactHandOver::add(hsetup, owner);
  }

  void registerSettings(Settings &) override {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) override {}

  void connectToProperties(PropertyRegistry &registry) override {
    static const char *caller = "model hysteretic/linear";
    registry.registerProperty("youngsModulus", &MODEL_PARAMS::createYoungsModulus);
    registry.connect("youngsModulus", youngs_modulus_, caller);
    // LIGGGHTS's own check wants e > 0.05; docs/model.md §2.1 allows any 0 < e ≤ 1, checked below.
    registry.registerProperty("coeffRest", &MODEL_PARAMS::createCoeffRest, false);
    registry.connect("coeffRest", restitution_, caller);

    const int ntypes = registry.max_type();
    for (int i = 1; i <= ntypes; ++i) {
      if (!(youngs_modulus_[i] > 0.0))
        crush::glue::contact_error(lmp, std::string(caller) + ": youngsModulus " +
                                            crush::number_text(youngs_modulus_[i], 6) + " of type " +
                                            std::to_string(i) + " must be > 0");
      for (int j = 1; j <= ntypes; ++j)
        if (!(restitution_[i][j] > 0.0 && restitution_[i][j] <= 1.0))
          crush::glue::contact_error(
              lmp, std::string(caller) + ": coefficientRestitution " +
                       crush::number_text(restitution_[i][j], 6) + " for types " + std::to_string(i) +
                       " " + std::to_string(j) + " is not allowed; use 0 < e <= 1");
    }
    residual_factor_ =
        crush::glue::optional_scalar_property(lmp, "residualForceFactor", 0.0, {0.0, 1.0, false, true}, caller);
    softening_ =
        crush::glue::optional_scalar_property(lmp, "stiffnessSoftening", 1.0, {0.0, 1.0, true, false}, caller);
    // Made by fix breakage/tavares (post_create, before any init); none without breakage.
    birth_step_ = static_cast<LAMMPS_NS::FixPropertyAtom *>(
        modify->find_fix_property("crushBirthStep", "property/atom", "scalar", 0, 0, caller, false));
  }

  double stressStrainExponent() override { return 1.0; }

  void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces,
                         ForceData &j_forces) override {
    using namespace crush::contact;
    const double *density = atom->density;
    const double size_i = body_size(sidata.mi, density[sidata.i], sidata.radi);
    const double spring_i = body_stiffness(youngs_modulus_[sidata.itype], size_i, softening_);
    double loading, spring_j = 0.0;
    if (sidata.is_wall) {
      loading = series_stiffness(spring_i,
                                 body_stiffness(youngs_modulus_[sidata.jtype], size_i, softening_));
    } else {
      const double size_j = body_size(sidata.mj, density[sidata.j], sidata.radj);
      spring_j = body_stiffness(youngs_modulus_[sidata.jtype], size_j, softening_);
      loading = series_stiffness(spring_i, spring_j);
    }

    crush::glue::NormalHistory history(&sidata.contact_history[history_offset_]);
    const std::int64_t step = update->ntimestep;
    const bool first_touch = !history.continues(step);
    const double previous_overlap = first_touch ? 0.0 : history.overlap();
    const double previous_force = first_touch ? 0.0 : history.force();

    const NormalLaw law = NormalLaw::from_restitution(
        loading, restitution_[sidata.itype][sidata.jtype], residual_factor_);
    hand_over_.write(sidata.contact_history, spring_i, first_touch, law.unloading_stiffness);
    if (first_touch && sidata.computeflag && sidata.shearupdate)
      hand_over_.set_birth_overlap(sidata.contact_history, born_overlapping(sidata, step) ? sidata.deltan : 0.0);
    const double overlap = sidata.deltan - hand_over_.birth_overlap(sidata.contact_history);
    const double force =
        hysteretic_normal_force(law, overlap, overlap - previous_overlap, previous_force);
    if (sidata.computeflag && sidata.shearupdate) {
      history.store(overlap, force, step);
    }
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;

    sidata.Fn = force;
    sidata.kn = loading;
    sidata.kt = loading;  // the tangential model scales it by its stiffness ratio
    sidata.gamman = 0.0;
    sidata.gammat = 0.0;

    const double applied = sidata.is_wall ? force * sidata.area_ratio : force;
    for (int k = 0; k < 3; ++k) {
      i_forces.delta_F[k] += applied * sidata.en[k];
      if (!sidata.is_wall) j_forces.delta_F[k] -= applied * sidata.en[k];
    }
  }

  // Contact ended (pairs within the contact distance): forget it.
  void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) override {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
    if (!scdata.contact_history) return;
    crush::glue::NormalHistory(&scdata.contact_history[history_offset_]).clear();
  }

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) override {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) override {}

 private:
  // A pair contact at first touch of a sphere born at most kBirthSteps ago (either sphere),
  // deeper than two steps of approach explain (a contact that closed got there in one step; a
  // pair is in the neighbour lists from the birth on). Wall contacts are never birth overlaps:
  // fragment spheres are placed clear of the walls near their parent, and a mesh wall's contact
  // of a new sphere may be seen a few steps late, deeper than one step of approach, yet loaded by
  // that approach (a force from zero there lets the sphere through the wall).
  static constexpr double kBirthSteps = 10.0;
  bool born_overlapping(const SurfacesIntersectData &sidata, std::int64_t step) const {
    if (!birth_step_ || sidata.is_wall) return false;
    const double *born = birth_step_->vector_atom;
    const auto recent = [&](int atom) {
      return born[atom] >= 0.0 && static_cast<double>(step) - born[atom] <= kBirthSteps;
    };
    if (!recent(sidata.i) && !recent(sidata.j)) return false;
    return sidata.deltan > 2.0 * std::max(-sidata.vn, 0.0) * update->dt;
  }

  int history_offset_ = 0;
  LAMMPS_NS::FixPropertyAtom *birth_step_ = nullptr;
  crush::glue::ContactHandOver hand_over_;
  double *youngs_modulus_ = nullptr;
  double **restitution_ = nullptr;
  double residual_factor_ = 0.0;
  double softening_ = 1.0;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
