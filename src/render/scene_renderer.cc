#include "render/scene_renderer.h"

#include <epoxy/gl.h>

#include "core/error.h"

namespace orangesim::render {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view_projection;
uniform mat3 normal_matrix;
out vec3 world_normal;
void main() {
  world_normal = normal_matrix * normal;
  gl_Position = view_projection * model * vec4(position, 1.0);
}
)";

// A head light: faces towards the camera are brightest, whichever way the mesh winds.
const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
uniform vec4 colour;
uniform uint id;
uniform vec3 light;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out uint out_id;
void main() {
  float lit = 0.35 + 0.65 * abs(dot(normalize(world_normal), light));
  out_colour = vec4(colour.rgb * lit, 1.0);
  out_id = id;
}
)";

// Throws with GL's log unless `object` (a shader or a program) reports `status` true.
void checkBuilt(GLuint object, GLenum status, void (*get_iv)(GLuint, GLenum, GLint*),
                void (*get_log)(GLuint, GLsizei, GLsizei*, GLchar*), const char* what) {
  GLint ok = 0;
  get_iv(object, status, &ok);
  if (ok) return;
  char log[2048] = {0};
  get_log(object, sizeof(log) - 1, nullptr, log);
  throw Error(std::string("render: ") + what + ": " + log);
}

unsigned compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  checkBuilt(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, "a shader does not compile");
  return s;
}

}  // namespace

// A triangle soup on the GPU: position and face normal per vertex.
struct SceneRenderer::Mesh {
  GLuint vao = 0, vbo = 0;
  GLsizei vertices = 0;
  explicit Mesh(const sim::TriangleMesh& m) {
    std::vector<float> data;
    data.reserve(m.triangles.size() * 18);
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d& a = m.vertices[std::size_t(t[0])];
      const Eigen::Vector3d& b = m.vertices[std::size_t(t[1])];
      const Eigen::Vector3d& c = m.vertices[std::size_t(t[2])];
      Eigen::Vector3d n = (b - a).cross(c - a);
      n = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
      for (const Eigen::Vector3d* p : {&a, &b, &c}) {
        data.insert(data.end(), {float(p->x()), float(p->y()), float(p->z()), float(n.x()),
                                 float(n.y()), float(n.z())});
      }
    }
    vertices = GLsizei(data.size() / 6);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }
  ~Mesh() {
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
};

SceneRenderer::SceneRenderer() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  checkBuilt(program_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog,
             "the shaders do not link");
  model_ = glGetUniformLocation(program_, "model");
  view_projection_ = glGetUniformLocation(program_, "view_projection");
  normal_matrix_ = glGetUniformLocation(program_, "normal_matrix");
  colour_ = glGetUniformLocation(program_, "colour");
  id_ = glGetUniformLocation(program_, "id");
  light_ = glGetUniformLocation(program_, "light");
  unit_box_ = std::make_shared<Mesh>(sim::boxMesh(Eigen::Vector3d::Ones()));
}

SceneRenderer::~SceneRenderer() {
  parts_.clear();
  unit_box_.reset();
  glDeleteProgram(program_);
}

const std::vector<SceneRenderer::Part>& SceneRenderer::partsOf(const sim::Body& body) {
  const std::string& key = body.urdf().path;
  auto it = parts_.find(key);
  if (it != parts_.end()) return it->second;
  std::vector<Part> parts;
  for (VisualPart& v : visualParts(body.urdf())) {
    auto mesh = std::make_shared<Mesh>(v.mesh);
    v.mesh = {};  // on the GPU now
    parts.push_back({std::move(v), std::move(mesh)});
  }
  return parts_.emplace(key, std::move(parts)).first->second;
}

void SceneRenderer::drawMesh(const Mesh& mesh, const Eigen::Matrix4d& world_from_mesh,
                             const Eigen::Vector4f& rgba, std::uint32_t id) {
  const Eigen::Matrix4f model = world_from_mesh.cast<float>();
  const Eigen::Matrix3f normal =
      world_from_mesh.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
  glUniformMatrix4fv(model_, 1, GL_FALSE, model.data());
  glUniformMatrix3fv(normal_matrix_, 1, GL_FALSE, normal.data());
  glUniform4fv(colour_, 1, rgba.data());
  glUniform1ui(id_, id);
  glBindVertexArray(mesh.vao);
  glDrawArrays(GL_TRIANGLES, 0, mesh.vertices);
}

void SceneRenderer::draw(const sim::World& world, const Camera& camera, const IdOf& id_of) {
  glUseProgram(program_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // user meshes may wind either way
  const Eigen::Matrix4f view_projection = camera.glProjection() * camera.glView();
  glUniformMatrix4fv(view_projection_, 1, GL_FALSE, view_projection.data());
  const Eigen::Vector3f light =
      (camera.worldFromOptical().rotation() * Eigen::Vector3d::UnitZ()).cast<float>();
  glUniform3fv(light_, 1, light.data());
  const auto& bodies = world.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::Body& body = *bodies[b];
    for (const Part& part : partsOf(body)) {
      const Pose pose = body.linkPose(part.visual.link) * part.visual.link_from_part;
      drawMesh(*part.mesh, pose.matrix(), part.visual.rgba, id_of(int(b), part.visual.link));
    }
  }
  const auto& boxes = world.staticBoxes();
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    Eigen::Matrix4d m = boxes[i].pose.matrix();
    m.topLeftCorner<3, 3>() *= boxes[i].size.asDiagonal();
    drawMesh(*unit_box_, m, boxes[i].rgba, id_of(int(bodies.size() + i), ""));
  }
  glBindVertexArray(0);
}

}  // namespace orangesim::render
