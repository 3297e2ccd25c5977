// Offscreen rendering speed (OSMesa, llvmpipe on CPU): frames per second at 640 x 480 of the
// fast and quality presets, bare and with an episode's overlays, and with PNG encoding.
// Targets (issue 7, a 2-core machine): fast >= 60 fps, quality >= 12 fps.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "furrow/sim/episode_render.h"
#include "furrow/sim/model.h"
#include "furrow/sim/render.h"

namespace {

using furrow::sim::RenderQuality;

constexpr int kWidth = 640, kHeight = 480;  // [px]
constexpr int kFrames = 50;

struct Digging {
  furrow::sim::ModelPtr model = furrow::sim::load_model(std::string(FURROW_MODEL_DIR) + "/scenes/digging.xml");
  std::vector<furrow::sim::StateFrame> frames;
  furrow::sim::EpisodeOverlay overlay;
  Digging() {
    furrow::sim::DataPtr d = furrow::sim::make_data(model);
    furrow::sim::reset_to_keyframe(model, d.get(), "home");
    const std::vector<double> home(d->qpos, d->qpos + model->nq);
    for (int k = 0; k < kFrames; ++k) {  // arm_1 and arm_2 sweeping
      furrow::sim::StateFrame f{0.1 * k, home};
      f.qpos[1] += 0.02 * k;
      f.qpos[2] += 0.01 * k;
      frames.push_back(f);
    }
    // a 2 m tool path at 100 Hz (about 200 capsules per polyline after thinning), twice
    const int n = 1000;
    overlay.plan.names = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    overlay.plan.t.resize(n);
    overlay.plan.values.resize(n, 7);
    for (int k = 0; k < n; ++k) {
      const double s = k / (n - 1.0);
      overlay.plan.t(k) = 0.01 * k;
      overlay.plan.values.row(k) << 0.3 + 0.4 * s, -0.6 + 0.5 * std::sin(6.0 * s), 0.6 + 0.3 * s, 1, 0, 0, 0;
    }
    overlay.demo = overlay.plan;
    overlay.demo.values.col(2).array() -= 0.05;
    overlay.segment_end = {n / 2, n - 1};
    overlay.segment_names = {"a", "b"};
    overlay.target = Eigen::Vector3d(0.56, -0.3, 0.5);
    overlay.workspace.min = Eigen::Vector3d(-0.1, -0.8, 0.35);
    overlay.workspace.max = Eigen::Vector3d(0.85, 0.25, 1.1);
    overlay.title = "digging | proposed-2 | target 12 (0.560, -0.300, 0.500)";
    overlay.reason = "collision";
    overlay.detail = "arm_6_link against bed at t = 3.2 s";
  }
};

Digging& scene() {
  static Digging s;
  return s;
}

void BM_RenderBare(benchmark::State& state) {
  const auto quality = static_cast<RenderQuality>(state.range(0));
  Digging& s = scene();
  furrow::sim::OffscreenRenderer r(s.model, kWidth, kHeight, quality);
  furrow::sim::DataPtr d = furrow::sim::make_data(s.model);
  int k = 0;
  for (auto _ : state) {
    std::copy(s.frames[k].qpos.begin(), s.frames[k].qpos.end(), d->qpos);
    mj_forward(s.model.get(), d.get());
    benchmark::DoNotOptimize(r.render(d.get(), "front").pixels.data());
    k = (k + 1) % kFrames;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(to_string(quality) + " 640x480, frames/s = items_per_second");
}
BENCHMARK(BM_RenderBare)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderEpisodeFrame(benchmark::State& state) {
  const auto quality = static_cast<RenderQuality>(state.range(0));
  Digging& s = scene();
  furrow::sim::EpisodeRenderer r(s.model, kWidth, kHeight, quality);
  r.set_episode(s.overlay, s.frames);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.frame(k, "front").pixels.data());
    k = (k + 1) % kFrames;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(to_string(quality) + " 640x480 with overlays and text, frames/s = items_per_second");
}
BENCHMARK(BM_RenderEpisodeFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderEpisodeFramePng(benchmark::State& state) {
  Digging& s = scene();
  furrow::sim::EpisodeRenderer r(s.model, kWidth, kHeight, RenderQuality::kFast);
  r.set_episode(s.overlay, s.frames);
  const std::string path = "/tmp/furrow_bench_render_frame.png";
  int k = 0;
  for (auto _ : state) {
    furrow::sim::write_png(path, r.frame(k, "front"));
    k = (k + 1) % kFrames;
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("fast 640x480, overlays, PNG written, frames/s = items_per_second");
}
BENCHMARK(BM_RenderEpisodeFramePng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
