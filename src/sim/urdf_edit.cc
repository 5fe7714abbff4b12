#include "sim/urdf_edit.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "core/error.h"
#include "core/text_file.h"
#include "sim/urdf_loader.h"

namespace orangesim::sim {
namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

Eigen::Vector3d readTriple(const XMLElement* e, const char* attr, const Eigen::Vector3d& fallback) {
  const char* text = e ? e->Attribute(attr) : nullptr;
  if (!text) return fallback;
  std::istringstream in(text);
  Eigen::Vector3d v;
  if (!(in >> v.x() >> v.y() >> v.z())) throw Error(fmt::format("'{}' is not three numbers", text));
  return v;
}

void writeTriple(XMLElement* e, const char* attr, const Eigen::Vector3d& v) {
  e->SetAttribute(attr, fmt::format("{} {} {}", v.x(), v.y(), v.z()).c_str());
}

void scaleNumber(XMLElement* e, const char* attr, double factor) {
  if (!e || !e->Attribute(attr)) return;
  e->SetAttribute(attr, fmt::format("{}", e->DoubleAttribute(attr) * factor).c_str());
}

void scaleOrigin(XMLElement* parent, const Eigen::Vector3d& factors) {
  XMLElement* origin = parent->FirstChildElement("origin");
  if (!origin) return;
  writeTriple(origin, "xyz",
              readTriple(origin, "xyz", Eigen::Vector3d::Zero()).cwiseProduct(factors));
}

// The <visual> and <collision> elements of a link.
std::vector<XMLElement*> shapesOf(XMLElement* link) {
  std::vector<XMLElement*> out;
  for (const char* tag : {"visual", "collision"})
    for (XMLElement* e = link->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
      out.push_back(e);
  return out;
}

XMLElement* geometryChild(XMLElement* shape, const char* kind) {
  XMLElement* g = shape->FirstChildElement("geometry");
  return g ? g->FirstChildElement(kind) : nullptr;
}

}  // namespace

struct UrdfEditor::Impl {
  std::string origin;
  tinyxml2::XMLDocument doc;
  XMLElement* robot = nullptr;

  Error error(const std::string& message) const { return fileError(origin, 0, message); }

  XMLElement* find(const char* tag, const std::string& name) const {
    for (XMLElement* e = robot->FirstChildElement(tag); e; e = e->NextSiblingElement(tag))
      if (const char* n = e->Attribute("name"); n && name == n) return e;
    return nullptr;
  }
  XMLElement* link(const std::string& name) const {
    XMLElement* e = find("link", name);
    if (!e) throw error("no link '" + name + "' to change");
    return e;
  }
  XMLElement* joint(const std::string& name) const {
    XMLElement* e = find("joint", name);
    if (!e) throw error("no joint '" + name + "' to change");
    return e;
  }
  // The joints whose parent is `link`.
  std::vector<XMLElement*> childJoints(const std::string& link) const {
    std::vector<XMLElement*> out;
    for (XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const XMLElement* p = j->FirstChildElement("parent");
      if (p && p->Attribute("link") && link == p->Attribute("link")) out.push_back(j);
    }
    return out;
  }
  // The one box a link is made of (its collision box; every visual is a box too, unrotated and
  // centred like it); throws naming the link otherwise.
  XMLElement* oneBox(const std::string& name) const;
  void recomputeBoxInertia(XMLElement* link, const Eigen::Vector3d& size) const;
};

XMLElement* UrdfEditor::Impl::oneBox(const std::string& name) const {
  XMLElement* l = link(name);
  XMLElement* box = nullptr;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  int collisions = 0;
  for (XMLElement* shape : shapesOf(l)) {
    XMLElement* b = geometryChild(shape, "box");
    const XMLElement* o = shape->FirstChildElement("origin");
    if (!b || readTriple(o, "rpy", zero).norm() > 1e-12)
      throw error("link '" + name + "' is not one unrotated box (cannot resize or stretch it)");
    if (std::string(shape->Name()) == "collision") {
      ++collisions;
      box = b;
    }
  }
  if (collisions != 1) throw error("link '" + name + "' has not exactly one collision box");
  const XMLElement* inertial = l->FirstChildElement("inertial");
  const Eigen::Vector3d centre =
      readTriple(box->Parent()->Parent()->FirstChildElement("origin"), "xyz", zero);
  if (!inertial ||
      (readTriple(inertial->FirstChildElement("origin"), "xyz", zero) - centre).norm() > 1e-9)
    throw error("link '" + name + "': its centre of mass is not its box's centre");
  return box;
}

void UrdfEditor::Impl::recomputeBoxInertia(XMLElement* link, const Eigen::Vector3d& d) const {
  XMLElement* inertial = link->FirstChildElement("inertial");
  const double m = inertial->FirstChildElement("mass")->DoubleAttribute("value");
  XMLElement* i = inertial->FirstChildElement("inertia");
  if (!i) throw error("link '" + std::string(link->Attribute("name")) + "' has no <inertia>");
  const Eigen::Vector3d sq = d.cwiseProduct(d);
  const double diag[] = {m * (sq.y() + sq.z()) / 12, m * (sq.x() + sq.z()) / 12,
                         m * (sq.x() + sq.y()) / 12};
  const char* names[] = {"ixx", "iyy", "izz"};
  for (int k = 0; k < 3; ++k) i->SetAttribute(names[k], fmt::format("{}", diag[k]).c_str());
  for (const char* off : {"ixy", "ixz", "iyz"}) i->SetAttribute(off, "0");
}

UrdfEditor::UrdfEditor(const std::string& xml, const std::string& origin)
    : impl_(std::make_unique<Impl>()) {
  impl_->origin = origin;
  if (impl_->doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS)
    throw fileError(origin, impl_->doc.ErrorLineNum(),
                    std::string("not valid XML: ") + impl_->doc.ErrorStr());
  impl_->robot = impl_->doc.FirstChildElement("robot");
  if (!impl_->robot) throw fileError(origin, 0, "no <robot> element");
  const std::string folder = fs::path(origin).parent_path().string();
  for (XMLElement* l = impl_->robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    for (XMLElement* shape : shapesOf(l))
      if (XMLElement* mesh = geometryChild(shape, "mesh"); mesh && mesh->Attribute("filename"))
        mesh->SetAttribute("filename",
                           resolveMeshPath(mesh->Attribute("filename"), folder).c_str());
}

UrdfEditor UrdfEditor::fromFile(const std::string& path) {
  return UrdfEditor(readTextFile(path, "URDF"), path);
}

UrdfEditor::~UrdfEditor() = default;
UrdfEditor::UrdfEditor(UrdfEditor&&) noexcept = default;
UrdfEditor& UrdfEditor::operator=(UrdfEditor&&) noexcept = default;

std::string UrdfEditor::xml() const {
  tinyxml2::XMLPrinter printer;
  impl_->doc.Print(&printer);
  return printer.CStr();
}

void UrdfEditor::setRobotName(const std::string& name) {
  impl_->robot->SetAttribute("name", name.c_str());
}

void UrdfEditor::scaleLink(const std::string& name, double s) {
  if (!(s > 0) || !std::isfinite(s)) throw impl_->error(fmt::format("scale {} is not positive", s));
  XMLElement* l = impl_->link(name);
  if (s == 1.0) return;  // the numbers stay as written
  const Eigen::Vector3d all = Eigen::Vector3d::Constant(s);
  if (XMLElement* inertial = l->FirstChildElement("inertial")) {
    scaleOrigin(inertial, all);
    scaleNumber(inertial->FirstChildElement("mass"), "value", s * s * s);
    if (XMLElement* i = inertial->FirstChildElement("inertia"))
      for (const char* k : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        scaleNumber(i, k, std::pow(s, 5));
  }
  for (XMLElement* shape : shapesOf(l)) {
    scaleOrigin(shape, all);
    if (XMLElement* b = geometryChild(shape, "box"))
      writeTriple(b, "size", readTriple(b, "size", Eigen::Vector3d::Zero()) * s);
    scaleNumber(geometryChild(shape, "cylinder"), "radius", s);
    scaleNumber(geometryChild(shape, "cylinder"), "length", s);
    scaleNumber(geometryChild(shape, "sphere"), "radius", s);
    if (XMLElement* m = geometryChild(shape, "mesh"))
      writeTriple(m, "scale", readTriple(m, "scale", Eigen::Vector3d::Ones()) * s);
  }
  for (XMLElement* j : impl_->childJoints(name)) scaleOrigin(j, all);
}

void UrdfEditor::stretchLinkX(const std::string& name, double s) {
  if (!(s > 0) || !std::isfinite(s))
    throw impl_->error(fmt::format("stretch {} is not positive", s));
  XMLElement* box = impl_->oneBox(name);
  XMLElement* l = impl_->link(name);
  if (s == 1.0) return;
  const Eigen::Vector3d along_x(s, 1, 1);
  XMLElement* inertial = l->FirstChildElement("inertial");
  scaleOrigin(inertial, along_x);
  scaleNumber(inertial->FirstChildElement("mass"), "value", s);
  for (XMLElement* shape : shapesOf(l)) {
    scaleOrigin(shape, along_x);
    XMLElement* b = geometryChild(shape, "box");
    writeTriple(b, "size", readTriple(b, "size", Eigen::Vector3d::Zero()).cwiseProduct(along_x));
  }
  impl_->recomputeBoxInertia(l, readTriple(box, "size", Eigen::Vector3d::Zero()));
  for (XMLElement* j : impl_->childJoints(name)) scaleOrigin(j, along_x);
}

double UrdfEditor::boxSize(const std::string& name, int axis) const {
  if (axis < 0 || axis > 2) throw impl_->error(fmt::format("axis {} is not 0, 1 or 2", axis));
  return readTriple(impl_->oneBox(name), "size", Eigen::Vector3d::Zero())[axis];
}

double UrdfEditor::resizeBox(const std::string& name, int axis, double size) {
  if (!(size > 0) || !std::isfinite(size))
    throw impl_->error(fmt::format("link '{}': size {} is not positive", name, size));
  const double old = boxSize(name, axis);
  if (size == old) return old;
  XMLElement* l = impl_->link(name);
  scaleNumber(l->FirstChildElement("inertial")->FirstChildElement("mass"), "value", size / old);
  Eigen::Vector3d d;
  for (XMLElement* shape : shapesOf(l)) {
    XMLElement* b = geometryChild(shape, "box");
    d = readTriple(b, "size", Eigen::Vector3d::Zero());
    d[axis] = size;
    writeTriple(b, "size", d);
  }
  impl_->recomputeBoxInertia(l, d);
  return old;
}

void UrdfEditor::scaleJointOrigin(const std::string& joint, const Eigen::Vector3d& factors) {
  XMLElement* j = impl_->joint(joint);
  if (factors == Eigen::Vector3d::Ones()) return;
  scaleOrigin(j, factors);
}

void UrdfEditor::setJointUpper(const std::string& joint, double upper) {
  XMLElement* limit = impl_->joint(joint)->FirstChildElement("limit");
  if (!limit) throw impl_->error("joint '" + joint + "' has no <limit>");
  if (!std::isfinite(upper) || upper <= limit->DoubleAttribute("lower"))
    throw impl_->error(fmt::format("joint '{}': upper limit {} is not above its lower limit {}",
                                   joint, upper, limit->DoubleAttribute("lower")));
  limit->SetAttribute("upper", fmt::format("{}", upper).c_str());
}

void UrdfEditor::removeSubtree(const std::string& name) {
  XMLElement* top = impl_->link(name);
  std::vector<std::string> pending{name};
  std::set<std::string> below;
  while (!pending.empty()) {
    const std::string l = pending.back();
    pending.pop_back();
    below.insert(l);
    for (XMLElement* j : impl_->childJoints(l)) {
      const XMLElement* c = j->FirstChildElement("child");
      if (c && c->Attribute("link")) pending.push_back(c->Attribute("link"));
    }
  }
  auto in_subtree = [&](const XMLElement* e, const char* attr) {
    const char* n = e ? e->Attribute(attr) : nullptr;
    return n && below.count(n) > 0;
  };
  std::vector<XMLElement*> doomed;
  bool hangs = false;  // from a parent: the root cannot go
  for (XMLElement* j = impl_->robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const XMLElement* c = j->FirstChildElement("child");
    if (!in_subtree(c, "link")) continue;
    doomed.push_back(j);
    hangs |= name == c->Attribute("link");
  }
  if (!hangs) throw impl_->error("link '" + name + "' is the root; it cannot be removed");
  for (XMLElement* l = impl_->robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    if (l != top && in_subtree(l, "name")) doomed.push_back(l);
  doomed.push_back(top);
  for (XMLElement* e : doomed) impl_->robot->DeleteChild(e);
}

bool UrdfEditor::hasLink(const std::string& link) const {
  return impl_->find("link", link) != nullptr;
}
bool UrdfEditor::hasJoint(const std::string& joint) const {
  return impl_->find("joint", joint) != nullptr;
}

}  // namespace orangesim::sim
