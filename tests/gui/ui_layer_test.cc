// The UI layer (gui/ui_layer.h) against drawing the same ImGui frame directly, in a real OpenGL
// context (Mesa under Xvfb): the same pixels, no redraw while the draw lists are unchanged, the
// old image while a change may wait, and the new one once it may not.
#include "gui/ui_layer.h"

#include <GLFW/glfw3.h>
#include <GL/gl.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

namespace cogform::gui {
namespace {

constexpr int kWidth = 320, kHeight = 240;
const ImVec4 kPanelColor(0.94f, 0.94f, 0.94f, 1);

class UiLayerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("DISPLAY") || !glfwInit()) GTEST_SKIP() << "no display (run under xvfb-run)";
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    window_ = glfwCreateWindow(kWidth, kHeight, "ui layer test", nullptr, nullptr);
    ASSERT_NE(window_, nullptr);
    glfwMakeContextCurrent(window_);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsLight();
    ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    std::string error;
    ASSERT_TRUE(layer_.Init(&error)) << error;
    BuildFrame("warm-up", true);  // new windows settle their layout in their first frame
  }
  void TearDown() override {
    if (!window_) return;
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  // One frame: a panel over the left half with a figure in it (drawn without its background
  // when `panel_fills_itself` is false, as the editor's fixed panels are), and a floating window
  // on the right.
  ImDrawData* BuildFrame(const std::string& figure, bool panel_fills_itself) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(kWidth, kHeight);
    io.DeltaTime = 1.f / 60;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(kWidth / 2, kHeight));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, panel_fills_itself ? kPanelColor : ImVec4(0, 0, 0, 0));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    ImGui::PopStyleColor();
    ImGui::Text("residual %s", figure.c_str());
    ImGui::Button("a button");
    ImGui::End();
    ImGui::SetNextWindowPos(ImVec2(200, 120));
    ImGui::SetNextWindowSize(ImVec2(100, 60));
    ImGui::Begin("floating");
    ImGui::Text("over the scene");
    ImGui::End();
    ImGui::Render();
    return ImGui::GetDrawData();
  }

  // The scene under the windows: a colour gradient, so that blending mistakes show.
  void DrawScene() {
    glViewport(0, 0, kWidth, kHeight);
    glEnable(GL_SCISSOR_TEST);
    for (int band = 0; band < 8; ++band) {
      glScissor(0, band * kHeight / 8, kWidth, kHeight / 8);
      glClearColor(0.1f * band, 0.5f, 1 - 0.1f * band, 1);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
  }

  std::vector<unsigned char> Pixels() {
    std::vector<unsigned char> rgb(kWidth * kHeight * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    return rgb;
  }

  bool DrawThroughLayer(const std::string& figure, bool may_hold) {
    DrawScene();
    return layer_.Draw(BuildFrame(figure, false), kWidth, kHeight, may_hold, {kPanel},
                       {kPanelColor.x, kPanelColor.y, kPanelColor.z, 1});
  }

  static int MaxDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    int worst = 0;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
  }

  const std::array<int, 4> kPanel{0, 0, kWidth / 2, kHeight};  // from the bottom
  GLFWwindow* window_ = nullptr;
  UiLayer layer_;
};

TEST_F(UiLayerTest, ShowsWhatDrawingDirectlyShowsAndRedrawsOnlyWhenTheWindowsChange) {
  DrawScene();
  ImGui_ImplOpenGL3_RenderDrawData(BuildFrame("1.0e-03", true));
  const std::vector<unsigned char> direct = Pixels();

  ASSERT_TRUE(DrawThroughLayer("1.0e-03", false)) << "the first frame draws the windows";
  const std::vector<unsigned char> layered = Pixels();
  // Premultiplied colour in 8 bits rounds once more than blending in place.
  EXPECT_LE(MaxDifference(direct, layered), 2);
  EXPECT_GT(MaxDifference(direct, std::vector<unsigned char>(direct.size(), 0)), 100) << "nothing was drawn";

  EXPECT_FALSE(DrawThroughLayer("1.0e-03", false)) << "unchanged windows are copied, not drawn";
  EXPECT_EQ(MaxDifference(Pixels(), layered), 0);

  EXPECT_FALSE(DrawThroughLayer("2.5e-01", true)) << "a change that may wait is not drawn";
  EXPECT_EQ(MaxDifference(Pixels(), layered), 0);

  EXPECT_TRUE(DrawThroughLayer("2.5e-01", false)) << "a change that may not wait is drawn";
  const std::vector<unsigned char> changed = Pixels();
  EXPECT_GT(MaxDifference(changed, layered), 100) << "the new figure is not on screen";
  DrawScene();
  ImGui_ImplOpenGL3_RenderDrawData(BuildFrame("2.5e-01", true));
  EXPECT_LE(MaxDifference(Pixels(), changed), 2);
}

TEST_F(UiLayerTest, TheHashOfAFrameFollowsItsText) {
  const uint64_t a = HashDrawData(*BuildFrame("1.0", false));
  const uint64_t same = HashDrawData(*BuildFrame("1.0", false));
  const uint64_t other = HashDrawData(*BuildFrame("1.5", false));
  EXPECT_EQ(a, same);
  EXPECT_NE(a, other);
}

}  // namespace
}  // namespace cogform::gui
