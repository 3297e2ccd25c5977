// Episode pictures: the recorded states with the plan, the demo, the target, the workspace box
// and the contacts drawn into the scene (episode_render.h).
#include <furrow/sim/episode_render.h>
#include <furrow/sim/model.h>
#include <furrow/sim/robot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "furrow/planner/format.h"

namespace furrow::sim {
namespace {

using Rgba = std::array<float, 4>;
constexpr Rgba kPlanColour{0.10f, 0.35f, 1.00f, 1.0f};
constexpr Rgba kOutsideColour{1.00f, 0.05f, 0.05f, 1.0f};
constexpr Rgba kDemoColour{1.00f, 0.55f, 0.00f, 1.0f};
constexpr Rgba kTargetColour{1.00f, 0.90f, 0.00f, 0.85f};
constexpr Rgba kBoxColour{1.00f, 1.00f, 1.00f, 0.55f};
constexpr Rgba kToolNowColour{0.10f, 0.35f, 1.00f, 0.8f};
constexpr Rgba kContactColour{1.00f, 0.00f, 0.00f, 0.75f};
constexpr Rgba kObjectColour{1.00f, 0.00f, 1.00f, 0.85f};
constexpr Rgba kFailColour{1.00f, 0.00f, 0.00f, 0.9f};

constexpr double kPlanWidth = 3.0;        // [px]
constexpr double kDemoWidth = 2.0;        // [px]
constexpr double kBoxWidth = 1.5;         // [px]
constexpr double kMissRadius = 0.003;     // [m]
constexpr double kTargetRadius = 0.015;   // [m]
constexpr double kExitRadius = 0.018;     // [m]
constexpr double kToolNowRadius = 0.012;  // [m]
constexpr double kContactRadius = 0.025;  // [m]
constexpr double kObjectRadius = 0.015;   // [m]
constexpr double kFailRadius = 0.035;     // [m]: the failing sample, larger than every other marker
constexpr int kContactSubsamples = 16;    // states tried between two frames to find a contact
constexpr int kSeparator = 4;             // [px] between contact-sheet tiles
constexpr int kSheetColumns = 4;

std::array<double, 3> arr(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

OverlayGeom sphere(const Eigen::Vector3d& c, double r, const Rgba& rgba) {
  OverlayGeom g;
  g.shape = OverlayGeom::Shape::kSphere;
  g.a = arr(c);
  g.radius = r;
  g.rgba = rgba;
  return g;
}

OverlayGeom segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Rgba& rgba,
                    OverlayGeom::Shape shape = OverlayGeom::Shape::kSegment) {
  OverlayGeom g;
  g.shape = shape;
  g.a = arr(a);
  g.b = arr(b);
  g.radius = r;
  g.rgba = rgba;
  return g;
}

Eigen::Vector3d position(const Trajectory& tr, int k) {
  return Eigen::Vector3d(tr.values(k, 0), tr.values(k, 1), tr.values(k, 2));
}

/// A polyline (GL lines, `width` px) thinned to one line per kPathStep; with a box, the parts outside it are red
/// and every outward crossing gets an exit marker.
void add_path(const Trajectory& tr, double width, const Rgba& colour, const Box* box,
              std::vector<OverlayGeom>& out) {
  if (tr.n_samples() < 2 || tr.values.cols() < 3) return;
  Eigen::Vector3d last = position(tr, 0);
  bool last_inside = !box || box->contains(last);
  for (int k = 1; k < tr.n_samples(); ++k) {
    const Eigen::Vector3d p = position(tr, k);
    const bool inside = !box || box->contains(p);
    if (box && last_inside && !inside) out.push_back(sphere(p, kExitRadius, kOutsideColour));
    if ((p - last).norm() >= kPathStep || inside != last_inside || k == tr.n_samples() - 1) {
      out.push_back(segment(last, p, width, inside && last_inside ? colour : kOutsideColour, OverlayGeom::Shape::kLine));
      last = p;
      last_inside = inside;
    }
  }
}

void add_box(const Box& box, std::vector<OverlayGeom>& out) {
  const Eigen::Vector3d& lo = box.min;
  const Eigen::Vector3d& hi = box.max;
  const auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if (!(i & bit)) out.push_back(segment(corner(i), corner(i | bit), kBoxWidth, kBoxColour, OverlayGeom::Shape::kLine));
    }
  }
}

/// Plan position at time t (linear between samples, clamped to the ends).
Eigen::Vector3d plan_at(const Trajectory& tr, double t) {
  const int n = tr.n_samples();
  if (t <= tr.t(0)) return position(tr, 0);
  if (t >= tr.t(n - 1)) return position(tr, n - 1);
  const auto* begin = tr.t.data();
  const int k = static_cast<int>(std::upper_bound(begin, begin + n, t) - begin);  // t(k-1) <= t < t(k)
  const double w = (t - tr.t(k - 1)) / (tr.t(k) - tr.t(k - 1));
  return (1.0 - w) * position(tr, k - 1) + w * position(tr, k);
}

/// Greedy word wrap at `width` characters.
std::string wrap(const std::string& text, std::size_t width) {
  std::string out, line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return out + line;
}

}  // namespace

std::vector<StateFrame> home_frames(const ModelPtr& model, double duration, double fps) {
  DataPtr d = make_data(model);
  if (mj_name2id(model.get(), mjOBJ_KEY, "home") >= 0) reset_to_keyframe(model, d.get(), "home");
  const std::vector<double> q(d->qpos, d->qpos + model->nq);
  std::vector<StateFrame> frames;
  const int n = fps > 0.0 && duration > 0.0 ? static_cast<int>(std::floor(duration * fps + 1e-9)) + 1 : 1;
  for (int k = 0; k < n; ++k) frames.push_back({fps > 0.0 ? k / fps : 0.0, q});
  return frames;
}

std::vector<StateFrame> plan_frames(const ModelPtr& model, const Eigen::VectorXd& t, const Eigen::MatrixXd& joints,
                                    int last_sample, double fps) {
  constexpr int kArmJoints = 8;  // torso, arm_1..7
  if (joints.rows() != t.size() || joints.cols() != kArmJoints || joints.rows() == 0) {
    throw furrow::Error("plan frames: expected n x 8 joints at n times, got " + std::to_string(joints.rows()) + " x " +
                        std::to_string(joints.cols()) + " at " + std::to_string(t.size()));
  }
  if (!(fps > 0.0)) throw furrow::Error("plan frames: expected fps > 0");
  const int last = std::clamp(last_sample, 0, static_cast<int>(t.size()) - 1);
  const RobotIndex robot = make_robot_index(model);
  const std::vector<StateFrame> home = home_frames(model, 0.0, fps);
  const auto state_at = [&](double when) {
    StateFrame f{when, home.front().qpos};
    const auto* begin = t.data();
    const int k = static_cast<int>(std::upper_bound(begin, begin + last + 1, when) - begin);  // t(k-1) <= when < t(k)
    Eigen::VectorXd q;
    if (k <= 0) q = joints.row(0).transpose();
    else if (k > last) q = joints.row(last).transpose();
    else {
      const double w = (when - t(k - 1)) / (t(k) - t(k - 1));
      q = (1.0 - w) * joints.row(k - 1).transpose() + w * joints.row(k).transpose();
    }
    for (int j = 0; j < kArmJoints; ++j) f.qpos[static_cast<std::size_t>(robot.joint_qpos_adr[static_cast<std::size_t>(j)])] = q(j);
    return f;
  };
  std::vector<StateFrame> frames;
  const double start = t(0), end = t(last);
  const int n = static_cast<int>(std::floor((end - start) * fps + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) frames.push_back(state_at(start + k / fps));
  if (frames.back().t < end - 1e-9) frames.push_back(state_at(end));  // the failing moment itself
  return frames;
}

double grey_variance(const RgbImage& image) {
  double sum = 0.0, sum_sq = 0.0;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  if (n == 0) return 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = (image.pixels[3 * i] + image.pixels[3 * i + 1] + image.pixels[3 * i + 2]) / 3.0;
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

std::vector<int> choose_keyframes(const std::vector<double>& frame_t, const std::vector<double>& must_t, int max_n) {
  const int n = static_cast<int>(frame_t.size());
  if (n == 0) return {};
  if (n <= max_n) {
    std::vector<int> all(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) all[static_cast<std::size_t>(k)] = k;
    return all;
  }
  const auto nearest = [&](double t) {
    const auto it = std::lower_bound(frame_t.begin(), frame_t.end(), t);
    if (it == frame_t.end()) return n - 1;
    const int k = static_cast<int>(it - frame_t.begin());
    return k > 0 && t - frame_t[static_cast<std::size_t>(k - 1)] < *it - t ? k - 1 : k;
  };
  std::set<int> chosen{0, n - 1};
  for (double t : must_t) chosen.insert(nearest(t));
  std::vector<int> out(chosen.begin(), chosen.end());
  if (static_cast<int>(out.size()) > max_n) {  // evenly spread subset, first and last kept
    std::vector<int> kept;
    for (int i = 0; i < max_n; ++i) {
      kept.push_back(out[static_cast<std::size_t>(std::lround(
          static_cast<double>(i) * static_cast<double>(out.size() - 1) / (max_n - 1)))]);
    }
    return kept;
  }
  while (static_cast<int>(chosen.size()) < max_n) {  // split the largest gap (earliest on ties)
    int best_gap = 0, best_at = 0;
    int previous = -1;
    for (int k : chosen) {
      if (previous >= 0 && k - previous > best_gap) {
        best_gap = k - previous;
        best_at = previous + (k - previous) / 2;
      }
      previous = k;
    }
    if (best_gap < 2) break;
    chosen.insert(best_at);
  }
  return std::vector<int>(chosen.begin(), chosen.end());
}

RgbImage compose_grid(const std::vector<RgbImage>& tiles, int columns, int separator, const RgbImage* banner) {
  if (tiles.empty()) throw furrow::Error("contact sheet: no tiles");
  const int tw = tiles.front().width, th = tiles.front().height;
  for (const RgbImage& t : tiles) {
    if (t.width != tw || t.height != th) throw furrow::Error("contact sheet: tiles of different sizes");
  }
  const int n = static_cast<int>(tiles.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  const int banner_h = banner ? banner->height + separator : 0;
  RgbImage sheet;
  sheet.width = cols * tw + (cols + 1) * separator;
  sheet.height = banner_h + rows * th + (rows + 1) * separator;
  sheet.pixels.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 40);
  const auto blit = [&](const RgbImage& img, int x0, int y0) {
    const int w = std::min(img.width, sheet.width - x0);
    for (int y = 0; y < img.height && y0 + y < sheet.height; ++y) {
      std::copy_n(img.pixels.begin() + static_cast<std::ptrdiff_t>(y) * img.width * 3, w * 3,
                  sheet.pixels.begin() + (static_cast<std::ptrdiff_t>(y0 + y) * sheet.width + x0) * 3);
    }
  };
  if (banner) blit(*banner, separator, separator);
  for (int i = 0; i < n; ++i) {
    blit(tiles[static_cast<std::size_t>(i)], separator + (i % cols) * (tw + separator),
         banner_h + separator + (i / cols) * (th + separator));
  }
  return sheet;
}

// ---------------------------------------------------------------- EpisodeRenderer

struct EpisodeRenderer::Impl {
  const ModelPtr& model;
  OffscreenRenderer renderer;
  DataPtr data;
  EpisodeOverlay overlay;
  std::vector<StateFrame> frames;
  std::vector<OverlayGeom> fixed;                    // paths, box, target, exits
  std::set<std::pair<int, int>> collision_pairs;     // geom ids, lower first
  std::vector<std::pair<double, Eigen::Vector3d>> collision_points;  // (t, first contact point)
  struct FirstContact {
    bool found = false;
    int geom1 = -1, geom2 = -1;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    std::vector<double> qpos;  // the state where it was found
    double t = 0.0;
  } first_contact;

  Impl(const ModelPtr& m, int w, int h, RenderQuality q) : model(m), renderer(m, w, h, q), data(make_data(m)) {}

  void set_state(const std::vector<double>& qpos, double t) {
    mjData* d = data.get();
    const std::size_t nq = std::min<std::size_t>(qpos.size(), static_cast<std::size_t>(model->nq));
    std::copy_n(qpos.begin(), nq, d->qpos);
    mju_zero(d->qvel, model->nv);
    d->time = t;
    mj_forward(model.get(), d);
  }

  /// Deepest contact of a collision pair in the current state (false if none).
  bool pair_contact(Eigen::Vector3d& at, double* depth_out = nullptr) const {
    const mjData* d = data.get();
    double deepest = 0.0;
    bool found = false;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      const std::pair<int, int> key{std::min(c.geom1, c.geom2), std::max(c.geom1, c.geom2)};
      if (!collision_pairs.count(key) || c.dist >= 0.0) continue;
      if (!found || -c.dist > deepest) {
        deepest = -c.dist;
        at = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
        found = true;
      }
    }
    if (depth_out) *depth_out = deepest;
    return found;
  }

  void locate_collisions() {
    std::map<std::string, int> geom_by_name;
    for (int g = 0; g < model->ngeom; ++g) geom_by_name[object_name(model.get(), mjOBJ_GEOM, g)] = g;
    collision_pairs.clear();
    collision_points.clear();
    first_contact = FirstContact{};
    for (const ContactEvent& c : overlay.collisions) {
      const auto a = geom_by_name.find(c.geom1), b = geom_by_name.find(c.geom2);
      if (a == geom_by_name.end() || b == geom_by_name.end()) continue;
      const std::pair<int, int> key{std::min(a->second, b->second), std::max(a->second, b->second)};
      collision_pairs.insert(key);
      if (frames.empty()) continue;
      // the frames around the collision's time, and states interpolated between them
      std::size_t k = 0;
      const double when = c.collision ? c.t_collision : c.t;
      while (k + 1 < frames.size() && frames[k + 1].t <= when) ++k;
      const StateFrame& f0 = frames[k];
      const StateFrame& f1 = frames[std::min(k + 1, frames.size() - 1)];
      Eigen::Vector3d at = Eigen::Vector3d::Zero();
      bool found = false;
      std::vector<double> q(f0.qpos.size());
      for (int s = 0; s <= kContactSubsamples && !found; ++s) {
        const double w = static_cast<double>(s) / kContactSubsamples;
        for (std::size_t i = 0; i < q.size(); ++i) q[i] = (1.0 - w) * f0.qpos[i] + w * f1.qpos[i];
        set_state(q, (1.0 - w) * f0.t + w * f1.t);
        const std::set<std::pair<int, int>> all = collision_pairs;
        collision_pairs = {key};
        found = pair_contact(at);
        collision_pairs = all;
      }
      if (!found) {  // not touching in any state tried: the robot geom's position then
        set_state(f0.qpos, f0.t);
        q = f0.qpos;
        const int g = a->second;
        at = Eigen::Vector3d(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1], data->geom_xpos[3 * g + 2]);
      }
      if (collision_points.empty()) first_contact = {true, a->second, b->second, at, q, when};
      collision_points.emplace_back(when, at);
    }
  }

  std::string segment_label(double t) const {
    if (overlay.plan.n_samples() == 0 || overlay.segment_end.empty()) return "";
    std::size_t s = 0;
    while (s + 1 < overlay.segment_end.size() &&
           t > overlay.plan.t(std::min<Eigen::Index>(overlay.segment_end[s], overlay.plan.n_samples() - 1))) {
      ++s;
    }
    const bool settling = t > overlay.plan.t(overlay.plan.n_samples() - 1);
    std::string name = s < overlay.segment_names.size() ? overlay.segment_names[s] : "";
    return "segment " + std::to_string(s + 1) + "/" + std::to_string(overlay.segment_end.size()) +
           (name.empty() ? "" : " " + name) + (settling ? " (settling)" : "");
  }

  /// Characters of overlay text that fit in `px` (the legend takes the right third).
  std::size_t wrap_width(int px) const {
    return static_cast<std::size_t>(std::max(16, px * 6 / 10 / renderer.text_char_width()));
  }

  std::string outcome_line(std::size_t wrap_at) const {
    std::string s = overlay.success ? "SUCCESS" : "FAILED: " + overlay.reason;
    if (!overlay.executed) s += overlay.animated ? " (not executed: the plan's IK is shown)" : " (not executed)";
    if (!overlay.detail.empty()) s += " - " + overlay.detail;
    if (failing_sample() >= 0) {
      const int k = failing_sample();
      s += " [red sphere: sample " + std::to_string(k) + ", t = " + format_fixed(overlay.plan.t(k), 2) + " s]";
    }
    if (!overlay.still_note.empty()) s += " [" + overlay.still_note + "]";
    return wrap(s, wrap_at);
  }

  int failing_sample() const {
    return overlay.failing_sample >= 0 && overlay.failing_sample < overlay.plan.n_samples() && overlay.plan.values.cols() >= 3
               ? overlay.failing_sample : -1;
  }

  Overlay overlay_at(int k, bool tile) {
    const StateFrame& f = frames[static_cast<std::size_t>(k)];
    set_state(f.qpos, f.t);
    Overlay o;
    o.geoms = fixed;
    if (overlay.plan.n_samples() > 0) o.geoms.push_back(sphere(plan_at(overlay.plan, f.t), kToolNowRadius, kToolNowColour));
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    if (pair_contact(at)) o.geoms.push_back(sphere(at, kContactRadius, kContactColour));
    if (failing_sample() >= 0) o.geoms.push_back(sphere(position(overlay.plan, failing_sample()), kFailRadius, kFailColour));
    bool collided = false;
    for (const auto& [t, p] : collision_points) {
      if (f.t + 1e-9 >= t) {
        o.geoms.push_back(sphere(p, kContactRadius, kContactColour));
        collided = true;
      }
    }
    const bool plan_over = overlay.plan.n_samples() == 0 || f.t >= overlay.plan.t(overlay.plan.n_samples() - 1);
    if (overlay.has_object_final && plan_over) {
      o.geoms.push_back(sphere(overlay.object_final, kObjectRadius, kObjectColour));
      if (overlay.object_goal_is_target) {
        o.geoms.push_back(segment(overlay.object_final, overlay.target, kMissRadius, kObjectColour));
      }
    }
    const double end_t = frames.back().t;
    const std::string time = "t = " + format_fixed(f.t, 2) + " / " + format_fixed(end_t, 2) + " s";
    if (tile) {
      o.text.top_left = time + "\n" + segment_label(f.t);
      if (collided) o.text.bottom_left = "contact (red)";
      if (failing_sample() >= 0 && f.t + 1e-9 >= overlay.plan.t(failing_sample())) {
        o.text.bottom_left = overlay.reason + " at sample " + std::to_string(failing_sample()) + " (red)";
      }
      return o;
    }
    const std::size_t chars = wrap_width(renderer.width());
    o.text.top_left = wrap(overlay.title, chars * 3 / 2) + "\n" + time + "   " + segment_label(f.t);
    o.text.bottom_left = outcome_line(chars);
    o.text.bottom_right = "plan\ndemo\nout of box, contact\ntarget\nobject at the end";
    o.text.bottom_right2 = "blue\norange\nred\nyellow\nmagenta";
    if (failing_sample() >= 0) {
      o.text.bottom_right += "\nfailing sample";
      o.text.bottom_right2 += "\nlarge red";
    }
    return o;
  }
};

EpisodeRenderer::EpisodeRenderer(const ModelPtr& model, int width, int height, RenderQuality quality)
    : impl_(std::make_unique<Impl>(model, width, height, quality)) {}

EpisodeRenderer::~EpisodeRenderer() = default;

OffscreenRenderer& EpisodeRenderer::renderer() { return impl_->renderer; }

void EpisodeRenderer::set_episode(const EpisodeOverlay& overlay, const std::vector<StateFrame>& frames) {
  Impl& s = *impl_;
  s.overlay = overlay;
  s.frames = frames;
  for (const StateFrame& f : s.frames) {
    if (static_cast<int>(f.qpos.size()) != s.model->nq) {
      throw furrow::Error(model_source(s.model) + ": frame at t = " + format_fixed(f.t, 3) + " has " +
                          std::to_string(f.qpos.size()) + " qpos values, the model " + std::to_string(s.model->nq));
    }
  }
  s.fixed.clear();
  add_box(overlay.workspace, s.fixed);
  add_path(overlay.demo, kDemoWidth, kDemoColour, nullptr, s.fixed);
  add_path(overlay.plan, kPlanWidth, kPlanColour, &overlay.workspace, s.fixed);
  s.fixed.push_back(sphere(overlay.target, kTargetRadius, kTargetColour));
  s.locate_collisions();
}

int EpisodeRenderer::n_frames() const { return static_cast<int>(impl_->frames.size()); }

RgbImage EpisodeRenderer::frame(int k, const CameraView& camera) {
  if (k < 0 || k >= n_frames()) throw furrow::Error("frame " + std::to_string(k) + " outside 0.." + std::to_string(n_frames() - 1));
  const Overlay o = impl_->overlay_at(k, false);
  return impl_->renderer.render(impl_->data.get(), camera, o);
}

std::vector<int> EpisodeRenderer::keyframes() const {
  const Impl& s = *impl_;
  std::vector<double> frame_t, must_t;
  for (const StateFrame& f : s.frames) frame_t.push_back(f.t);
  const int n_plan = s.overlay.plan.n_samples();
  for (int e : s.overlay.segment_end) {
    if (e >= 0 && e < n_plan) must_t.push_back(s.overlay.plan.t(e));
  }
  for (const auto& c : s.collision_points) must_t.push_back(c.first);
  if (s.failing_sample() >= 0) must_t.push_back(s.overlay.plan.t(s.failing_sample()));
  return choose_keyframes(frame_t, must_t);
}

EpisodeRenderer::Contact EpisodeRenderer::first_contact() const {
  const auto& c = impl_->first_contact;
  Contact out;
  out.found = c.found;
  out.geom1 = c.geom1;
  out.geom2 = c.geom2;
  out.at = c.at;
  out.state = {c.t, c.qpos};
  return out;
}

CameraView EpisodeRenderer::choose_camera(const std::string& preferred) {
  Impl& s = *impl_;
  if (!s.first_contact.found) return CameraView(preferred);
  s.set_state(s.first_contact.qpos, s.first_contact.t);
  return choose_contact_camera(s.model, s.data.get(), s.first_contact.at, s.first_contact.geom1, s.first_contact.geom2,
                               preferred);
}

RgbImage EpisodeRenderer::contact_sheet(const CameraView& camera) {
  Impl& s = *impl_;
  const int tw = s.renderer.width() / 2, th = s.renderer.height() / 2;
  std::vector<RgbImage> tiles;
  for (int k : keyframes()) {
    const Overlay o = s.overlay_at(k, true);
    tiles.push_back(s.renderer.render(s.data.get(), camera, o, tw, th));
  }
  const std::size_t chars = static_cast<std::size_t>(
      std::max(16, (s.renderer.width() - 2 * s.renderer.text_char_width()) / s.renderer.text_char_width()));
  OverlayText banner_text;
  banner_text.top_left = wrap(s.overlay.title, chars) + "\n" + s.outcome_line(chars);
  const int lines = static_cast<int>(std::count(banner_text.top_left.begin(), banner_text.top_left.end(), '\n')) + 1;
  const int line_px = s.renderer.text_line_height();
  const RgbImage banner = s.renderer.render_text(banner_text, s.renderer.width(),
                                                 std::min(s.renderer.height(), (lines + 1) * line_px * 5 / 4));
  return compose_grid(tiles, kSheetColumns, kSeparator, &banner);
}

}  // namespace furrow::sim
