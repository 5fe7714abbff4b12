#include "plan/kinematics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "core/error.h"
#include "core/rng.h"
#include "sim/bullet_convert.h"

namespace orangesim::plan {
namespace {

// The motion of one joint at position `x` in its own frame.
Pose jointMotion(const ChainJoint& j, double x) {
  Pose m = Pose::Identity();
  if (j.prismatic) {
    m.translate(x * j.axis);
  } else {
    m.rotate(Eigen::AngleAxisd(x, j.axis));
  }
  return m;
}

Error chainError(const sim::UrdfFile& urdf, const std::string& message) {
  return Error(urdf.path + ": " + message);
}

}  // namespace

KinematicChain KinematicChain::fromUrdf(const sim::UrdfFile& urdf, const std::string& root,
                                        const std::string& tip) {
  if (!urdf.model->getLink(root)) throw chainError(urdf, "no link '" + root + "'");
  urdf::LinkConstSharedPtr link = urdf.model->getLink(tip);
  if (!link) throw chainError(urdf, "no link '" + tip + "'");
  std::vector<urdf::JointConstSharedPtr> path;  // tip first
  while (link->name != root) {
    if (!link->parent_joint)
      throw chainError(urdf, "link '" + tip + "' does not hang below '" + root + "'");
    path.push_back(link->parent_joint);
    link = urdf.model->getLink(link->parent_joint->parent_link_name);
  }
  KinematicChain chain;
  chain.root_ = root;
  chain.tip_ = tip;
  // Fixed joints are folded into the origin of the next moving joint, or into the tip offset.
  Pose pending = Pose::Identity();
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const Pose origin = sim::internal::toEigen(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::PRISMATIC)
      throw chainError(urdf, "joint '" + joint.name +
                                 "' is neither fixed, revolute nor prismatic (planning needs "
                                 "bounded joints)");
    if (!joint.limits) throw chainError(urdf, "joint '" + joint.name + "' has no <limit>");
    ChainJoint j;
    j.name = joint.name;
    j.origin = pending * origin;
    j.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
    j.prismatic = joint.type == urdf::Joint::PRISMATIC;
    j.lower = joint.limits->lower;
    j.upper = joint.limits->upper;
    j.velocity = joint.limits->velocity;
    chain.joints_.push_back(j);
    pending = Pose::Identity();
  }
  chain.tip_offset_ = pending;
  return chain;
}

JointVector KinematicChain::lowerLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[std::size_t(i)].lower;
  return v;
}

JointVector KinematicChain::upperLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[std::size_t(i)].upper;
  return v;
}

bool KinematicChain::withinLimits(const JointVector& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    const ChainJoint& j = joints_[std::size_t(i)];
    if (!(q[i] >= j.lower - tolerance && q[i] <= j.upper + tolerance)) return false;
  }
  return true;
}

void KinematicChain::requireJointCount(const JointVector& q) const {
  if (q.size() != dof())
    throw Error("kinematics: " + std::to_string(q.size()) + " joint values for a chain of " +
                std::to_string(dof()) + " from " + root_ + " to " + tip_);
}

Pose KinematicChain::forward(const JointVector& q) const {
  requireJointCount(q);
  Pose t = Pose::Identity();
  for (int i = 0; i < dof(); ++i) {
    const ChainJoint& j = joints_[std::size_t(i)];
    t = t * j.origin * jointMotion(j, q[i]);
  }
  return t * tip_offset_;
}

Jacobian KinematicChain::jacobian(const JointVector& q, Pose* tip_pose) const {
  requireJointCount(q);
  std::vector<Eigen::Vector3d> axes, origins;
  Pose t = Pose::Identity();
  for (int i = 0; i < dof(); ++i) {
    const ChainJoint& j = joints_[std::size_t(i)];
    t = t * j.origin;  // the joint's frame; its motion leaves its axis where it is
    axes.push_back(t.linear() * j.axis);
    origins.push_back(t.translation());
    t = t * jointMotion(j, q[i]);
  }
  t = t * tip_offset_;
  Jacobian jac(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d& a = axes[std::size_t(i)];
    if (joints_[std::size_t(i)].prismatic) {
      jac.col(i) << a, Eigen::Vector3d::Zero();
    } else {
      jac.col(i) << a.cross(t.translation() - origins[std::size_t(i)]), a;
    }
  }
  if (tip_pose) *tip_pose = t;
  return jac;
}

Eigen::Matrix<double, 6, 1> poseError(const Pose& pose, const Pose& target) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd turn(target.linear() * pose.linear().transpose());
  e << target.translation() - pose.translation(), turn.angle() * turn.axis();
  return e;
}

IkResult solveIk(const KinematicChain& chain, const Pose& target, const JointVector& start,
                 const IkOptions& o) {
  chain.requireJointCount(start);
  const JointVector lower = chain.lowerLimits(), upper = chain.upperLimits();
  Rng rng = streamRng(o.seed, 0);
  IkResult result;
  result.best_position_error = result.best_angle_error = 1e300;
  double best_score = 1e300;
  const double lambda2 = o.damping * o.damping;
  bool any_converged = false;
  for (int attempt = 0; attempt <= o.restarts; ++attempt) {
    if (o.give_up_after > 0 && attempt >= o.give_up_after && !any_converged) break;
    ++result.starts;
    JointVector q(chain.dof());
    if (attempt == 0) {
      q = start.cwiseMax(lower).cwiseMin(upper);
    } else {
      for (int i = 0; i < chain.dof(); ++i) q[i] = uniform(rng, lower[i], upper[i]);
    }
    for (int step = 0; step < o.iterations; ++step) {
      Pose tip;
      const Jacobian j = chain.jacobian(q, &tip);
      const Eigen::Matrix<double, 6, 1> e = poseError(tip, target);
      const double dp = e.head<3>().norm(), da = e.tail<3>().norm();
      // Errors are compared as metres, a radian weighing 0.1 m (a hand's size).
      const double score = dp + 0.1 * da;
      if (score < best_score) {
        best_score = score;
        result.best_position_error = dp;
        result.best_angle_error = da;
      }
      if (dp <= o.position_tolerance && da <= o.angle_tolerance) {
        any_converged = true;
        bool is_new = true;
        for (const JointVector& s : result.solutions)
          is_new &= (s - q).cwiseAbs().maxCoeff() >= o.distinct;
        if (is_new && (!o.accept || o.accept(q))) result.solutions.push_back(q);
        break;
      }
      // Damped least squares; steps are capped so that a far target is approached, not jumped.
      const Eigen::Matrix<double, 6, 6> jjt =
          j * j.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::Matrix<double, 6, 1> err = e;
      if (dp > 0.1) err.head<3>() *= 0.1 / dp;
      if (da > 0.5) err.tail<3>() *= 0.5 / da;
      const JointVector dq = j.transpose() * jjt.ldlt().solve(err);
      q = (q + dq).cwiseMax(lower).cwiseMin(upper);
    }
    if (int(result.solutions.size()) >= o.max_solutions) break;
  }
  return result;
}

}  // namespace orangesim::plan
