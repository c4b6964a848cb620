#include "app/frame_capture.h"

#include "app/cli_suggest.h"
#include "app/command.h"
#include "app/lighting_options.h"
#include "app/png_frame_sink.h"
#include "app/render_inputs.h"

#include "render/frame_view.h"
#include "render/gl_context.h"
#include "render/pass_outputs.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

#include <algorithm>
#include <optional>

namespace flythrough {

struct FrameCapture::Parts {
  std::shared_ptr<const Scene> scene;
  RendererOptions options;
  int width = 0, height = 0, samples = 0;
  // Destroyed in reverse order: the GL objects before their context.
  std::unique_ptr<GlContext> context;
  std::optional<SceneRenderer> renderer;
  std::optional<RenderTarget> target;
  std::optional<PassTarget> geometry;   // made on the first geometry request
  std::optional<SceneRenderer> linear;  // linear_output: made on the first linear request
  std::optional<PassTarget> linear_target;
  bool posed = false;  // a pose was given to the renderers since the rest pose
  std::vector<std::uint8_t> rgba;
};

namespace {

tl::unexpected<CaptureError> bad_input(const Error& error) { return tl::unexpected(CaptureError{error, 2}); }
tl::unexpected<CaptureError> runtime(const Error& error) { return tl::unexpected(CaptureError{error, 1}); }

// A `flythrough render` command line with only the camera options, as run_cli builds it.
struct CameraCommand {
  CLI::App app{"flythrough: camera fly-throughs of glTF scenes along exact arc-length paths", "flythrough"};
  CLI::App* sub = nullptr;
  CameraArguments arguments;
  CameraCommand() {
    app.formatter(std::make_shared<HelpFormatter>());
    sub = app.add_subcommand("render", "Render options of the Python module's Renderer (docs/python.md)");
    sub->formatter(std::make_shared<UsageLine>("flythrough.Renderer(scene, **options)"));
    add_camera_options(sub, arguments, CameraOptionsFor::Render);
  }
};

}  // namespace

tl::expected<CameraArguments, CaptureError> parse_camera_options(const std::vector<std::string>& options) {
  CameraCommand command;
  std::vector<std::string> args{"flythrough", "render"};
  args.insert(args.end(), options.begin(), options.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    command.app.parse(int(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return bad_input({"", "", misuse_message(command.app, e)});
  }
  return command.arguments;
}

std::string camera_options_help() {
  CameraCommand command;
  return command.sub->help();
}

tl::expected<std::unique_ptr<FrameCapture>, CaptureError> FrameCapture::create(std::shared_ptr<const Scene> scene,
                                                                               const CameraArguments& arguments,
                                                                               const std::string& backend) {
  CameraArguments own = arguments;
  own.inputs.clear();  // the scene is given; no file is classified here
  own.camera.clear();
  auto checked = check_camera_arguments(own, CameraOptionsFor::Render);
  if (!checked) return bad_input(checked.error());
  auto lighting = resolve_lighting(own.lighting, checked->background, "");
  if (!lighting) return bad_input(lighting.error());
  auto parts = std::make_unique<Parts>();
  parts->scene = std::move(scene);
  parts->options = renderer_options(own, *checked, *lighting);
  parts->width = checked->size.width;
  parts->height = checked->size.height;
  OffscreenContextOptions context_options;
  context_options.backend = backend;
  auto context = create_offscreen_context(context_options);
  if (!context) return runtime(context.error());
  parts->context = std::move(*context);
  auto renderer = SceneRenderer::create(*parts->context, *parts->scene, parts->options);
  if (!renderer) return runtime(renderer.error());
  parts->renderer.emplace(std::move(*renderer));
  auto target = RenderTarget::create(*parts->context, frame_target(parts->width, parts->height, own.samples));
  if (!target) return runtime(target.error());
  parts->target.emplace(std::move(*target));
  parts->samples = own.samples;
  parts->rgba.resize(parts->target->frame_bytes());
  parts->context->release_current();
  return std::unique_ptr<FrameCapture>(new FrameCapture(std::move(parts)));
}

FrameCapture::FrameCapture(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}

FrameCapture::~FrameCapture() {
  if (!parts_) return;
  // The GL objects first, in reverse order of making, while their context lives.
  parts_->linear_target.reset();
  parts_->linear.reset();
  parts_->geometry.reset();
  parts_->target.reset();
  parts_->renderer.reset();
  parts_->context.reset();
}

int FrameCapture::width() const { return parts_->width; }
int FrameCapture::height() const { return parts_->height; }
int FrameCapture::samples() const { return parts_->target->samples(); }
bool FrameCapture::transparent() const { return parts_->options.transparent; }

std::string FrameCapture::renderer_string() {
  std::string text = parts_->context->renderer_string() + " via " + std::string(parts_->context->backend());
  parts_->context->release_current();
  return text;
}

Status FrameCapture::draw(const CaptureRequest& request, CapturedFrame& out) {
  if (Status current = parts_->context->make_current(); !current) return current;
  Status drawn = draw_current(request, out);
  parts_->context->release_current();
  return drawn;
}

Status FrameCapture::draw_current(const CaptureRequest& request, CapturedFrame& out) {
  Parts& p = *parts_;
  if (request.linear && !p.linear) {
    RendererOptions linear = p.options;
    linear.linear_output = true;  // as `render --format exr` makes its renderer
    auto renderer = SceneRenderer::create(*p.context, *p.scene, linear);
    if (!renderer) return fail(renderer.error());
    p.linear.emplace(std::move(*renderer));
    auto target = PassTarget::create(*p.context, {p.width, p.height, p.samples, true, false});
    if (!target) return fail(target.error());
    p.linear_target.emplace(std::move(*target));
  }
  if (request.geometry && !p.geometry) {
    auto target = PassTarget::create(*p.context, {p.width, p.height, p.samples, false, true});
    if (!target) return fail(target.error());
    p.geometry.emplace(std::move(*target));
  }
  // A request without a pose draws the rest pose, whatever an earlier request posed.
  if (request.pose != nullptr || p.posed) {
    const ScenePose rest;
    const ScenePose& pose = request.pose != nullptr ? *request.pose : rest;
    p.renderer->set_pose(pose);
    if (p.linear) p.linear->set_pose(pose);
    p.posed = request.pose != nullptr;
  }
  if (request.color) {
    if (Status s = p.renderer->draw(*p.target, request.camera); !s) return s;
    if (!p.target->start_readback() || !p.target->finish_readback(p.rgba))
      return fail("", "", "reading back the frame failed");
    out.color = to_output_image(p.rgba, p.width, p.height, p.options.transparent);
  }
  if (request.linear) {
    if (Status s = p.linear_target->draw(*p.linear, request.camera); !s) return s;
    PassFrame frame;
    if (Status s = p.linear_target->read(frame); !s) return s;
    out.linear = std::move(frame.color);
  }
  if (request.geometry) {
    if (Status s = p.geometry->draw(*p.renderer, request.camera); !s) return s;
    PassFrame frame;
    if (Status s = p.geometry->read(frame); !s) return s;
    out.depth = float_channels(frame.normal_depth, 3, 1);
    out.normal = float_channels(frame.normal_depth, 0, 3);
    out.id.resize(frame.object.pixels.size());
    std::transform(frame.object.pixels.begin(), frame.object.pixels.end(), out.id.begin(),
                   [](float v) { return std::uint16_t(std::clamp(v, 0.0f, 65535.0f)); });
  }
  return {};
}

}  // namespace flythrough
