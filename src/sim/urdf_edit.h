// sim: editing a URDF's XML to make a variant of a model at run time (longer phalanges, wider
// pads, a bigger object): scale or stretch a link's shapes with its mass and inertia, move joint
// origins, change a joint's limit, remove a subtree. The result is URDF text that loadUrdf reads
// and checks like a shipped file. An edit that changes nothing (a scale of 1, a box's own size)
// leaves the numbers as written, so that such a variant is the shipped model exactly. Units: m,
// kg.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

namespace orangesim::sim {

class UrdfEditor {
 public:
  // Parses `xml`; `origin` names it in messages and its folder resolves relative mesh paths.
  // Throws Error for XML that is not a <robot>.
  UrdfEditor(const std::string& xml, const std::string& origin);
  static UrdfEditor fromFile(const std::string& path);
  ~UrdfEditor();
  UrdfEditor(UrdfEditor&&) noexcept;
  UrdfEditor& operator=(UrdfEditor&&) noexcept;

  // The edited URDF. Every mesh filename is absolute (resolved against the origin's folder), so
  // the text can be written anywhere.
  std::string xml() const;
  void setRobotName(const std::string& name);

  // Scales link `link` uniformly by `s` about its frame, as if made of the same material: every
  // origin and shape (boxes, cylinders, spheres, meshes' scale), mass by s^3, inertia by s^5, and
  // the origins of the joints hanging from it.
  void scaleLink(const std::string& link, double s);
  // Stretches a link made of one box along its own x axis by `s`: the box's x size and the x of
  // every origin in it, the mass in proportion, the box's inertia about its centre again.
  void stretchLinkX(const std::string& link, double s);
  // Sets the size along `axis` (0, 1, 2: x, y, z) of a link made of one box to `size` about the
  // box's centre, the mass in proportion and the inertia again. Returns the old size.
  double resizeBox(const std::string& link, int axis, double size);
  // The size of a one-box link's box along `axis`.
  double boxSize(const std::string& link, int axis) const;

  // Multiplies joint `joint`'s origin, component by component.
  void scaleJointOrigin(const std::string& joint, const Eigen::Vector3d& factors);
  // Sets joint `joint`'s upper limit (rad or m).
  void setJointUpper(const std::string& joint, double upper);
  // Removes link `link`, every link below it and their joints.
  void removeSubtree(const std::string& link);

  bool hasLink(const std::string& link) const;
  bool hasJoint(const std::string& joint) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orangesim::sim
