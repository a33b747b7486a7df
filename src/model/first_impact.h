// What a run's event log says about how its particle met the tester (docs/model.md §7.7): the
// first loading cycle at a wall beyond a radius from the z axis (the rotary decks' anvils, beyond
// the rotor's rim; the plate, radius 0), and the loading cycles of the first broken body before
// the one that broke it. Read from the events' cycle onsets (BreakageEvent::onset, events.csv v3).
#ifndef CRUSH_MODEL_FIRST_IMPACT_H
#define CRUSH_MODEL_FIRST_IMPACT_H

#include <optional>
#include <vector>

#include "model/ledger.h"

namespace crush {

struct FirstImpact {
  // The earliest cycle onset at a wall with its contact point beyond the radius: the body's speed
  // (m/s) and the angle between its velocity and the wall's normal (degrees, 0 head-on).
  std::optional<double> time, speed, angle_deg;
  std::optional<int> generation;
  // Cycles of the first broken body before the cycle that broke it (the feed's contacts before
  // its first breakage); none when nothing broke.
  std::optional<int> cycles_before_breakage;
};

// Events without onsets (logs older than v3) give an empty result.
FirstImpact first_impact(const std::vector<BreakageEvent> &events, double radius);

}  // namespace crush

#endif
