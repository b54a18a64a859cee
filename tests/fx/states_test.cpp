#include <gtest/gtest.h>

#include <set>

#include "fx/states.h"

namespace {

TEST(States, EveryD3D9RenderStateIsInTheTableOnce) {
  // D3DRENDERSTATETYPE has 103 members that effects can name (d3d9types.h, June 2010 SDK).
  std::set<uint32_t> ids;
  std::set<std::string> names;
  for (const fx::StateInfo& s : fx::render_states()) {
    EXPECT_TRUE(ids.insert(s.d3d_id).second) << s.name;
    EXPECT_TRUE(names.insert(std::string(s.name)).second) << s.name;
    if (s.support != fx::Support::Implemented) {
      EXPECT_FALSE(s.reason.empty()) << s.name;
    }
    if (s.kind == fx::ValueKind::Enum || s.kind == fx::ValueKind::Flags) {
      EXPECT_FALSE(s.values.empty()) << s.name;
    }
  }
  EXPECT_EQ(ids.size(), 103u);
  for (uint32_t id : {7u, 8u, 14u, 22u, 27u, 168u, 171u, 190u, 194u, 195u, 206u, 209u})
    EXPECT_TRUE(ids.count(id)) << id;
  EXPECT_EQ(fx::sampler_states().size(), 13u);
}

TEST(States, LookupIsCaseInsensitiveAndPrefixOptional) {
  const fx::StateInfo* cull = fx::find_pass_state("CULLMODE");
  ASSERT_TRUE(cull);
  EXPECT_EQ(cull->d3d_id, 22u);
  EXPECT_EQ(fx::find_state_value(*cull, "none"), 1u);
  EXPECT_EQ(fx::find_state_value(*cull, "D3DCULL_CCW"), 3u);
  EXPECT_FALSE(fx::find_state_value(*cull, "SIDEWAYS"));
  const fx::StateInfo* blend = fx::find_pass_state("SrcBlend");
  EXPECT_EQ(fx::find_state_value(*blend, "SRCALPHA"), 5u);
  EXPECT_EQ(fx::find_state_value(*blend, "InvSrcAlpha"), 6u);
  EXPECT_EQ(fx::find_state_value(*fx::find_pass_state("ColorWriteEnable"), "ALPHA"), 8u);
  EXPECT_EQ(fx::find_state_value(*fx::find_sampler_state("AddressU"), "MIRRORONCE"), 5u);
  EXPECT_EQ(fx::find_state_value(*fx::find_sampler_state("MipFilter"), "NONE"), 0u);
  EXPECT_TRUE(fx::find_sampler_state("texture"));
  EXPECT_FALSE(fx::find_sampler_state("CullMode"));
}

TEST(States, DefaultsMatchD3D9) {
  auto def = [](const char* n) { return fx::find_pass_state(n)->default_value; };
  EXPECT_EQ(def("ZEnable"), 1u);
  EXPECT_EQ(def("ZFunc"), 4u);      // LESSEQUAL
  EXPECT_EQ(def("CullMode"), 3u);   // CCW
  EXPECT_EQ(def("SrcBlend"), 2u);   // ONE
  EXPECT_EQ(def("DestBlend"), 1u);  // ZERO
  EXPECT_EQ(def("AlphaFunc"), 8u);  // ALWAYS
  EXPECT_EQ(def("ColorWriteEnable"), 0xfu);
  EXPECT_EQ(def("StencilMask"), 0xffffffffu);
  EXPECT_EQ(def("AddressU"), 1u);   // WRAP
  EXPECT_EQ(def("MagFilter"), 1u);  // POINT
  EXPECT_EQ(def("MipFilter"), 0u);  // NONE
}

TEST(States, SuggestionsForTypos) {
  EXPECT_EQ(fx::suggest_state("AdressU", true), "AddressU");
  EXPECT_EQ(fx::suggest_state("CulMode", false), "CullMode");
  EXPECT_EQ(fx::suggest_state("ZWriteEnabled", false), "ZWriteEnable");
  EXPECT_EQ(fx::suggest_state("Xyzzy", false), "");
}

}  // namespace
