#include "render/hud.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

namespace hexpen::render {

Hud::Hud(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Hud::~Hud() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Hud::wants_pointer() const { return ImGui::GetIO().WantCaptureMouse; }
bool Hud::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

HudRequest Hud::draw(const HudState& s) {
  HudRequest request = HudRequest::None;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();

  ImGui::SetNextWindowPos({8, 8}, ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("hexpen", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("mode: %s", s.mode.c_str());
  ImGui::Text("input: %s", s.input.c_str());
  ImGui::Text("last gesture: %s", s.last_gesture.empty() ? "-" : s.last_gesture.c_str());
  ImGui::Text("picked (Ctrl+click): %s", s.picked.empty() ? "-" : s.picked.c_str());
  ImGui::PushTextWrapPos(320);
  ImGui::TextWrapped("%s", s.message.c_str());
  ImGui::Separator();
  ImGui::BeginDisabled(!s.can_undo);
  if (ImGui::Button("Undo")) request = HudRequest::Undo;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.can_redo);
  if (ImGui::Button("Redo")) request = HudRequest::Redo;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cut")) request = HudRequest::Accept;
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) request = HudRequest::Cancel;
  if (ImGui::Button("Imprint+merge")) request = HudRequest::ImprintMerge;
  ImGui::SameLine();
  if (ImGui::Button("Mesh")) request = HudRequest::Mesh;
  ImGui::SameLine();
  if (ImGui::Button("Fit")) request = HudRequest::Fit;
  bool snapping = s.snapping, regions = s.regions, mesh = s.showing_mesh, medial = s.medial, cuts = s.cuts;
  if (ImGui::Checkbox("snapping", &snapping)) request = HudRequest::ToggleSnapping;
  ImGui::SameLine();
  if (ImGui::Checkbox("regions", &regions)) request = HudRequest::ToggleRegions;
  ImGui::SameLine();
  ImGui::BeginDisabled(s.mesh_summary.empty());
  if (ImGui::Checkbox("mesh", &mesh)) request = HudRequest::ToggleMesh;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Checkbox("MO", &medial)) request = HudRequest::ToggleMedial;
  ImGui::SameLine();
  if (ImGui::Checkbox("ideal cuts", &cuts)) request = HudRequest::ToggleCuts;
  if (s.cuts && ImGui::CollapsingHeader("ideal cutting positions", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (s.cut_suggestions.empty()) ImGui::TextUnformatted("none: no junction splits two sweepable regions");
    for (int i = 0; i < int(s.cut_suggestions.size()) && i < 8; ++i) {
      ImGui::PushID(i);
      const std::string& command = i < int(s.cut_commands.size()) ? s.cut_commands[i] : std::string();
      ImGui::BeginDisabled(command.empty());
      if (ImGui::SmallButton("cut here")) request = HudRequest::ApplyCut, chosen_cut_ = i;
      ImGui::EndDisabled();
      if (!command.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", command.c_str());
      ImGui::SameLine();
      ImGui::TextWrapped("%s", s.cut_suggestions[i].c_str());
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader(s.previewing ? "sweep verdicts (preview of the cut)" : "sweep verdicts",
                              ImGuiTreeNodeFlags_DefaultOpen))
    for (const auto& v : s.verdicts) ImGui::TextWrapped("%s", v.c_str());
  if (!s.mesh_summary.empty() && ImGui::CollapsingHeader("mesh quality", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextWrapped("%s", s.mesh_summary.c_str());
    ImGui::PlotHistogram("##sj", s.histogram.data(), int(s.histogram.size()), 0, "scaled Jacobian 0..1", 0, FLT_MAX,
                         {300, 60});
  }
  if (ImGui::CollapsingHeader("journal", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginChild("log", {320, 110}, true);
    for (const auto& line : s.log) ImGui::TextUnformatted(line.c_str());
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);  // follow the newest
    ImGui::EndChild();
  }
  ImGui::Text("%.1f ms per frame", s.frame_ms);
  ImGui::PopTextWrapPos();
  ImGui::End();

  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return request;
}

}  // namespace hexpen::render
