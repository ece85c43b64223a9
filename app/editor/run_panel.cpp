#include "run_panel.h"

#include <algorithm>

#include <imgui.h>

#include "click_targets.h"
#include "cost/via_point_outcome.h"
#include "dynamics/joint_rates.h"
#include "dynamics/limits_verdict.h"
#include "line_plot.h"
#include "optimization_session.h"
#include "property_widgets.h"

namespace isoemp::editor {
namespace {

constexpr unsigned kTotal = IM_COL32(240, 240, 240, 255);
constexpr unsigned kIk = IM_COL32(90, 160, 255, 255);
constexpr unsigned kDissimilarity = IM_COL32(110, 210, 110, 255);
constexpr unsigned kCollision = IM_COL32(240, 90, 80, 255);
constexpr unsigned kVia = IM_COL32(250, 180, 60, 255);
constexpr unsigned kAcceleration = IM_COL32(200, 120, 230, 255);
constexpr unsigned kLimits = IM_COL32(80, 220, 220, 255);
constexpr unsigned kJointColors[] = {IM_COL32(90, 160, 255, 255),  IM_COL32(110, 210, 110, 255),
                                     IM_COL32(240, 90, 80, 255),   IM_COL32(250, 180, 60, 255),
                                     IM_COL32(200, 120, 230, 255), IM_COL32(80, 220, 220, 255),
                                     IM_COL32(240, 240, 140, 255), IM_COL32(255, 140, 200, 255)};

// The verdict of a delivered timing, computed once (inverse dynamics along the whole path).
const LimitsVerdict& verdict_of(const Problem& problem, const DeliveredTrajectory& d) {
  static const DeliveredTrajectory* of = nullptr;
  static Eigen::MatrixXd q;
  static LimitsVerdict verdict;
  if (of != &d || !(q.rows() == d.timing.q.rows() && q == d.timing.q)) {
    verdict = limits_verdict(*problem.model, problem.cost.joint_limits(), d.timing.q, d.timing.dt);
    of = &d;
    q = d.timing.q;
  }
  return verdict;
}

void cost_row(const char* name, double latest, double result, unsigned color) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(color), "%s", name);
  ImGui::TableNextColumn();
  ImGui::Text("%.5g", latest);
  ImGui::TableNextColumn();
  ImGui::Text("%.5g", result);
}

}  // namespace

void draw_run_panel(OptimizationSession& session, const SessionView& view, Playback& playback,
                    RunRequests& requests) {
  const Snapshot* latest = view.latest();
  const bool ready = view.problem != nullptr;
  ImGui::BeginDisabled(!ready);
  if (view.running) {
    if (clickable(ImGui::Button("Pause", ImVec2(70, 0)), "Pause")) session.pause();
  } else {
    const bool success = latest && latest->success;
    ImGui::BeginDisabled(success);
    const char* run = view.done ? "Continue" : "Run";
    if (clickable(ImGui::Button(run, ImVec2(70, 0)), run)) session.run();
    ImGui::EndDisabled();
  }
  help_tooltip(
      "Runs the search on a worker thread (Space); the view follows every update. Once done, "
      "continues from the current parameters for another optimizer.updates.");
  ImGui::SameLine();
  ImGui::BeginDisabled(view.done);
  if (clickable(ImGui::Button("Step"), "Step")) session.step();
  ImGui::EndDisabled();
  help_tooltip("One update: the clean roll-out, the noisy roll-outs and the new parameters (N).");
  ImGui::SameLine();
  if (clickable(ImGui::Button("Reset"), "Reset")) session.reset();
  help_tooltip("Back to the initial guess (update 0).");
  ImGui::EndDisabled();

  if (latest) {
    const int K = view.problem->optimizer.updates;
    ImGui::SameLine();
    ImGui::ProgressBar(K > 0 ? static_cast<float>(latest->update) / K : 1.0f, ImVec2(-1, 0),
                       (std::to_string(latest->update) + " / " + std::to_string(K)).c_str());
    // The latest clean roll-out (what the view shows) beside the result the search delivers.
    const Snapshot& result = view.result ? *view.result : *latest;
    if (ImGui::BeginTable("costs", 3, ImGuiTableFlags_SizingStretchSame)) {
      ImGui::TableSetupColumn("term");
      ImGui::TableSetupColumn(("latest (" + std::to_string(latest->update) + ")").c_str());
      ImGui::TableSetupColumn(("result (" + std::to_string(result.update) + ")").c_str());
      ImGui::TableHeadersRow();
      const CostBreakdown& a = latest->cost;
      const CostBreakdown& b = result.cost;
      cost_row("total", a.total, b.total, kTotal);
      cost_row("IK (w)", a.ik, b.ik, kIk);
      cost_row("dissimilarity (v1)", a.dissimilarity, b.dissimilarity, kDissimilarity);
      cost_row("collision (v2)", a.collision, b.collision, kCollision);
      cost_row("via-points (v3)", a.via_point, b.via_point, kVia);
      cost_row("joint acceleration", a.joint_acceleration, b.joint_acceleration, kAcceleration);
      cost_row("limits (v4)", a.limits, b.limits, kLimits);
      ImGui::EndTable();
    }
    help_tooltip(
        "latest: the clean roll-out of the last update, drawn in the view; result: what export "
        "writes (optimizer.deliver: the best clean roll-out, or the last).");
    ImGui::Text("mean IK error %.4g m, max %.4g m (latest)", latest->e.mean(),
                latest->e.maxCoeff());
    // Whether the robot passes each via-point (FK path of the result), as summary.json says.
    const std::vector<ViaPoint>& vias = view.problem->cost.via_points();
    if (!vias.empty()) {
      static const Snapshot* of = nullptr;
      static std::vector<ViaPointOutcome> outcomes;
      if (of != &result) {
        outcomes = via_point_outcomes(vias, *view.problem->model, result.q, view.problem->dt, {});
        of = &result;
      }
      for (size_t i = 0; i < outcomes.size() && i < vias.size(); ++i) {
        const ViaPointOutcome& o = outcomes[i];
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(o.met ? kDissimilarity : kCollision),
                           "via-point %zu at %.3g s: missed by %.2f cm, %s (tolerance %.2g cm)",
                           i + 1, o.time, 100 * o.miss_m, o.met ? "met" : "NOT met",
                           100 * vias[i].tolerance);
      }
    }
    if (latest->converged && !latest->success) {
      ImGui::TextDisabled("converged at update %d", latest->update);
    }
    const DeliveredTrajectory& delivered =
        playback.timing.of(view.problem, view.result ? view.result : view.history.back());
    const Retiming& timing = delivered.timing;
    ImGui::Text("timing %s: %.3g s, %.3gx the demonstrated %.3g s", timing_mode_name(timing.mode),
                timing.duration, timing.slowdown(), timing.demonstrated_duration);
    help_tooltip(
        "The result's delivered timing (timing.mode): follow keeps the demonstrated pace and "
        "slows only where a limit binds, fastest is time-optimal, fixed keeps the clock. The "
        "duration over the demonstrated one is the slowdown.");
    if (!delivered.infeasible.empty()) {
      ImGui::TextColored(ImVec4(0.95f, 0.45f, 0.3f, 1.0f), "%s", delivered.infeasible.c_str());
    }
    if (!view.problem->cost.joint_limits().empty()) {
      const LimitsVerdict& v = verdict_of(*view.problem, delivered);
      const std::string text = verdict_text(*view.problem->model, v);
      const ImVec4 color =
          v.executable ? ImVec4(0.35f, 0.85f, 0.4f, 1.0f) : ImVec4(0.95f, 0.45f, 0.3f, 1.0f);
      ImGui::PushStyleColor(ImGuiCol_Button, color);
      ImGui::PushStyleColor(ImGuiCol_ButtonHovered, color);
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.05f, 0.05f, 0.05f, 1.0f));
      ImGui::SmallButton(text.c_str());
      ImGui::PopStyleColor(3);
      help_tooltip(
          "Peak joint velocity, acceleration and torque (inverse dynamics) over their limits; "
          "on the delivered timing; executable when every ratio is <= 1.01. In follow and fastest "
          "the timing keeps the limits; in fixed the limits term v4 pushes the search there.");
    }
  }

  if (ImGui::CollapsingHeader("Cost per update", ImGuiTreeNodeFlags_DefaultOpen)) {
    std::vector<PlotSeries> series = {
        {"total", kTotal, {}, {}},     {"IK", kIk, {}, {}},   {"dissim.", kDissimilarity, {}, {}},
        {"coll.", kCollision, {}, {}}, {"via", kVia, {}, {}}, {"limits", kLimits, {}, {}}};
    for (const auto& s : view.history) {
      const double values[] = {s->cost.total,     s->cost.ik,        s->cost.dissimilarity,
                               s->cost.collision, s->cost.via_point, s->cost.limits};
      for (int i = 0; i < 6; ++i) {
        series[i].x.push_back(s->update);
        series[i].y.push_back(values[i]);
      }
    }
    series.erase(std::remove_if(series.begin() + 1, series.end(),
                                [](const PlotSeries& s) {
                                  return std::all_of(s.y.begin(), s.y.end(),
                                                     [](double v) { return v <= 0; });
                                }),
                 series.end());
    line_plot("cost", series, 150.0f, true, "update");
  }
  if (ImGui::CollapsingHeader("Pace: delivered / demonstrated", ImGuiTreeNodeFlags_DefaultOpen)) {
    // ds/dt over the delivered time: 1 is the demonstrated pace, below it the timing slows.
    std::vector<PlotSeries> series = {{"delivered", kVia, {}, {}},
                                      {"demonstrated", IM_COL32(255, 255, 255, 160), {}, {}}};
    if (latest && view.problem) {
      const Retiming& r =
          playback.timing.of(view.problem, view.result ? view.result : view.history.back()).timing;
      const int points = 200;
      for (int k = 0; k <= points; ++k) {
        const double t = r.duration * k / points;
        series[0].x.push_back(t);
        series[0].y.push_back(r.mode == TimingMode::kFixed ? 1.0 : r.clock.pace(t));
      }
      series[1].x = {0.0, r.duration};
      series[1].y = {1.0, 1.0};
    }
    line_plot("pace", series, 100.0f, false, "t [s]");
  }
  if (ImGui::CollapsingHeader("IK residual over time", ImGuiTreeNodeFlags_DefaultOpen)) {
    std::vector<PlotSeries> series = {{"e_t [m]", kIk, {}, {}}};
    if (latest && view.problem) {
      for (Eigen::Index t = 0; t < latest->e.size(); ++t) {
        series[0].x.push_back(t * view.problem->dt);
        series[0].y.push_back(latest->e[t]);
      }
    }
    line_plot("residual", series, 120.0f, false, "t [s]");
  }
  if (ImGui::CollapsingHeader("Joint velocity / limit", ImGuiTreeNodeFlags_DefaultOpen)) {
    std::vector<PlotSeries> series;
    if (latest && view.problem && !view.problem->cost.joint_limits().empty()) {
      // On the delivered timing of the result, as the verdict above judges it.
      const Retiming& r =
          playback.timing.of(view.problem, view.result ? view.result : view.history.back()).timing;
      const Eigen::MatrixXd qd = joint_velocities(r.q, r.dt);
      const Eigen::VectorXd& limit = view.problem->cost.joint_limits().velocity;
      const auto& joints = view.problem->model->joints();
      for (Eigen::Index j = 0; j < qd.cols(); ++j) {
        PlotSeries p{joints[j].name, kJointColors[j % 8], {}, {}};
        for (Eigen::Index t = 0; t < qd.rows(); ++t) {
          p.x.push_back(t * r.dt);
          p.y.push_back(std::abs(qd(t, j)) / limit[j]);
        }
        series.push_back(std::move(p));
      }
      PlotSeries line{"limit", IM_COL32(255, 255, 255, 160), {}, {}};
      line.x = {0.0, (qd.rows() - 1) * r.dt};
      line.y = {1.0, 1.0};
      series.push_back(std::move(line));
    }
    line_plot("joint_velocity", series, 120.0f, false, "t [s]");
  }
  if (ImGui::CollapsingHeader("Playback", ImGuiTreeNodeFlags_DefaultOpen) && view.problem) {
    const std::shared_ptr<const Snapshot> played =
        view.result ? view.result : (view.history.empty() ? nullptr : view.history.back());
    const DeliveredTrajectory& delivered = playback.timing.of(view.problem, played);
    const double duration = std::max(delivered.timing.duration, view.problem->dt);
    ImGui::Checkbox("play", &playback.playing);
    help_tooltip("The robot plays the result on its delivered timing, looping.");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    const double zero = 0.0;
    if (ImGui::SliderScalar("##t", ImGuiDataType_Double, &playback.time, &zero, &duration,
                            "t = %.2f s"))
      playback.playing = false;
    ImGui::SetNextItemWidth(120);
    const double slow = 0.05, fast = 4.0;
    ImGui::SliderScalar("speed", ImGuiDataType_Double, &playback.speed, &slow, &fast, "%.2fx");
    ImGui::SameLine();
    ImGui::Checkbox("Simulate", &playback.simulate);
    help_tooltip(
        "Play the solution replayed with the robot's dynamics in Bullet (computed-torque "
        "control at 1 kHz, torques saturated at the efforts, as isoemp check) and draw the "
        "executed end-effector path. Recomputed while the search is paused.");
    if (playback.simulate && (!view.running || !playback.dynamics.simulated) && played) {
      update_dynamics_playback(*view.problem, played, delivered.timing, playback.dynamics);
    }
    if (playback.simulate) ImGui::TextWrapped("%s", playback.dynamics.summary.c_str());
  }
  if (ImGui::CollapsingHeader("Export", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(!latest);
    if (clickable(ImGui::Button("Results..."), "Results...")) requests.export_results = true;
    help_tooltip("The same folder as `isoemp run`: summary.json, joints.csv, trajectory.csv, ...");
    ImGui::SameLine();
    if (clickable(ImGui::Button("Screenshot..."), "Screenshot..."))
      requests.export_screenshot = true;
    help_tooltip("A PNG of the 3D view.");
    ImGui::SameLine();
    if (clickable(ImGui::Button("Frames..."), "Frames...")) requests.export_frames = true;
    help_tooltip("PNG frames of the robot executing the result (frame_0000.png ...).");
    ImGui::EndDisabled();
  }
}

}  // namespace isoemp::editor
