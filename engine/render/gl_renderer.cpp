#include "render/gl_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/errors.h"

namespace blaberus::render {

struct Renderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;
  ~Impl() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

namespace {

void colour(const Rgb& c, float alpha = 1.0f) { glColor4f(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, alpha); }

void load(GLenum mode, const Eigen::Matrix4d& m) {
  glMatrixMode(mode);
  glLoadMatrixd(m.data());  // Eigen is column-major, as OpenGL wants
}

void setup_lights() {
  const GLfloat ambient[] = {0.30f, 0.30f, 0.32f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  // Directional lights in world coordinates (set while the view matrix is loaded).
  const GLfloat key_dir[] = {0.45f, -0.55f, 1.0f, 0.0f}, key[] = {0.72f, 0.72f, 0.70f, 1.0f}, spec[] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat fill_dir[] = {-0.6f, 0.5f, 0.35f, 0.0f}, fill[] = {0.28f, 0.29f, 0.32f, 1.0f}, none[] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, key_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat mat_spec[] = {0.25f, 0.25f, 0.25f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

void draw_mesh(const DrawItem& it) {
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  const Eigen::Matrix4d w = it.world.matrix();
  glMultMatrixd(w.data());
  glColor3f(it.colour[0], it.colour[1], it.colour[2]);
  glVertexPointer(3, GL_FLOAT, 0, it.mesh->vertices.data());
  glNormalPointer(GL_FLOAT, 0, it.mesh->normals.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * it.mesh->triangles.size()), GL_UNSIGNED_INT, it.mesh->triangles.data());
  glPopMatrix();
}

void draw_ground(const Scene& s, const FrameOptions& o, int ss) {
  const double step = o.ground.grid.si;
  const Eigen::AlignedBox3d box = s.ground_box ? *s.ground_box : s.frame_box();
  const Eigen::Vector3d c = box.center();
  // Grid lines at whole multiples of the spacing, so an inch line is an inch line in every frame.
  // At least one and a half robot diagonals, so the ground fills preset views to the edges.
  const double ext = std::max(o.ground.extent.si, 1.5 * box.diagonal().norm());
  const double x0 = std::floor((c.x() - ext) / step) * step, x1 = std::ceil((c.x() + ext) / step) * step;
  const double y0 = std::floor((c.y() - ext) / step) * step, y1 = std::ceil((c.y() + ext) / step) * step;
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  colour(o.palette.ground);
  glBegin(GL_QUADS);
  glVertex3d(x0, y0, 0);
  glVertex3d(x1, y0, 0);
  glVertex3d(x1, y1, 0);
  glVertex3d(x0, y1, 0);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  for (int major = 0; major < 2; ++major) {
    glLineWidth(static_cast<float>(major ? 2 * ss : ss));
    colour(major ? o.palette.grid_major : o.palette.grid_minor);
    glBegin(GL_LINES);
    auto is_major = [&](double v) {
      const long k = std::lround(v / step);
      return k % o.ground.major_every == 0;
    };
    for (double x = x0; x <= x1 + 0.5 * step; x += step)
      if (is_major(x) == (major == 1)) {
        glVertex3d(x, y0, 0);
        glVertex3d(x, y1, 0);
      }
    for (double y = y0; y <= y1 + 0.5 * step; y += step)
      if (is_major(y) == (major == 1)) {
        glVertex3d(x0, y, 0);
        glVertex3d(x1, y, 0);
      }
    glEnd();
  }
}

void draw_overlays(const Scene& s, const FrameOptions& o, int ss) {
  const auto& ov = s.overlays;
  constexpr double lift = 0.0006;  // above the ground and its grid
  if (ov.support_polygon.size() >= 3) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    colour(o.palette.support, 0.35f);
    glBegin(GL_POLYGON);
    for (const auto& p : ov.support_polygon) glVertex3d(p.x(), p.y(), lift);
    glEnd();
    glDisable(GL_BLEND);
    colour(o.palette.support);
    glLineWidth(static_cast<float>(2 * ss));
    glBegin(GL_LINE_LOOP);
    for (const auto& p : ov.support_polygon) glVertex3d(p.x(), p.y(), 1.5 * lift);
    glEnd();
  }
  colour(o.palette.contact);
  const double r = 0.0254 * 0.6;
  for (const auto& c : ov.contacts) {
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(c.x(), c.y(), 2 * lift);
    for (int i = 0; i <= 24; ++i) {
      const double a = 2 * std::numbers::pi * i / 24;
      glVertex3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), 2 * lift);
    }
    glEnd();
  }
  glLineWidth(static_cast<float>(2 * ss));
  for (std::size_t l = 0; l < ov.traces.size(); ++l) {
    const auto c = leg_colour(l);
    glColor3f(c[0], c[1], c[2]);
    glBegin(GL_LINE_STRIP);
    for (const auto& p : ov.traces[l]) glVertex3d(p.x(), p.y(), p.z());
    glEnd();
  }
}

}  // namespace

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Image Renderer::render(const Scene& scene, const Camera& camera, const FrameOptions& opt) {
  const int ss = std::max(1, opt.supersample);
  const int w = opt.width * ss, h = opt.height * ss;
  if (!impl_->ctx) {
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,          OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS,   0,                    OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
    impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->ctx) throw RunError("cannot create an OSMesa OpenGL context (is libosmesa6 installed?)");
  }
  // Mesa's software rasteriser draws at most 16384 pixels on a side.
  constexpr int kMaxSide = 16384;
  if (w > kMaxSide || h > kMaxSide)
    throw InputError(SourceLoc{}, "render", "image of " + std::to_string(w) + " x " + std::to_string(h) +
                                                " pixels (with supersampling) is larger than OSMesa's 16384 x 16384",
                     "use a smaller width, height or supersample");
  impl_->buffer.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w, h))
    throw RunError("cannot bind the OSMesa context to a " + std::to_string(w) + " x " + std::to_string(h) + " buffer");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image

  glViewport(0, 0, w, h);
  const auto& bg = opt.palette.background;
  glClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // mirrored (left) legs reverse the winding
  glShadeModel(GL_SMOOTH);
  glEnable(GL_NORMALIZE);   // mesh unit scales would otherwise scale the normals
  load(GL_PROJECTION, camera.projection(static_cast<double>(w) / h));
  load(GL_MODELVIEW, camera.view());

  glDisable(GL_LIGHTING);
  if (opt.ground.show) draw_ground(scene, opt, ss);
  setup_lights();
  glEnable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const auto& it : scene.robot.items) draw_mesh(it);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LIGHTING);
  draw_overlays(scene, opt, ss);
  glFinish();

  Image big(w, h);
  std::copy(impl_->buffer.begin(), impl_->buffer.end(), big.rgba.begin());
  for (std::size_t i = 3; i < big.rgba.size(); i += 4) big.rgba[i] = 255;
  Image out = downsample(big, ss);
  if (!scene.overlays.label.empty()) draw_text(out, scene.overlays.label, 0.02 * out.width, 0.02 * out.width + 0.045 * out.height, std::max(10.0, 0.045 * out.height));
  return out;
}

}  // namespace blaberus::render
