#include "sim/detail_multibody_builder.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Eigenvalues>
#include <limits>

#include "core/error.h"
#include "sim/bullet_convert.h"
#include "sim/detail_joint_rows.h"
#include "sim/mesh.h"

namespace orangesim::sim::internal {
namespace {

// Links on fixed joints may have no mass (frames such as a camera's optical frame); Bullet's
// Featherstone solver wants a positive one, so they get a negligible mass that changes nothing.
constexpr double kFrameMass = 1e-6;      // kg
constexpr double kFrameInertia = 1e-10;  // kg m^2

void depthFirst(const urdf::LinkConstSharedPtr& link,
                std::vector<urdf::LinkConstSharedPtr>& order) {
  order.push_back(link);
  for (const auto& child : link->child_links) depthFirst(child, order);
}

btCollisionShape* makeShape(const urdf::Geometry& g, const UrdfFile& urdf, const std::string& link,
                            const WorldSettings& s, BulletStorage& storage,
                            std::vector<btCollisionShape*>& parts) {
  auto keep = [&](btCollisionShape* shape) {
    shape->setMargin(btScalar(s.collision_margin));
    storage.shapes.emplace_back(shape);
    return shape;
  };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return keep(new btBoxShape(
          btVector3(btScalar(b.dim.x / 2), btScalar(b.dim.y / 2), btScalar(b.dim.z / 2))));
    }
    case urdf::Geometry::CYLINDER: {  // URDF cylinders lie along z
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return keep(new btCylinderShapeZ(
          btVector3(btScalar(c.radius), btScalar(c.radius), btScalar(c.length / 2))));
    }
    case urdf::Geometry::SPHERE:
      return keep(new btSphereShape(btScalar(static_cast<const urdf::Sphere&>(g).radius)));
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const std::string& file = urdf.mesh_paths.at(m.filename);
      std::vector<TriangleMesh> meshes;
      try {
        meshes = loadMeshParts(file);
      } catch (const Error& e) {
        throw fileError(urdf.path, 0, "link '" + link + "': " + e.what());
      }
      // Each part becomes a convex hull (collision meshes of moving bodies must be convex).
      for (const TriangleMesh& part : meshes) {
        auto* hull = new btConvexHullShape();
        // The margin first: the AABB and polyhedral features below are computed with it.
        hull->setMargin(btScalar(s.collision_margin));
        for (const auto& v : part.vertices) {
          hull->addPoint(btVector3(btScalar(v.x() * m.scale.x), btScalar(v.y() * m.scale.y),
                                   btScalar(v.z() * m.scale.z)),
                         false);
        }
        hull->recalcLocalAabb();
        hull->optimizeConvexHull();
        hull->initializePolyhedralFeatures();
        parts.push_back(keep(hull));
      }
      return nullptr;
    }
  }
  return nullptr;
}

// The compound collision shape of one link, in its COM frame; nullptr when it has no geometry.
btCompoundShape* linkShape(const urdf::Link& link, const Pose& com_in_link, const UrdfFile& urdf,
                           const WorldSettings& s, BulletStorage& storage) {
  if (link.collision_array.empty()) return nullptr;
  auto* compound = new btCompoundShape();
  storage.shapes.emplace_back(compound);
  const btTransform link_to_com = toBt(com_in_link).inverse();
  for (const auto& c : link.collision_array) {
    if (!c->geometry) continue;
    std::vector<btCollisionShape*> parts;
    btCollisionShape* shape = makeShape(*c->geometry, urdf, link.name, s, storage, parts);
    if (shape) parts.push_back(shape);
    for (btCollisionShape* p : parts) compound->addChildShape(link_to_com * toBt(c->origin), p);
  }
  compound->recalculateLocalAabb();
  return compound;
}

JointType jointType(const urdf::Joint& j, const std::string& origin) {
  switch (j.type) {
    case urdf::Joint::FIXED:
      return JointType::kFixed;
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      throw fileError(origin, 0,
                      "joint '" + j.name +
                          "': only fixed, revolute, continuous and prismatic joints are supported");
  }
}

}  // namespace

void principalInertia(const urdf::Link& link, const std::string& origin, Pose& com_in_link,
                      Eigen::Vector3d& moments, double& mass) {
  com_in_link = Pose::Identity();
  if (!link.inertial || link.inertial->mass <= 0) {
    mass = kFrameMass;
    moments = Eigen::Vector3d::Constant(kFrameInertia);
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  mass = in.mass;
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor);
  moments = solver.eigenvalues();
  if (solver.info() != Eigen::Success || !(moments.minCoeff() > 0)) {
    throw fileError(origin, 0, "link '" + link.name + "': inertia tensor is not positive definite");
  }
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const auto& p = in.origin;
  com_in_link.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  com_in_link.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z) *
                     Eigen::Quaterniond(axes));
}

namespace {

// The mass properties of a tree's links: each one's inertial frame in its link frame, principal
// moments and mass (root first).
struct LinkMasses {
  std::vector<Pose> com;
  std::vector<Eigen::Vector3d> moments;
  std::vector<double> masses;
};

// The child's frame in the joint's frame with the joint at `q` (rad or m).
btTransform jointMotion(const urdf::Joint& j, JointType type, double q) {
  btTransform motion = btTransform::getIdentity();
  const btVector3 axis = toBt(j.axis).normalized();
  if (type == JointType::kPrismatic)
    motion.setOrigin(axis * btScalar(q));
  else
    motion.setRotation(btQuaternion(axis, btScalar(q)));
  return motion;
}

// Sets up link i's joint to its parent in `mb`; returns what Body keeps of it. A joint named in
// `locked` becomes a fixed one with its motion at that position. Throws Error for a moving joint
// without effort or velocity limits.
Joint setupJoint(btMultiBody* mb, int i, const urdf::Link& link, int parent, const LinkMasses& lm,
                 const std::map<std::string, double>& locked, const std::string& path) {
  const std::vector<Pose>& com = lm.com;
  const urdf::Joint& j = *link.parent_joint;
  Joint info;
  info.type = jointType(j, path);
  btTransform joint_origin = toBt(j.parent_to_joint_origin_transform);
  if (const auto lock = locked.find(j.name); lock != locked.end()) {
    if (info.type == JointType::kFixed)
      throw fileError(path, 0, "joint '" + j.name + "' is fixed already and cannot be locked");
    joint_origin = joint_origin * jointMotion(j, info.type, lock->second);
    info.type = JointType::kFixed;
    info.locked = true;
    info.locked_position = lock->second;
  }
  const btTransform offset_a =
      toBt(com[static_cast<std::size_t>(parent + 1)]).inverse() * joint_origin;
  const btTransform offset_b = toBt(com[static_cast<std::size_t>(i)]).inverse();
  const btQuaternion parent_to_this = offset_b.getRotation() * offset_a.inverse().getRotation();
  const btVector3 axis = quatRotate(offset_b.getRotation(), toBt(j.axis));
  const btScalar m = btScalar(lm.masses[static_cast<std::size_t>(i)]);
  const btVector3 inertia = toBt(lm.moments[static_cast<std::size_t>(i)]);
  info.name = j.name;
  info.child_link = link.name;
  info.link = i - 1;
  switch (info.type) {
    case JointType::kFixed:
      mb->setupFixed(i - 1, m, inertia, parent, parent_to_this, offset_a.getOrigin(),
                     -offset_b.getOrigin());
      break;
    case JointType::kRevolute:
    case JointType::kContinuous:
      mb->setupRevolute(i - 1, m, inertia, parent, parent_to_this, axis, offset_a.getOrigin(),
                        -offset_b.getOrigin(), true);
      break;
    case JointType::kPrismatic:
      mb->setupPrismatic(i - 1, m, inertia, parent, parent_to_this, axis, offset_a.getOrigin(),
                         -offset_b.getOrigin(), true);
      break;
  }
  const double inf = std::numeric_limits<double>::infinity();
  info.lower = info.type == JointType::kContinuous ? -inf : (j.limits ? j.limits->lower : 0.0);
  info.upper = info.type == JointType::kContinuous ? inf : (j.limits ? j.limits->upper : 0.0);
  info.effort = j.limits ? j.limits->effort : 0.0;
  info.velocity = j.limits ? j.limits->velocity : 0.0;
  info.damping = j.dynamics ? j.dynamics->damping : 0.0;
  if (info.moves() && (info.effort <= 0 || info.velocity <= 0)) {
    throw fileError(
        path, 0,
        "joint '" + j.name + "': a moving joint needs <limit effort> and <limit velocity> above 0");
  }
  return info;
}

// Link i's collider, in the world: its shapes, or (a link without geometry) a sphere that
// collides with nothing, because Bullet ignores motors on links without a collider.
btMultiBodyLinkCollider* addCollider(btMultiBody* mb, int i, const urdf::Link& link,
                                     const Pose& com, const UrdfFile& urdf, const WorldSettings& s,
                                     btMultiBodyDynamicsWorld& world, BulletStorage& storage) {
  btCollisionShape* shape = linkShape(link, com, urdf, s, storage);
  const bool real = shape != nullptr;
  if (!real) {
    shape = new btSphereShape(btScalar(0.001));
    storage.shapes.emplace_back(shape);
  }
  auto* collider = new btMultiBodyLinkCollider(mb, i - 1);
  storage.objects.emplace_back(collider);
  collider->setCollisionShape(shape);
  // Links without <contact> get lateral friction 1: Bullet multiplies the two coefficients of a
  // contact, so against such a link (a finger pad, the table) the object's own coefficient is
  // the one that acts.
  collider->setFriction(1.0);
  const auto contact = urdf.contacts.find(link.name);
  if (contact != urdf.contacts.end()) {
    const LinkContact& c = contact->second;
    if (c.lateral >= 0) collider->setFriction(btScalar(c.lateral));
    if (c.rolling >= 0) collider->setRollingFriction(btScalar(c.rolling));
    if (c.spinning >= 0) collider->setSpinningFriction(btScalar(c.spinning));
  }
  if (s.friction_anchors)
    collider->setCollisionFlags(collider->getCollisionFlags() |
                                btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  const int group = real ? int(btBroadphaseProxy::DefaultFilter) : 0;
  const int mask = real ? int(btBroadphaseProxy::AllFilter) : 0;
  world.addCollisionObject(collider, group, mask);
  if (i == 0) {
    mb->setBaseCollider(collider);
  } else {
    mb->getLink(i - 1).m_collider = collider;
  }
  return collider;
}

// The multibody of n links with its base at `base_pose`, kept in `storage`.
btMultiBody* newMultiBody(int n, const LinkMasses& lm, bool fixed_base, const Pose& base_pose,
                          BulletStorage& storage) {
  auto* mb = new btMultiBody(n, btScalar(lm.masses[0]), toBt(lm.moments[0]), fixed_base, false);
  storage.multibodies.emplace_back(mb);
  mb->setBaseWorldTransform(toBt(base_pose * lm.com[0]));
  mb->setLinearDamping(0);  // no artificial damping: losses come from contacts and joints
  mb->setAngularDamping(0);
  // Links of one body do not collide with each other (Bullet's default is on; PyBullet's off):
  // the URDFs' neighbouring phalanges and arm links touch by design. The planner checks the
  // robot against itself with its own checker.
  mb->setHasSelfCollision(false);
  return mb;
}

}  // namespace

void buildMultiBody(const UrdfFile& urdf, const Pose& base_pose, bool fixed_base,
                    const std::map<std::string, double>& locked, const WorldSettings& s,
                    btMultiBodyDynamicsWorld& world, BulletStorage& storage, Body& body) {
  std::vector<urdf::LinkConstSharedPtr> order;
  depthFirst(urdf.model->getRoot(), order);
  const int n = static_cast<int>(order.size()) - 1;

  LinkMasses lm{std::vector<Pose>(order.size()), std::vector<Eigen::Vector3d>(order.size()),
                std::vector<double>(order.size())};
  std::vector<Pose>& com = lm.com;
  for (std::size_t i = 0; i < order.size(); ++i) {
    principalInertia(*order[i], urdf.path, com[i], lm.moments[i], lm.masses[i]);
    body.link_index_[order[i]->name] = static_cast<int>(i) - 1;
    body.link_names_.push_back(order[i]->name);
  }
  if (!fixed_base && !(order[0]->inertial && order[0]->inertial->mass > 0)) {
    throw fileError(urdf.path, 0,
                    "link '" + order[0]->name + "' is the free base but has no positive mass");
  }

  btMultiBody* mb = newMultiBody(n, lm, fixed_base, base_pose, storage);

  for (int i = 1; i <= n; ++i) {
    const urdf::Link& link = *order[static_cast<std::size_t>(i)];
    const int parent = body.link_index_.at(link.parent_joint->parent_link_name);
    const Joint info = setupJoint(mb, i, link, parent, lm, locked, urdf.path);
    body.joint_index_[info.name] = body.joints_.size();
    body.joints_.push_back(info);
  }
  for (const auto& [name, q] : locked)
    if (!body.joint_index_.count(name))
      throw fileError(urdf.path, 0, "no joint '" + name + "' to lock");
  mb->finalizeMultiDof();

  for (int i = 0; i <= n; ++i)
    body.colliders_.push_back(addCollider(mb, i, *order[static_cast<std::size_t>(i)],
                                          com[static_cast<std::size_t>(i)], urdf, s, world,
                                          storage));
  world.addMultiBody(mb);
  body.multibody_ = mb;
  body.com_in_link_ = com;

  for (const Joint& j : body.joints_) {
    if (j.moves() && j.damping > 0) {
      auto* motor = new JointVelocityMotor(mb, j.link, s.response_reuse_tolerance);
      storage.constraints.emplace_back(motor);
      world.addMultiBodyConstraint(motor);
      body.damping_.push_back({&j, motor});
    }
    if (j.type != JointType::kRevolute && j.type != JointType::kPrismatic) continue;
    auto* limit = new JointLimit(mb, j.link, j.lower, j.upper, s.response_reuse_tolerance);
    storage.constraints.emplace_back(limit);
    world.addMultiBodyConstraint(limit);
  }
  btAlignedObjectArray<btQuaternion> rotations;
  btAlignedObjectArray<btVector3> origins;
  mb->forwardKinematics(rotations, origins);
  mb->updateCollisionObjectWorldTransforms(rotations, origins);
}

}  // namespace orangesim::sim::internal
