#include "roboflow/world/mjcf.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace roboflow::world {
namespace {

TEST(MjcfTest, NumbersReadBackExactly) {
  for (double value : {0.1, 1.0 / 3.0, -2.5e-7, 123456.789, 0.74}) {
    EXPECT_EQ(std::strtod(FormatNumber(value).c_str(), nullptr), value) << FormatNumber(value);
  }
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(1e-15), "0");
  EXPECT_EQ(FormatNumbers({1, 0.5, -2}), "1 0.5 -2");
}

TEST(MjcfTest, WritesIndentedEscapedXml) {
  Element root("mujoco");
  root.Set("model", "a<b & \"c\"");
  Element& body = root.Add("worldbody").Add("body");
  body.Set("pos", std::array<double, 3>{1, 2, 3}).Set("name", "x");
  body.Set("name", "y");  // replaces, keeps the order
  root.Add("asset");
  EXPECT_EQ(root.ToXml(),
            "<mujoco model=\"a&lt;b &amp; &quot;c&quot;\">\n"
            "  <worldbody>\n"
            "    <body pos=\"1 2 3\" name=\"y\"/>\n"
            "  </worldbody>\n"
            "  <asset/>\n"
            "</mujoco>\n");
  ASSERT_NE(root.Child("asset"), nullptr);
  EXPECT_EQ(root.Child("nothing"), nullptr);
  EXPECT_EQ(*body.Get("name"), "y");
  EXPECT_EQ(body.Get("size"), nullptr);
}

}  // namespace
}  // namespace roboflow::world
