#include "render/framebuffer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <string>

#include "core/error.h"

namespace orangesim::render {

namespace {

unsigned renderbuffer(GLenum format, int width, int height, GLenum attachment) {
  GLuint r = 0;
  glGenRenderbuffers(1, &r);
  glBindRenderbuffer(GL_RENDERBUFFER, r);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, r);
  return r;
}

// GL reads rows bottom-up; images here are top-down.
template <typename T>
void flipRows(std::vector<T>& pixels, int width, int height, int channels) {
  const std::size_t row = std::size_t(width) * std::size_t(channels);
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(pixels.begin() + std::ptrdiff_t(row * std::size_t(y)),
                     pixels.begin() + std::ptrdiff_t(row * std::size_t(y + 1)),
                     pixels.begin() + std::ptrdiff_t(row * std::size_t(height - 1 - y)));
  }
}

}  // namespace

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  GLint largest = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &largest);
  if (width < 1 || height < 1 || width > largest || height > largest) {
    throw Error("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1.." + std::to_string(largest) + " pixels a side");
  }
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  colour_ = renderbuffer(GL_RGBA8, width, height, GL_COLOR_ATTACHMENT0);
  ids_ = renderbuffer(GL_R32UI, width, height, GL_COLOR_ATTACHMENT1);
  depth_ = renderbuffer(GL_DEPTH_COMPONENT32F, width, height, GL_DEPTH_ATTACHMENT);
  const GLenum targets[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, targets);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("render: the framebuffer is incomplete (GL status " + std::to_string(status) + ")");
}

Framebuffer::~Framebuffer() {
  const GLuint buffers[] = {colour_, ids_, depth_};
  glDeleteRenderbuffers(3, buffers);
  glDeleteFramebuffers(1, &framebuffer_);
}

void Framebuffer::bindAndClear(const float rgba[4], std::uint32_t id) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  glClearBufferfv(GL_COLOR, 0, rgba);
  const GLuint ids[4] = {id, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 1, ids);
  glDepthMask(GL_TRUE);
  const GLfloat far_plane = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_plane);
}

std::vector<std::uint8_t> Framebuffer::readRgb() const {
  std::vector<std::uint8_t> out(std::size_t(width_) * std::size_t(height_) * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  flipRows(out, width_, height_, 3);
  return out;
}

std::vector<std::uint32_t> Framebuffer::readIds() const {
  std::vector<std::uint32_t> out(std::size_t(width_) * std::size_t(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_UNSIGNED_INT, out.data());
  flipRows(out, width_, height_, 1);
  return out;
}

std::vector<float> Framebuffer::readDepth() const {
  std::vector<float> out(std::size_t(width_) * std::size_t(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
  flipRows(out, width_, height_, 1);
  return out;
}

}  // namespace orangesim::render
