// settle bench render: milliseconds per 1280x720 snapshot of a ~20,000-triangle scene on OSMesa. Context creation
// (with shader compilation) and the first frame (which uploads the meshes) are reported apart from the median of
// the frames after it, which is what a batch of snapshots or a viewer pays per picture.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands/bench_render.h"
#include "settle/io/mesh_io.h"
#include "settle/render/gl/renderer.h"
#include "settle/render/scene_builder.h"
#include "settle/shapes.h"

namespace settle::app {
namespace {

struct BenchRenderOptions {
  std::string object, area, context = "osmesa";
  int width = 1280, height = 720, frames = 20, samples = 4;
  bool json = false;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void runBenchRender(const BenchRenderOptions& o) {
  using Clock = std::chrono::steady_clock;
  render::SceneContent content;
  std::string source;
  if (!o.object.empty()) {
    content.object = render::PlacedMesh{std::make_shared<const Mesh>(loadMesh(o.object)), Pose::Identity()};
    if (!o.area.empty())
      content.area = render::PlacedMesh{std::make_shared<const Mesh>(loadMesh(o.area)), Pose::Identity()};
    source = o.object + (o.area.empty() ? "" : " in " + o.area);
  } else {  // generated: a 16,128-triangle sphere on a 3,200-triangle plane
    Mesh sphere = makeSphere(0.05, 64, 128);
    content.object = render::PlacedMesh{std::make_shared<const Mesh>(std::move(sphere)),
                                        Pose(Eigen::Translation3d(0, 0, 0.05))};
    content.area = render::PlacedMesh{std::make_shared<const Mesh>(makePlane(0.2, 0.0, 40)), Pose::Identity()};
    source = "generated sphere on a plane";
  }
  size_t triangles = content.object->mesh->triangles.size() + (content.area ? content.area->mesh->triangles.size() : 0);
  const render::DrawList list = render::buildDrawList(content);
  const render::Camera camera =
      render::frameCamera(list.bounds(), render::CameraView::Iso, double(o.width) / o.height);

  const auto t0 = Clock::now();
  const auto context = render::createContext(o.context, {o.width, o.height, false, "settle bench"});
  render::Renderer renderer(*context);
  const double context_ms = msSince(t0);
  const render::RenderOptions ro{o.width, o.height, o.samples};
  const auto t1 = Clock::now();
  renderer.render(list, camera, ro);
  const double first_ms = msSince(t1);
  std::vector<double> frames;
  for (int i = 0; i < o.frames; ++i) {
    const auto t = Clock::now();
    renderer.render(list, camera, ro);  // includes the read-back, as a snapshot does
    frames.push_back(msSince(t));
  }
  std::sort(frames.begin(), frames.end());
  const double median = frames.empty() ? 0 : frames[frames.size() / 2];
  const nlohmann::json result = {
      {"schema", "settle.bench.render/1"}, {"context", o.context}, {"gl", renderer.description()},
      {"cores", std::thread::hardware_concurrency()}, {"scene", source}, {"triangles", triangles},
      {"width", o.width}, {"height", o.height}, {"samples", o.samples}, {"context_ms", context_ms},
      {"first_frame_ms", first_ms}, {"frames", o.frames}, {"median_ms", median},
      {"min_ms", frames.empty() ? 0 : frames.front()}, {"max_ms", frames.empty() ? 0 : frames.back()}};
  if (o.json) {
    std::printf("%s\n", result.dump(2).c_str());
    return;
  }
  std::printf("bench render: %s, %zu triangles, %dx%d, %d samples\n", source.c_str(), triangles, o.width, o.height,
              o.samples);
  std::printf("  %s, %u cores\n", renderer.description().c_str(), std::thread::hardware_concurrency());
  std::printf("  context + shaders   %8.1f ms\n", context_ms);
  std::printf("  first frame         %8.1f ms (uploads the meshes)\n", first_ms);
  std::printf("  median of %3d       %8.1f ms per frame (min %.1f, max %.1f)\n", o.frames, median,
              frames.empty() ? 0 : frames.front(), frames.empty() ? 0 : frames.back());
}

}  // namespace

void addBenchRenderCommand(CLI::App& bench) {
  auto o = std::make_shared<BenchRenderOptions>();
  CLI::App* cmd = bench.add_subcommand("render", "Milliseconds per headless snapshot (OSMesa) of a ~20k-triangle scene");
  cmd->add_option("--object", o->object, "object mesh (default: a generated 16k-triangle sphere)");
  cmd->add_option("--area", o->area, "area mesh (default: a generated 3.2k-triangle plane)");
  cmd->add_option("--frames", o->frames, "frames timed after the first")->check(CLI::Range(1, 10000));
  cmd->add_option("--width", o->width, "image width")->check(CLI::Range(1, 8192));
  cmd->add_option("--height", o->height, "image height")->check(CLI::Range(1, 8192));
  cmd->add_option("--samples", o->samples, "multisampling (0 for none)")->check(CLI::Range(0, 16));
  cmd->add_option("--context", o->context, "osmesa or glfw");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o] { runBenchRender(*o); });
}

}  // namespace settle::app
