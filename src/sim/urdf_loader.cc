#include "sim/urdf_loader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "core/error.h"
#include "core/text_file.h"
#include "sim/bullet_convert.h"

namespace orangesim::sim {
namespace fs = std::filesystem;
namespace {

// Collects urdfdom's messages (it reports errors through console_bridge, not exceptions) so the
// reason can go into the one-line error instead of scattered stderr lines.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

std::string trimmedMessage(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

std::string resolveMeshPath(const std::string& filename, const std::string& dir) {
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    // package://NAME/rest -> rest, relative to the URDF's folder (the robots/ layout).
    const auto slash = f.find('/', 10);
    f = slash == std::string::npos ? "" : f.substr(slash + 1);
  }
  const fs::path p(f);
  return (p.is_absolute() ? p : fs::path(dir) / p).lexically_normal().string();
}

namespace {

void checkMeshes(const urdf::ModelInterface& model, const std::string& origin, UrdfFile& out) {
  const fs::path dir = fs::path(origin).parent_path();
  for (const auto& [name, link] : model.links_) {
    std::vector<urdf::GeometrySharedPtr> geometries;
    for (const auto& c : link->collision_array) geometries.push_back(c->geometry);
    for (const auto& v : link->visual_array) geometries.push_back(v->geometry);
    for (const auto& g : geometries) {
      if (!g || g->type != urdf::Geometry::MESH) continue;
      const auto& mesh = static_cast<const urdf::Mesh&>(*g);
      const std::string resolved = resolveMeshPath(mesh.filename, dir.string());
      // The error_code overload: a name the file system refuses (too long, say) is "not found"
      // too, not an exception from std::filesystem (a fuzzer found that one).
      std::error_code ec;
      if (!fs::is_regular_file(resolved, ec)) {
        throw fileError(origin, 0,
                        "link '" + name + "': mesh '" + mesh.filename + "' not found (looked for " +
                            resolved + (ec ? ": " + ec.message() : std::string()) + ")");
      }
      out.mesh_paths[mesh.filename] = resolved;
    }
  }
}

void checkMasses(const urdf::ModelInterface& model, const std::string& origin) {
  for (const auto& [name, joint] : model.joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;
    const auto link = model.getLink(joint->child_link_name);
    if (!link || !link->inertial || !(link->inertial->mass > 0)) {
      throw fileError(origin, 0,
                      "link '" + joint->child_link_name + "' moves (joint '" + name +
                          "') but has no positive mass in <inertial>");
    }
  }
}

// urdfdom skips <contact>; read it from the XML. Values must be finite and non-negative.
void readContacts(const std::string& xml, const std::string& origin, UrdfFile& out) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS) return;  // urdfdom already accepted it
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  for (auto* link = robot ? robot->FirstChildElement("link") : nullptr; link;
       link = link->NextSiblingElement("link")) {
    const tinyxml2::XMLElement* c = link->FirstChildElement("contact");
    if (!c) continue;
    const std::string name = link->Attribute("name") ? link->Attribute("name") : "";
    LinkContact lc;
    const std::pair<const char*, double*> fields[] = {{"lateral_friction", &lc.lateral},
                                                      {"rolling_friction", &lc.rolling},
                                                      {"spinning_friction", &lc.spinning}};
    for (const auto& [tag, value] : fields) {
      const tinyxml2::XMLElement* e = c->FirstChildElement(tag);
      if (!e) continue;
      if (e->QueryDoubleAttribute("value", value) != tinyxml2::XML_SUCCESS ||
          !std::isfinite(*value) || *value < 0) {
        throw fileError(origin, e->GetLineNum(),
                        "link '" + name + "': <" + tag + "> needs a non-negative value");
      }
    }
    out.contacts[name] = lc;
  }
}

}  // namespace

UrdfFile parseUrdf(const std::string& xml, const std::string& origin) {
  UrdfFile out;
  out.path = origin;
  {
    // Malformed XML first, with the line tinyxml2 stopped at (urdfdom's message has none).
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS)
      throw fileError(origin, doc.ErrorLineNum(),
                      std::string("not valid XML (") + doc.ErrorName() + ")");
  }
  {
    static std::mutex mutex;  // console_bridge's handler is process-wide
    std::lock_guard<std::mutex> lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    out.model = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    if (!out.model) {
      throw fileError(
          origin, 0,
          "not a valid URDF: " + (handler.errors.empty() ? std::string("urdfdom gave no reason")
                                                         : trimmedMessage(handler.errors)));
    }
  }
  readContacts(xml, origin, out);
  checkMasses(*out.model, origin);
  checkMeshes(*out.model, origin, out);
  return out;
}

Pose fixedTransform(const UrdfFile& urdf, const std::string& from, const std::string& to) {
  Pose t = Pose::Identity();
  urdf::LinkConstSharedPtr link = urdf.model->getLink(to);
  if (!link) throw fileError(urdf.path, 0, "no link '" + to + "'");
  while (link->name != from) {
    const auto& joint = link->parent_joint;
    if (!joint)
      throw fileError(urdf.path, 0, "link '" + to + "' does not hang below '" + from + "'");
    if (joint->type != urdf::Joint::FIXED) {
      throw fileError(
          urdf.path, 0,
          "joint '" + joint->name + "' between '" + from + "' and '" + to + "' is not fixed");
    }
    t = internal::toEigen(joint->parent_to_joint_origin_transform) * t;
    link = urdf.model->getLink(joint->parent_link_name);
  }
  return t;
}

UrdfFile loadUrdf(const std::string& path) { return parseUrdf(readTextFile(path, "URDF"), path); }

}  // namespace orangesim::sim
