#include "sim/world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "sim/bullet_convert.h"
#include "sim/detail_multibody_builder.h"
#include "sim/detail_solver.h"

namespace orangesim::sim {

using internal::toBt;
using internal::toEigen;

struct World::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  internal::WarmContactSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  internal::BulletStorage storage;
  // Who owns each collider: body name and link name, for contacts and error messages.
  std::map<const btCollisionObject*, std::pair<std::string, std::string>> owners;

  ~Impl() {
    for (auto& c : storage.constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& m : storage.multibodies) world.removeMultiBody(m.get());
    for (auto& o : storage.objects) {
      if (auto* rb = btRigidBody::upcast(o.get())) {
        world.removeRigidBody(rb);
      } else {
        world.removeCollisionObject(o.get());
      }
    }
  }
};

World::World(const WorldSettings& s) : settings_(s), impl_(std::make_unique<Impl>()) {
  if (!(s.time_step > 0) || s.substeps < 1 || s.solver_iterations < 1) {
    throw Error(
        "world settings: time_step must be positive, substeps and solver_iterations at least 1");
  }
  if (s.multipoint_iterations > 0) {
    impl_->configuration.setConvexConvexMultipointIterations(s.multipoint_iterations,
                                                             s.multipoint_iterations);
  }
  btMultiBodyDynamicsWorld& w = impl_->world;
  w.setGravity(toBt(s.gravity));
  btContactSolverInfo& info = w.getSolverInfo();
  info.m_numIterations = s.solver_iterations;
  info.m_leastSquaresResidualThreshold = btScalar(s.solver_residual);
  info.m_erp2 = btScalar(s.contact_erp);
  info.m_frictionERP = btScalar(s.friction_erp);
  info.m_globalCfm = btScalar(s.global_cfm);
  info.m_linearSlop = btScalar(s.linear_slop);
  info.m_warmstartingFactor = btScalar(s.warm_start);
  if (s.articulated_warm_start > 0) {
    info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
    info.m_articulatedWarmstartingFactor = btScalar(s.articulated_warm_start);
  }
  if (s.friction_warm_start > 0) {
    info.m_solverMode |= SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    impl_->solver.setContactWarmStart(s.friction_warm_start);
    impl_->solver.setTorsionalWarmStart(s.torsional_warm_start);
  }
  impl_->solver.setResponseReuseTolerance(s.response_reuse_tolerance);
  info.m_splitImpulse = s.split_impulse ? 1 : 0;
  // m_solverMode keeps what the constructor set (flags are only added): it holds
  // SOLVER_USE_2_FRICTION_DIRECTIONS, without which side contacts have no vertical friction
  // (PHYSICS.md).
}

World::~World() = default;

double World::meanSolverIterations() const {
  const long solves = impl_->solver.solves();
  return solves > 0 ? double(impl_->solver.iterations()) / double(solves) : 0.0;
}

btMultiBodyDynamicsWorld& World::bullet() { return impl_->world; }

void World::addStaticBox(const std::string& name, const Eigen::Vector3d& size, const Pose& pose,
                         double friction, const Eigen::Vector4f& rgba) {
  auto* shape = new btBoxShape(toBt(Eigen::Vector3d(size / 2)));
  shape->setMargin(btScalar(settings_.collision_margin));
  impl_->storage.shapes.emplace_back(shape);
  btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, shape);
  auto* body = new btRigidBody(ci);
  body->setWorldTransform(toBt(pose));
  body->setFriction(btScalar(friction));
  if (settings_.friction_anchors)
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  impl_->storage.objects.emplace_back(body);
  impl_->world.addRigidBody(body);
  impl_->owners[body] = {name, ""};
  static_boxes_.push_back({name, size, pose, rgba});
}

Body& World::addBody(const UrdfFile& urdf, const Pose& base_pose, bool fixed_base,
                     const std::string& name, const std::map<std::string, double>& locked) {
  for (const auto& b : bodies_) {
    if (b->name() == name) throw Error("a body named '" + name + "' is already in the world");
  }
  auto body = std::make_unique<Body>();
  body->name_ = name;
  body->urdf_ = std::make_shared<const UrdfFile>(urdf);
  internal::buildMultiBody(urdf, base_pose, fixed_base, locked, settings_, impl_->world,
                           impl_->storage, *body);
  for (std::size_t i = 0; i < body->colliders_.size(); ++i) {
    impl_->owners[body->colliders_[i]] = {name, body->link_names_[i]};
  }
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

Body& World::body(const std::string& name) {
  for (auto& b : bodies_) {
    if (b->name() == name) return *b;
  }
  throw Error("no body named '" + name + "' in the world");
}

int World::addPreStep(std::function<void(double)> callback) {
  pre_steps_.emplace_back(next_pre_step_, std::move(callback));
  return next_pre_step_++;
}

void World::removePreStep(int id) {
  pre_steps_.erase(std::remove_if(pre_steps_.begin(), pre_steps_.end(),
                                  [id](const auto& p) { return p.first == id; }),
                   pre_steps_.end());
}

void World::step() {
  const double dt = settings_.time_step / settings_.substeps;
  for (int k = 0; k < settings_.substeps; ++k) {
    for (auto& b : bodies_) b->updateDamping(dt, settings_.damping_rest_speed);
    for (auto& [id, f] : pre_steps_) f(dt);
    // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
    impl_->world.stepSimulation(btScalar(dt), 0, btScalar(dt));
    time_ += dt;
    checkHealth();
  }
}

void World::stepFor(double seconds) {
  const long steps = std::lround(seconds / settings_.time_step);
  for (long i = 0; i < steps; ++i) step();
}

void World::checkHealth() const {
  for (const auto& b : bodies_) {
    const btMultiBody* mb = b->multibody_;
    const Eigen::Vector3d p = toEigen(mb->getBasePos()), v = toEigen(mb->getBaseVel()),
                          w = toEigen(mb->getBaseOmega());
    if (!p.allFinite() || !v.allFinite() || !w.allFinite()) {
      throw SimulationError(
          fmt::format("t = {:.4f} s: body '{}' has a non-finite base state", time_, b->name()));
    }
    if (v.norm() > settings_.max_linear_speed) {
      throw SimulationError(
          fmt::format("t = {:.4f} s: body '{}' moves at {:.1f} m/s (limit {:.1f})", time_,
                      b->name(), v.norm(), settings_.max_linear_speed));
    }
    if (w.norm() > settings_.max_angular_speed) {
      throw SimulationError(
          fmt::format("t = {:.4f} s: body '{}' spins at {:.1f} rad/s (limit {:.1f})", time_,
                      b->name(), w.norm(), settings_.max_angular_speed));
    }
    for (const Joint& j : b->joints_) {
      if (!j.moves()) continue;
      const double q = mb->getJointPos(j.link), qd = mb->getJointVel(j.link);
      if (!std::isfinite(q) || !std::isfinite(qd)) {
        throw SimulationError(fmt::format("t = {:.4f} s: joint '{}' of '{}' is not finite", time_,
                                          j.name, b->name()));
      }
    }
  }
  const btCollisionDispatcher& d = impl_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d.getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const double depth = -manifold->getContactPoint(c).getDistance();
      if (depth > settings_.max_penetration) {
        const auto& a = impl_->owners.at(manifold->getBody0());
        const auto& b = impl_->owners.at(manifold->getBody1());
        throw SimulationError(fmt::format(
            "t = {:.4f} s: '{}/{}' penetrates '{}/{}' by {:.1f} mm (limit {:.1f} mm)", time_,
            a.first, a.second, b.first, b.second, 1000 * depth, 1000 * settings_.max_penetration));
      }
    }
  }
}

std::optional<RayHit> World::firstHit(const Eigen::Vector3d& from,
                                      const Eigen::Vector3d& to) const {
  const btVector3 a = toBt(from), b = toBt(to);
  btCollisionWorld::ClosestRayResultCallback hit(a, b);
  impl_->world.rayTest(a, b, hit);
  if (!hit.hasHit()) return std::nullopt;
  const auto owner = impl_->owners.find(hit.m_collisionObject);
  if (owner == impl_->owners.end()) return std::nullopt;
  return RayHit{owner->second.first, owner->second.second, toEigen(hit.m_hitPointWorld)};
}

namespace {

// Keeps the least distance of the closest points Bullet reports for one pair.
struct NearestCallback : btCollisionWorld::ContactResultCallback {
  std::optional<double> nearest;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    const double d = cp.getDistance();
    if (!nearest || d < *nearest) nearest = d;
    return 0;
  }
};

}  // namespace

std::optional<double> World::nearestDistance(const std::string& a, const std::string& b,
                                             double within) const {
  std::vector<btCollisionObject*> of_a, of_b;
  for (const auto& [object, owner] : impl_->owners) {
    auto* o = const_cast<btCollisionObject*>(object);
    // A link without geometry carries a tiny sphere that collides with nothing (Body::worldBounds).
    const btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    if (proxy && proxy->m_collisionFilterMask == 0) continue;
    if (owner.first == a) of_a.push_back(o);
    if (owner.first == b) of_b.push_back(o);
  }
  std::optional<double> nearest;
  for (btCollisionObject* x : of_a)
    for (btCollisionObject* y : of_b) {
      NearestCallback found;
      found.m_closestDistanceThreshold = btScalar(within);
      impl_->world.contactPairTest(x, y, found);
      if (found.nearest && (!nearest || *found.nearest < *nearest)) nearest = found.nearest;
    }
  if (nearest && *nearest > within) return std::nullopt;
  return nearest;
}

std::vector<ContactPoint> World::contacts(const std::string& body_a,
                                          const std::string& body_b) const {
  std::vector<ContactPoint> out;
  const btCollisionDispatcher& d = impl_->dispatcher;
  const double dt = settings_.time_step / settings_.substeps;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d.getManifoldByIndexInternal(m);
    auto a = impl_->owners.at(manifold->getBody0());
    auto b = impl_->owners.at(manifold->getBody1());
    bool swap = false;
    auto matches = [](const std::string& want, const std::string& have) {
      return want.empty() || want == have;
    };
    if (!(matches(body_a, a.first) && matches(body_b, b.first))) {
      if (!(matches(body_a, b.first) && matches(body_b, a.first))) continue;
      swap = true;
    }
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      if (pt.getDistance() > 0) continue;
      ContactPoint cp;
      cp.body_a = swap ? b.first : a.first;
      cp.link_a = swap ? b.second : a.second;
      cp.body_b = swap ? a.first : b.first;
      cp.link_b = swap ? a.second : b.second;
      cp.position = toEigen(swap ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      cp.normal = toEigen(pt.m_normalWorldOnB) * (swap ? -1.0 : 1.0);
      cp.distance = pt.getDistance();
      cp.normal_force = pt.getAppliedImpulse() / dt;
      cp.friction = pt.m_combinedFriction;
      out.push_back(cp);
    }
  }
  return out;
}

}  // namespace orangesim::sim
