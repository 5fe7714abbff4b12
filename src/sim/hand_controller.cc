#include "sim/hand_controller.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <algorithm>

namespace orangesim::sim {

UnderactuatedHandController::UnderactuatedHandController(World& world, Body& body,
                                                         std::vector<HandActuator> actuators,
                                                         HandSettings settings)
    : world_(world), body_(body), settings_(std::move(settings)) {
  for (auto& a : actuators) {
    Channel c;
    for (const auto& names : a.fingers) {
      Finger f;
      if (names.size() > settings_.pulley_radii.size()) {
        throw Error("hand actuator '" + a.name + "': a finger has more joints than pulley radii");
      }
      for (const auto& n : names) f.joints.push_back(&body.joint(n));
      c.fingers.push_back(f);
    }
    c.spec = std::move(a);
    channels_.push_back(std::move(c));
  }
  pre_step_ = world.addPreStep([this](double dt) { update(dt); });
}

UnderactuatedHandController::~UnderactuatedHandController() { world_.removePreStep(pre_step_); }

std::vector<HandActuator> UnderactuatedHandController::hey5Actuators(const std::string& p) {
  auto finger = [&](const std::string& name, int joints) {
    std::vector<std::string> out;
    for (int k = 1; k <= joints; ++k)
      out.push_back(p + "hand_" + name + "_" + std::to_string(k) + "_joint");
    return out;
  };
  return {{"thumb", {finger("thumb", 2)}},
          {"index", {finger("index", 3)}},
          {"middle_ring_little", {finger("middle", 3), finger("ring", 3), finger("little", 3)}}};
}

std::vector<HandActuator> UnderactuatedHandController::hey5ActuatorsOf(const Body& body,
                                                                       const std::string& p) {
  std::vector<HandActuator> out;
  for (HandActuator& a : hey5Actuators(p)) {
    HandActuator kept{a.name, {}};
    for (auto& finger : a.fingers) {
      const auto present = std::count_if(finger.begin(), finger.end(),
                                         [&](const std::string& j) { return body.hasJoint(j); });
      if (present == 0) continue;
      if (std::size_t(present) != finger.size())
        throw Error("hand actuator '" + a.name +
                    "': the body has only some joints of the finger "
                    "with '" +
                    finger.front() + "'");
      kept.fingers.push_back(std::move(finger));
    }
    if (!kept.fingers.empty()) out.push_back(std::move(kept));
  }
  if (out.empty()) throw Error("the body '" + body.name() + "' has no hand fingers");
  return out;
}

void UnderactuatedHandController::close() { closing_ = true; }
void UnderactuatedHandController::open() { closing_ = false; }

double UnderactuatedHandController::tension(std::size_t actuator, std::size_t finger) const {
  return channels_.at(actuator).fingers.at(finger).tension;
}

// Tendon stretch (m): what the spool has wound minus what the flexed joints have taken up.
double UnderactuatedHandController::stretch(const Finger& f, double wound) const {
  double taken = 0;
  for (std::size_t i = 0; i < f.joints.size(); ++i) {
    taken += settings_.pulley_radii[i] * body_.multibody()->getJointPos(f.joints[i]->link);
  }
  return wound - taken;
}

void UnderactuatedHandController::update(double dt) {
  btMultiBody* mb = body_.multibody();
  for (Channel& c : channels_) {
    // The motor winds at full speed while every tendon it drives is below the tension limit,
    // stalls at the limit, and unwinds to zero when opening.
    // The whiffletree shares the motor's tension limit equally among its tendons.
    const double limit = settings_.max_tension / double(c.fingers.size());
    if (closing_) {
      bool below = true;
      for (const Finger& f : c.fingers)
        below &= settings_.tendon_stiffness * stretch(f, c.wound) < limit;
      if (below) c.wound += settings_.tendon_speed * dt;
    } else {
      c.wound = std::max(0.0, c.wound - settings_.tendon_speed * dt);
    }
    for (Finger& f : c.fingers) {
      // A tendon pulls, never pushes, and never beyond its share of the motor's limit.
      f.tension = std::clamp(settings_.tendon_stiffness * stretch(f, c.wound), 0.0, limit);
      for (std::size_t i = 0; i < f.joints.size(); ++i) {
        const int link = f.joints[i]->link;
        const double torque =
            f.tension * settings_.pulley_radii[i] - settings_.spring * mb->getJointPos(link);
        mb->addJointTorque(link, btScalar(torque));
      }
    }
  }
}

}  // namespace orangesim::sim
