// The OSMesa canvas: an OpenGL 3.3 core context rendering straight into our own memory. Edges are
// smoothed by the fragment shader's coverage, not by multisampling (draw_list.hpp says why).
#define GL_GLEXT_PROTOTYPES
// osmesa.h brings gl.h, which glext.h needs first
// clang-format off
#include <GL/osmesa.h>
#include <GL/glext.h>
// clang-format on

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmbox/render/canvas.hpp"

namespace swarmbox {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;  // pixels, y down
layout(location = 1) in vec4 params;    // the shape's parameters (draw_list.hpp)
layout(location = 2) in vec4 color;
layout(location = 3) in float shape;
uniform vec2 size;  // the image, in the list's units (device pixels / DrawList::device_scale)
out vec4 v_params;
out vec4 v_color;
flat out int v_shape;
void main() {
  gl_Position = vec4(position.x / size.x * 2.0 - 1.0, 1.0 - position.y / size.y * 2.0, 0.0, 1.0);
  v_params = params;
  v_color = color;
  v_shape = int(shape + 0.5);
}
)";

// Coverage of the pixel by its shape, from the distance [px] of the pixel centre to the edge.
const char* kFragmentShader = R"(#version 330 core
in vec4 v_params;
in vec4 v_color;
flat in int v_shape;
uniform sampler2D atlas;
uniform float scale;
out vec4 fragment;
// distances come in the list's units: the edge's soft pixel is a device pixel
float cover(float distance_inside) { return clamp(distance_inside * scale + 0.5, 0.0, 1.0); }
// viridis (matplotlib's values) at 9 evenly spaced points, linearly interpolated
const vec3 viridis_table[9] = vec3[9](vec3(0.267, 0.005, 0.329), vec3(0.279, 0.175, 0.483), vec3(0.230, 0.322, 0.546),
                                      vec3(0.173, 0.449, 0.558), vec3(0.128, 0.567, 0.551), vec3(0.134, 0.659, 0.518),
                                      vec3(0.267, 0.749, 0.441), vec3(0.478, 0.821, 0.318), vec3(0.993, 0.906, 0.144));
vec3 viridis(float t) {
  float x = clamp(t, 0.0, 1.0) * 8.0;
  int k = min(7, int(x));
  return mix(viridis_table[k], viridis_table[k + 1], x - float(k));
}
void main() {
  vec4 p = v_params;
  float coverage;
  if (v_shape == 0) {         // triangle: nearest of its three edges
    coverage = cover(min(p.x, min(p.y, p.z)));
  } else if (v_shape == 1) {  // text
    coverage = texture(atlas, p.xy).r;
  } else if (v_shape == 2) {  // ring or disc
    float r = length(p.xy);
    coverage = cover(p.z - r) * (p.w > 0.0 ? cover(r - p.w) : 1.0);
  } else if (v_shape == 3) {  // segment
    coverage = cover(p.z - abs(p.y)) * cover(min(p.x, p.w - p.x));
  } else {                    // colour map, banded when p.y > 0
    float t = clamp(p.x, 0.0, 1.0);
    if (p.y > 0.0) t = (min(floor(t * p.y), p.y - 1.0) + 0.5) / p.y;
    fragment = vec4(viridis(t), 1.0);
    return;
  }
  if (coverage <= 0.0) discard;
  fragment = vec4(v_color.rgb, v_color.a * coverage);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compilation failed: ") + log);
  }
  return shader;
}

class OsmesaCanvas final : public Canvas {
 public:
  OsmesaCanvas(int w, int h, const Font& font) : width_(w), height_(h), buffer_(static_cast<std::size_t>(w) * h * 4) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("cannot create an OpenGL 3.3 context with OSMesa (Debian: libosmesa6)");
    make_current();

    // one program, one vertex array, one buffer: a frame is one draw call
    program_ = glCreateProgram();
    glAttachShader(program_, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program_, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program_);
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, x)));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, p0)));
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, color)));
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, shape)));
    for (GLuint a = 0; a < 4; ++a) glEnableVertexAttribArray(a);

    // the font atlas, one channel
    glGenTextures(1, &atlas_);
    glBindTexture(GL_TEXTURE_2D, atlas_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlas_width(), font.atlas_height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 font.atlas().data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "atlas"), 0);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glViewport(0, 0, w, h);

    description_ = std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ", " +
                   reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", analytic anti-aliasing";
  }

  ~OsmesaCanvas() override { OSMesaDestroyContext(context_); }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override { return description_; }

  void render(const DrawList& list, Color bg, Image& out) override {
    make_current();
    const auto scale = static_cast<float>(list.device_scale());
    glUniform2f(glGetUniformLocation(program_, "size"), static_cast<float>(width_) / scale,
                static_cast<float>(height_) / scale);
    glUniform1f(glGetUniformLocation(program_, "scale"), scale);
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const auto& v = list.vertices();
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
    glFinish();  // OSMesa's buffer may hold stale pixels until the pipeline drains

    // OSMesa's first row is the bottom of the image
    out.width = width_;
    out.height = height_;
    out.rgba.resize(buffer_.size());
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y)
      std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row,
                  buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }

 private:
  void make_current() {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }

  int width_, height_;
  std::vector<std::uint8_t> buffer_;
  OSMesaContext context_ = nullptr;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, atlas_ = 0;
  std::string description_;
};

}  // namespace

std::unique_ptr<Canvas> make_canvas(int width, int height, const Font& font) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::runtime_error("canvas size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 16..8192 pixels");
  return std::make_unique<OsmesaCanvas>(width, height, font);
}

}  // namespace swarmbox
