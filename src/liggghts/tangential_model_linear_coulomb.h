// Tangential contact model `linear/coulomb` (docs/model.md §2.3), used with the normal model
// hysteretic/linear: a linear spring K_t = r_K·K_nl on the tangential displacement, rotated into
// the current tangent plane every step, capped at μ·F_n with μ = μ_s while the contact sticks and
// μ = μ_d once it slides. Its history continues unless the normal model found the contact at first
// touch (crush::glue::ContactHandOver). Once it has added its force, the contact's energy
// accounting runs (crush::glue::ContactEnergyTally).
//
// Properties (fix property/global): coefficientFriction peratomtypepair (μ_s), optional
// coefficientFrictionDynamic peratomtypepair (0 ≤ μ_d ≤ μ_s; default μ_s) and
// tangentialStiffnessRatio scalar (r_K > 0, default 1).
#ifndef CRUSH_LIGGGHTS_TANGENTIAL_MODEL_LINEAR_COULOMB_H
#define CRUSH_LIGGGHTS_TANGENTIAL_MODEL_LINEAR_COULOMB_H

#include <cmath>
#include <string>
#include <vector>

#include "atom.h"
#include "contact_models.h"
#include "global_properties.h"
#include "modify.h"
#include "tangential_model_base.h"
#include "update.h"

#include "liggghts/contact_energy_tally.h"
#include "liggghts/contact_history.h"
#include "liggghts/hysteretic_contact.h"
#include "model/contact_law.h"
#include "model/text.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class TangentialModel<LINEAR_COULOMB> : public TangentialModelBase {
 public:
  TangentialModel(LAMMPS *lmp, IContactHistorySetup *hsetup, ContactModelBase *owner)
      : TangentialModelBase(lmp, hsetup, owner),
        hand_over_(crush::glue::ContactHandOver::find(lmp, owner, "tangential linear/coulomb")),
        energy_tally_(hand_over_) {
    history_offset_ = crush::glue::TangentialHistory::add(hsetup);
  }

  void registerSettings(Settings &) override {}
  void postSettings(IContactHistorySetup *, ContactModelBase *) override {}

  void connectToProperties(PropertyRegistry &registry) override {
    static const char *caller = "tangential linear/coulomb";
    registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
    registry.connect("coeffFrict", static_friction_, caller);
    const int ntypes = registry.max_type();
    dynamic_friction_.assign((ntypes + 1) * (ntypes + 1), 0.0);
    for (int i = 1; i <= ntypes; ++i)
      for (int j = 1; j <= ntypes; ++j) {
        // Checked before mu_d, whose default and upper bound it is.
        if (!(static_friction_[i][j] >= 0.0))
          crush::glue::contact_error(
              lmp, std::string(caller) + ": coefficientFriction (mu_s) " +
                       crush::number_text(static_friction_[i][j], 6) + " for types " + std::to_string(i) +
                       " " + std::to_string(j) + " is not allowed; use mu_s >= 0");
        double mu_d = static_friction_[i][j];
        if (crush::glue::optional_pair_property(lmp, "coefficientFrictionDynamic", ntypes, i, j,
                                                mu_d, caller) &&
            !(mu_d >= 0.0 && mu_d <= static_friction_[i][j]))
          crush::glue::contact_error(
              lmp, std::string(caller) + ": coefficientFrictionDynamic " + crush::number_text(mu_d, 6) +
                       " for types " + std::to_string(i) + " " + std::to_string(j) +
                       " is not allowed; use 0 <= mu_d <= coefficientFriction (" +
                       crush::number_text(static_friction_[i][j], 6) + ")");
        dynamic_friction_[i * (ntypes + 1) + j] = mu_d;
      }
    ntypes_ = ntypes;
    stiffness_ratio_ =
        crush::glue::optional_scalar_property(lmp, "tangentialStiffnessRatio", 1.0, crush::args::Range::above(0.0), caller);
    energy_tally_.connect(modify);
  }

  void surfacesIntersect(const SurfacesIntersectData &sidata, ForceData &i_forces,
                         ForceData &j_forces) override {
    using namespace crush::contact;
    if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
    crush::glue::TangentialHistory history(&sidata.contact_history[history_offset_]);
    TangentialState state{{0.0, 0.0, 0.0}, false};
    if (!hand_over_.first_touch(sidata.contact_history)) {
      const double *f = history.force();
      state = {{f[0], f[1], f[2]}, history.sliding()};
    }

    const Friction friction{static_friction_[sidata.itype][sidata.jtype],
                            dynamic_friction_[sidata.itype * (ntypes_ + 1) + sidata.jtype]};
    const double velocity[3] = {sidata.vtr1, sidata.vtr2, sidata.vtr3};
    const double previous[3] = {state.force[0], state.force[1], state.force[2]};
    const double stiffness = stiffness_ratio_ * sidata.kn;
    tangential_step(state, sidata.en, velocity, stiffness, update->dt, sidata.Fn, friction);
    if (sidata.computeflag && sidata.shearupdate) history.store(state.force, state.sliding);

    const double *f = state.force;
    const double *en = sidata.en;
    const double torque[3] = {en[1] * f[2] - en[2] * f[1], en[2] * f[0] - en[0] * f[2],
                              en[0] * f[1] - en[1] * f[0]};
    const double scale = sidata.is_wall ? sidata.area_ratio : 1.0;
    for (int k = 0; k < 3; ++k) {
      i_forces.delta_F[k] += scale * f[k];
      i_forces.delta_torque[k] -= scale * sidata.cri * torque[k];
      if (!sidata.is_wall) {
        j_forces.delta_F[k] -= f[k];
        j_forces.delta_torque[k] -= sidata.crj * torque[k];
      }
    }
    // The whole contact force is in i_forces now (the normal model ran first).
    energy_tally_.add(sidata, i_forces, j_forces, {f, previous, velocity, stiffness}, atom->nlocal,
                      update->dt);
  }

  void surfacesClose(SurfacesCloseData &scdata, ForceData &, ForceData &) override {
    if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
    if (!scdata.contact_history) return;
    crush::glue::TangentialHistory(&scdata.contact_history[history_offset_]).clear();
  }

  void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) override {}
  void endPass(SurfacesIntersectData &, ForceData &, ForceData &) override {}

 private:
  crush::glue::ContactHandOver hand_over_;
  crush::glue::ContactEnergyTally energy_tally_;
  int history_offset_ = 0;
  int ntypes_ = 0;
  double **static_friction_ = nullptr;
  std::vector<double> dynamic_friction_;
  double stiffness_ratio_ = 1.0;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
