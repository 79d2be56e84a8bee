// The overlay's text layout: a title too wide for the picture breaks between words onto more lines.
#include "overlay.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace settle::render {
namespace {

TEST(Overlay, ATitleWiderThanThePictureBreaksBetweenWords) {
  const std::string title = "default.json  node 295, initial position 0, depth 1: rotate_cw -> rejected";
  const float full = Overlay::textWidth(title, 2);
  EXPECT_EQ(wrapText(title, full + 1, 2), std::vector<std::string>{title});  // it fits: one line
  const std::vector<std::string> lines = wrapText(title, full / 2, 2);
  ASSERT_GE(lines.size(), 2u);
  std::string joined;
  for (const std::string& l : lines) {
    EXPECT_LE(Overlay::textWidth(l, 2), full / 2) << l;
    joined += (joined.empty() ? "" : " ") + l;
  }
  // nothing lost but the spaces a break replaced (the double space after the file name stays within its line or
  // becomes the break)
  std::string squeezed = title;
  for (size_t at; (at = squeezed.find("  ")) != std::string::npos;) squeezed.erase(at, 1);
  std::string joined_squeezed = joined;
  for (size_t at; (at = joined_squeezed.find("  ")) != std::string::npos;) joined_squeezed.erase(at, 1);
  EXPECT_EQ(joined_squeezed, squeezed);
  // a word wider than the line stands alone on its own
  EXPECT_EQ(wrapText("a verylongword b", Overlay::textWidth("a", 2) + 1, 2),
            (std::vector<std::string>{"a", "verylongword", "b"}));
  EXPECT_EQ(wrapText("", 100, 1), std::vector<std::string>{""});
}

}  // namespace
}  // namespace settle::render
