// WidgetMap: the viewer's widgets by name, as a scripted click:@NAME finds them, in Dear ImGui frames begun and
// ended by hand (a context and its font atlas, no window backend).
#include "viewer/widget_map.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <functional>
#include <string>

namespace settle::viewer {
namespace {

class WidgetMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.0f / 60;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    setWidgetMap(&map_);
  }
  void TearDown() override {
    setWidgetMap(nullptr);
    ImGui::DestroyContext();
  }
  // One frame of a 300 x 200 window at (100, 50) holding what `draw` draws; the map then holds that frame.
  void frame(const std::function<void()>& draw) {
    map_.nextFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(100, 50));
    ImGui::SetNextWindowSize(ImVec2(300, 200));
    ImGui::Begin("panel");
    draw();
    ImGui::End();
    ImGui::Render();
    map_.nextFrame();
  }
  static void panel() {
    notedButton("Plan placements");
    notedButton("Plan grasps");
    notedButton("Save##trace", "Save trace");
    bool on = true;
    notedCheckbox("area", &on);
    static char text[32] = "";
    ImGui::InputText("##open", text, sizeof text);
    noteWidget("open");
    for (int k = 0; k < 40; ++k) notedSelectable(("row " + std::to_string(k)).c_str(), false);
  }
  WidgetMap map_;
};

TEST_F(WidgetMapTest, FindsWidgetsByNameOrTheOneNameBegunSo) {
  EXPECT_FALSE(map_.ready());
  frame(panel);
  ASSERT_TRUE(map_.ready());
  const auto plan = map_.find("Plan grasps");
  ASSERT_TRUE(plan);
  // inside the window, below the first button
  EXPECT_GE(plan->x0, 100);
  EXPECT_LT(plan->x0, plan->x1);
  EXPECT_LE(plan->x1, 400);
  EXPECT_GT(plan->y0, map_.find("Plan placements")->y1 - 1);
  EXPECT_TRUE(map_.find("Save trace")) << "named where given";
  EXPECT_TRUE(map_.find("open")) << "a label of ## alone: what follows";
  EXPECT_EQ(map_.find("Save")->name, "Save trace") << "the one name begun so";
  EXPECT_FALSE(map_.find("Plan")) << "two begin so: which is not for the script to guess";
  EXPECT_EQ(map_.count("Plan"), 2u);
  EXPECT_EQ(map_.names("Plan"), "Plan placements, Plan grasps");
  EXPECT_FALSE(map_.find("Launch"));
  EXPECT_EQ(map_.names("Launch"), "none");
  EXPECT_TRUE(map_.find("area"));
  EXPECT_TRUE(map_.find("row 0"));
}

TEST_F(WidgetMapTest, AWidgetOutOfSightIsScrolledToWhenWanted) {
  frame(panel);
  ASSERT_TRUE(map_.find("row 1"));
  EXPECT_FALSE(map_.find("row 39")) << "below the window's 200 pixels: not noted";
  frame(panel);
  EXPECT_FALSE(map_.find("row 39")) << "nothing scrolls unless it is wanted";
  map_.want("row 39");
  frame(panel);  // scrolls to it (ImGui scrolls at the next frame's start)
  frame(panel);
  const auto row = map_.find("row 39");
  ASSERT_TRUE(row);
  EXPECT_GE(row->y0, 50);
  EXPECT_LE(row->y1, 250);
  EXPECT_FALSE(map_.find("row 1")) << "scrolled away";
}

// A number field with its - and + buttons: the field alone, where InputInt draws it (its text, not a button, under the
// click).
TEST_F(WidgetMapTest, ANumberFieldIsItsTextNotItsButtons) {
  float group_x0 = 0, group_x1 = 0, height = 0;
  frame([&] {
    int v = 3;
    ImGui::SetNextItemWidth(140);
    noteNumberField("depth", 140);
    ImGui::InputInt("depth", &v);
    group_x0 = ImGui::GetItemRectMin().x, group_x1 = ImGui::GetItemRectMax().x;  // field, buttons and label
    height = ImGui::GetFrameHeight();
  });
  const auto field = map_.find("depth");
  ASSERT_TRUE(field);
  EXPECT_FLOAT_EQ(field->x0, group_x0) << "where the group begins";
  EXPECT_FLOAT_EQ(field->y1 - field->y0, height);
  EXPECT_GT(field->x1 - field->x0, 140 / 2) << "most of the item width";
  EXPECT_LT(field->x1 + 2 * height, group_x1) << "the buttons and the label lie right of it";
}

TEST_F(WidgetMapTest, WithoutAMapTheWidgetsDrawAndNoteNothing) {
  setWidgetMap(nullptr);
  frame(panel);
  EXPECT_FALSE(map_.find("Plan grasps"));
  EXPECT_EQ(map_.names(), "none");
}

}  // namespace
}  // namespace settle::viewer
