#include "plan/collision.h"

#include <limits>
#include <map>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "core/error.h"
#include "sim/body.h"
#include "sim/bullet_convert.h"

namespace orangesim::plan {
namespace {

using sim::internal::toBt;
using sim::internal::toEigen;

// A link of the robot's tree: where it hangs and how its joint moves it.
struct LinkNode {
  std::string name;
  int parent = -1;  // node index; -1 for the root
  Pose origin = Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  enum class Kind { kFixed, kRevolute, kPrismatic } kind = Kind::kFixed;
  std::string joint;
  double value = 0;  // the snapshot's joint position
};

// A convex piece of a collider: compounds are flattened, so that distances come from GJK on
// convex pairs. (Bullet's own dispatch reports box-box and compound contacts only once they
// overlap, which leaves no room for a margin.)
struct Part {
  const btConvexShape* shape;
  btTransform local;  // collider frame -> part frame
};

std::vector<Part> convexParts(const btCollisionShape* shape, const std::string& owner) {
  std::vector<Part> parts;
  btTransform id;
  id.setIdentity();
  if (shape->isCompound()) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    for (int i = 0; i < compound->getNumChildShapes(); ++i)
      for (Part p : convexParts(compound->getChildShape(i), owner)) {
        p.local = compound->getChildTransform(i) * p.local;
        parts.push_back(p);
      }
  } else if (shape->isConvex()) {
    parts.push_back({static_cast<const btConvexShape*>(shape), id});
  } else {
    throw Error("collision check: " + owner + " has a non-convex shape (" + shape->getName() +
                "), which planning cannot check");
  }
  return parts;
}

// A collider: its convex parts and, per check, their world poses and boxes.
struct Solid {
  std::string name;                // for reports
  int node = -1;                   // robot node, -1 for an obstacle
  std::string body;                // an obstacle's body
  Pose offset = Pose::Identity();  // robot: link frame -> collider frame; obstacle: world pose
  std::vector<Part> parts;
  std::vector<btTransform> at;  // world pose of each part
  std::vector<btVector3> low, high;

  void place(const btTransform& collider, double grow) {
    at.resize(parts.size());
    low.resize(parts.size());
    high.resize(parts.size());
    const btScalar pad = btScalar(grow);
    const btVector3 g{pad, pad, pad};
    for (std::size_t i = 0; i < parts.size(); ++i) {
      at[i] = collider * parts[i].local;
      parts[i].shape->getAabb(at[i], low[i], high[i]);
      low[i] -= g;
      high[i] += g;
    }
  }
};

bool boxesOverlap(const btVector3& la, const btVector3& ha, const btVector3& lb,
                  const btVector3& hb) {
  return la.x() <= hb.x() && lb.x() <= ha.x() && la.y() <= hb.y() && lb.y() <= ha.y() &&
         la.z() <= hb.z() && lb.z() <= ha.z();
}

// The smallest GJK distance between two solids' parts whose boxes overlap (m; negative when
// they interpenetrate); +inf when no boxes overlap.
double distance(const Solid& a, const Solid& b) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    for (std::size_t j = 0; j < b.parts.size(); ++j) {
      if (!boxesOverlap(a.low[i], a.high[i], b.low[j], b.high[j])) continue;
      btVoronoiSimplexSolver simplex;
      btGjkEpaPenetrationDepthSolver penetration;
      btGjkPairDetector gjk(a.parts[i].shape, b.parts[j].shape, &simplex, &penetration);
      btGjkPairDetector::ClosestPointInput in;
      in.m_transformA = a.at[i];
      in.m_transformB = b.at[j];
      btPointCollector out;
      gjk.getClosestPoints(in, out, nullptr);
      if (out.m_hasResult) best = std::min(best, double(out.m_distance));
    }
  return best;
}

}  // namespace

struct CollisionChecker::Impl {
  CollisionOptions options;
  std::vector<LinkNode> nodes;
  std::map<std::string, int> node_of;
  Pose root_pose;

  std::vector<std::unique_ptr<btCollisionShape>> own_shapes;
  std::vector<Solid> robot;                       // the robot's colliders, by node order
  std::vector<Solid> obstacles;                   // placed once
  std::set<std::pair<int, int>> adjacent;         // node pairs, smaller first
  std::set<std::pair<int, std::string>> allowed;  // robot node, obstacle body

  // The nodes a chain's joints move, and for each node the last of them above it (-1: none).
  // Two links with the same label keep their snapshot distance whatever the chain does.
  struct ChainNodes {
    std::vector<int> joint_nodes, label;
  };
  mutable std::map<std::vector<std::string>, ChainNodes> chain_nodes;  // by joint names

  const ChainNodes& nodesOf(const KinematicChain& chain) const {
    std::vector<std::string> key;
    for (const ChainJoint& j : chain.joints()) key.push_back(j.name);
    auto it = chain_nodes.find(key);
    if (it != chain_nodes.end()) return it->second;
    ChainNodes c;
    c.label.assign(nodes.size(), -1);
    for (const std::string& name : key) {
      const auto n = node_of_joint.find(name);
      if (n == node_of_joint.end())
        throw Error("collision check: the robot has no joint '" + name + "'");
      c.joint_nodes.push_back(n->second);
      c.label[std::size_t(n->second)] = n->second;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)  // parents come before their children
      if (c.label[i] < 0 && nodes[i].parent >= 0)
        c.label[i] = c.label[std::size_t(nodes[i].parent)];
    return chain_nodes.emplace(key, c).first->second;
  }

  std::vector<Pose> poses(const KinematicChain* chain, const JointVector* q) const {
    std::vector<double> values(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) values[i] = nodes[i].value;
    if (chain) {
      const ChainNodes& c = nodesOf(*chain);
      for (int k = 0; k < chain->dof(); ++k)
        values[std::size_t(c.joint_nodes[std::size_t(k)])] = (*q)[k];
    }
    std::vector<Pose> out(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const LinkNode& n = nodes[i];
      if (n.parent < 0) {
        out[i] = root_pose;
        continue;
      }
      Pose motion = Pose::Identity();
      if (n.kind == LinkNode::Kind::kRevolute) motion.rotate(Eigen::AngleAxisd(values[i], n.axis));
      if (n.kind == LinkNode::Kind::kPrismatic) motion.translate(values[i] * n.axis);
      out[i] = out[std::size_t(n.parent)] * n.origin * motion;
    }
    return out;
  }

  // Self-collision skips links that cannot help touching: the two sides of a joint, counted
  // across fixed joints (a tool frame and the arm's last link are one rigid part), and pairs that
  // already touch in the snapshot (the robot stands in it; a shoulder seated in the torso).
  void excludeNeighbours() {
    std::vector<int> rigid(nodes.size());  // the node a link moves with
    for (std::size_t i = 0; i < nodes.size(); ++i)
      rigid[i] = nodes[i].parent >= 0 && nodes[i].kind == LinkNode::Kind::kFixed
                     ? rigid[std::size_t(nodes[i].parent)]
                     : int(i);
    auto moving_parent = [&](int i) {
      const int p = nodes[std::size_t(rigid[std::size_t(i)])].parent;
      return p < 0 ? -1 : rigid[std::size_t(p)];
    };
    for (const Solid& a : robot)
      for (const Solid& b : robot) {
        if (a.node >= b.node) continue;
        const int ra = rigid[std::size_t(a.node)], rb = rigid[std::size_t(b.node)];
        if (ra == rb || moving_parent(a.node) == rb || moving_parent(b.node) == ra)
          adjacent.insert({a.node, b.node});
      }
    const std::vector<Pose> now = poses(nullptr, nullptr);
    Collision c;
    while (!check(now, &c, /*self_only=*/true)) {
      snapshot_contacts.push_back(c);
      adjacent.insert(
          {std::min(node_of.at(c.a), node_of.at(c.b)), std::max(node_of.at(c.a), node_of.at(c.b))});
    }
  }

  // `label`, when given, skips the self pairs that the chain cannot move relative to each other
  // (ChainNodes): their distance is the snapshot's, which the snapshot contacts account for.
  bool check(const std::vector<Pose>& link_poses, Collision* why, bool self_only = false,
             const std::vector<int>* label = nullptr) {
    const double grow = options.margin / 2;  // two boxes grown by half the margin each
    for (Solid& r : robot) r.place(toBt(link_poses[std::size_t(r.node)] * r.offset), grow);
    for (std::size_t i = 0; i < robot.size(); ++i) {
      const Solid& a = robot[i];
      for (std::size_t j = i + 1; j < robot.size(); ++j) {
        const Solid& b = robot[j];
        if (adjacent.count({a.node, b.node})) continue;
        if (label && (*label)[std::size_t(a.node)] == (*label)[std::size_t(b.node)]) continue;
        const double d = distance(a, b);
        if (d < options.margin) return report(why, a.name, b.name, d);
      }
      if (self_only) continue;
      for (const Solid& o : obstacles) {
        if (allowed.count({a.node, o.body})) continue;
        const double d = distance(a, o);
        if (d < options.margin) return report(why, a.name, o.name, d);
      }
    }
    return true;
  }

  static bool report(Collision* why, const std::string& a, const std::string& b, double d) {
    if (why) *why = {a, b, d};
    return false;
  }

  void readTree(const sim::Body& body);
  void addRobotColliders(const sim::Body& body, const std::string& robot);
  void addObstacles(const sim::World& world, const sim::Body* robot);

  std::map<std::string, int> node_of_joint;
  std::vector<std::string> names;            // of the nodes
  std::vector<Collision> snapshot_contacts;  // self-contacts of the snapshot, left out
};

// The robot's tree, in Bullet's link order (root first, every parent before its children).
void CollisionChecker::Impl::readTree(const sim::Body& body) {
  Impl& m = *this;
  const urdf::ModelInterface& model = *body.urdf().model;
  const std::vector<std::string>& names = body.linkNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    LinkNode n;
    n.name = names[i];
    m.node_of[n.name] = int(i);
    const urdf::LinkConstSharedPtr link = model.getLink(n.name);
    if (i > 0 && link && link->parent_joint) {
      const urdf::Joint& j = *link->parent_joint;
      n.parent = m.node_of.at(j.parent_link_name);
      n.origin = toEigen(j.parent_to_joint_origin_transform);
      n.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
      if (n.axis.norm() > 0) n.axis.normalize();
      n.joint = j.name;
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
        n.kind = LinkNode::Kind::kRevolute;
      } else if (j.type == urdf::Joint::PRISMATIC) {
        n.kind = LinkNode::Kind::kPrismatic;
      }
      if (n.kind != LinkNode::Kind::kFixed) {
        n.value = body.jointPosition(j.name);
        m.node_of_joint[j.name] = int(i);
      }
    }
    m.nodes.push_back(n);
    m.names.push_back(n.name);
  }
}

// The robot's colliders, sharing the world's shapes.
void CollisionChecker::Impl::addRobotColliders(const sim::Body& body, const std::string& robot) {
  Impl& m = *this;
  const urdf::ModelInterface& model = *body.urdf().model;
  m.root_pose = body.linkPose(-1);
  const std::vector<Pose> now = m.poses(nullptr, nullptr);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const btMultiBodyLinkCollider* c = body.collider(int(i) - 1);
    const urdf::LinkConstSharedPtr link = model.getLink(m.nodes[i].name);
    // A link without <collision> (a camera frame) has a placeholder collider in the world.
    if (!c || !c->getCollisionShape() || !link || link->collision_array.empty()) continue;
    Solid r;
    r.name = m.nodes[i].name;
    r.node = int(i);
    r.offset = now[i].inverse() * toEigen(c->getWorldTransform());
    r.parts = convexParts(c->getCollisionShape(), robot + "/" + r.name);
    m.robot.push_back(std::move(r));
  }
}

// Everything else in the world: the other bodies' links and the static boxes.
void CollisionChecker::Impl::addObstacles(const sim::World& world, const sim::Body* robot) {
  Impl& m = *this;
  auto addObstacle = [&](const std::string& body_name, const std::string& link,
                         const btCollisionShape* shape, const btTransform& pose) {
    Solid o;
    o.body = body_name;
    o.name = link.empty() ? body_name : body_name + "/" + link;
    o.parts = convexParts(shape, o.name);
    o.place(pose, m.options.margin / 2);
    m.obstacles.push_back(std::move(o));
  };
  for (const auto& b : world.bodies()) {
    if (b.get() == robot) continue;
    for (std::size_t i = 0; i < b->linkNames().size(); ++i) {
      const btMultiBodyLinkCollider* c = b->collider(int(i) - 1);
      if (!c || !c->getCollisionShape()) continue;
      addObstacle(b->name(), b->linkNames().size() > 1 ? b->linkNames()[i] : "",
                  c->getCollisionShape(), c->getWorldTransform());
    }
  }
  for (const sim::World::StaticBox& box : world.staticBoxes()) {
    const Eigen::Vector3d half = box.size / 2;
    m.own_shapes.push_back(std::make_unique<btBoxShape>(
        btVector3(btScalar(half.x()), btScalar(half.y()), btScalar(half.z()))));
    m.own_shapes.back()->setMargin(0.001);  // Bullet's 4 cm default is more than a thin box
    addObstacle(box.name, "", m.own_shapes.back().get(), toBt(box.pose));
  }
}

CollisionChecker::CollisionChecker(const sim::World& world, const std::string& robot,
                                   const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!(options.margin >= 0 && options.margin <= 0.02))
    throw Error("collision check: the margin must be within 0 to 0.02 m, not " +
                std::to_string(options.margin));
  m.options = options;
  const sim::Body* body = nullptr;
  for (const auto& b : world.bodies())
    if (b->name() == robot) body = b.get();
  if (!body) throw Error("collision check: no body '" + robot + "' in the world");
  m.readTree(*body);
  m.addRobotColliders(*body, robot);
  m.excludeNeighbours();
  m.addObstacles(world, body);
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isFree(const KinematicChain& chain, const JointVector& q,
                              Collision* why) const {
  chain.requireJointCount(q);
  return impl_->check(impl_->poses(&chain, &q), why, false, &impl_->nodesOf(chain).label);
}

bool CollisionChecker::isFree(Collision* why) const {
  return impl_->check(impl_->poses(nullptr, nullptr), why);
}

void CollisionChecker::allowContact(const std::string& robot_link, const std::string& body,
                                    bool allow) {
  const auto it = impl_->node_of.find(robot_link);
  if (it == impl_->node_of.end())
    throw Error("collision check: the robot has no link '" + robot_link + "'");
  if (allow) {
    impl_->allowed.insert({it->second, body});
  } else {
    impl_->allowed.erase({it->second, body});
  }
}

std::vector<Pose> CollisionChecker::linkPoses(const KinematicChain& chain,
                                              const JointVector& q) const {
  chain.requireJointCount(q);
  return impl_->poses(&chain, &q);
}

const std::vector<std::string>& CollisionChecker::linkNames() const { return impl_->names; }

const std::vector<Collision>& CollisionChecker::snapshotContacts() const {
  return impl_->snapshot_contacts;
}

}  // namespace orangesim::plan
