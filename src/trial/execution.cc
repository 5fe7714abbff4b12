#include "trial/execution.h"

#include <algorithm>
#include <cmath>

namespace orangesim::trial {
namespace {

// Steps the world while the fingers close: for close_time, or until they stop.
void waitForClosing(sim::World& world, const GraspSequence& s) {
  if (!s.finger_position) {
    world.stepFor(s.close_time);
    return;
  }
  const double dt = world.settings().time_step;
  const long close_steps = std::lround(s.close_time / dt);
  const int still_steps = std::max(1, int(std::lround(s.still_time / dt)));
  double last = s.finger_position();
  for (long i = 0, still = 0; i < close_steps && still < still_steps; ++i) {
    world.step();
    const double p = s.finger_position();
    still = std::abs(p - last) < s.still_speed * dt ? still + 1 : 0;
    last = p;
  }
}

bool touches(const sim::World& world, const GraspSequence& s) {
  for (const sim::ContactPoint& p : world.contacts(s.object_body, s.effector_body))
    if (!s.counts || s.counts(p.link_a) || s.counts(p.link_b)) return true;
  return false;
}

}  // namespace

Execution executeGrasp(sim::World& world, const sim::Body& object, const GraspSequence& s) {
  Execution e;
  const Eigen::Vector3d before = object.linkPose(-1).translation();
  s.close();
  waitForClosing(world, s);
  e.closing.touching = touches(world, s);
  e.closing.pushed = (object.linkPose(-1).translation() - before).norm();
  if (s.after_close) {
    if (std::optional<Verdict> v = s.after_close(e.closing)) {
      e.verdict = *v;
      return e;
    }
  }
  s.lift();
  e.lifted = true;
  e.verdict = s.judge();
  return e;
}

HoldRecord executeAndHold(sim::World& world, const sim::Body& object, GraspSequence sequence,
                          const HoldWatch& watch) {
  HoldRecord record;
  sequence.judge = [&] {
    HoldJudge judge(watch.settings, watch.table_height, sequence.object_body, watch.effector_body);
    record = watchHold(judge, world, object, watch.tcp, watch.commanded_force);
    return Verdict{record.held, record.reason, record.detail};
  };
  const Execution e = executeGrasp(world, object, sequence);
  if (!e.lifted) {
    record.reason = e.verdict.reason;
    record.detail = e.verdict.detail;
  }
  return record;
}

}  // namespace orangesim::trial
