#include "model/first_impact.h"

namespace crush {

FirstImpact first_impact(const std::vector<BreakageEvent> &events, double radius) {
  FirstImpact out;
  const BreakageEvent *impact = nullptr, *breakage = nullptr;
  for (const BreakageEvent &e : events) {
    if (!e.onset.known()) continue;
    if (e.onset.wall && e.onset.radius() > radius && (!impact || e.onset.time < impact->onset.time))
      impact = &e;
    if (e.kind == EventKind::breakage && (!breakage || e.time < breakage->time)) breakage = &e;
  }
  if (impact) {
    out.time = impact->onset.time;
    out.speed = impact->onset.speed;
    out.angle_deg = impact->onset.angle_deg;
    out.generation = impact->generation;
  }
  if (breakage) out.cycles_before_breakage = breakage->cycle - 1;
  return out;
}

}  // namespace crush
