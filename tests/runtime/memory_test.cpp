// 10,000 passes hold memory flat: the heap in use after the GPU has finished is the same
// before and after (ASan builds check leaks with LeakSanitizer instead; their allocator is
// not glibc's). Resident size is not the measure: llvmpipe keeps queued draws' uniform and
// vertex storage until they retire, and freed memory is not always returned to the system.
#include <malloc.h>

#include "render_fixture.h"

namespace {

class Memory : public fx9_test::RenderTest {};

size_t heap_in_use() {
  struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;  // allocated from the heap arenas + mmap-ed blocks
}

TEST_P(Memory, TenThousandPassesHoldMemoryFlat) {
  auto e = effect(R"(
float gain = 0.5;
texture tex;
sampler s = sampler_state { Texture = <tex>; MinFilter = LINEAR; MagFilter = LINEAR; };
struct VSOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv) * gain; }
technique T { pass P { AlphaBlendEnable = TRUE; SrcBlend = ONE; DestBlend = ONE;
                       VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } })");
  ASSERT_TRUE(e);
  rt::Texture tex(*device_, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, 4, 4);
  rt::Texture target(*device_, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, 4, 4);
  ASSERT_TRUE(e->set_texture(e->parameter_by_name(rt::kNoHandle, "tex"), &tex).ok);
  ASSERT_EQ(renderer_->set_render_target(0, &target), "");
  rt::Handle gain = e->parameter_by_name(rt::kNoHandle, "gain");
  auto passes = [&](int n) {
    for (int i = 0; i < n; ++i) {
      uint32_t count;
      ASSERT_TRUE(e->begin(&count).ok);
      ASSERT_TRUE(e->set_float(gain, float(i % 7) / 7).ok);
      ASSERT_TRUE(e->begin_pass(0).ok);
      ASSERT_TRUE(e->draw_quad().ok);
      ASSERT_TRUE(e->end_pass().ok);
      ASSERT_TRUE(e->end().ok);
      // A frame's worth of passes, then wait for them, as an application does: keeps the
      // number of draws in flight (and the driver's buffer pools) bounded.
      if (i % 50 == 49) (void)renderer_->read_target(0);
    }
    (void)renderer_->read_target(0);
  };
  // Warm-up: shader compilation and Mesa's buffer pools. Without the per-frame wait those
  // pools grew with the draws in flight (measured: +19.7 MB over the first 10,000 passes, then
  // +64 kB, then exactly 0), which is queueing, not a leak.
  passes(2000);
  size_t before = heap_in_use();
  passes(10000);
  size_t after = heap_in_use();
#if defined(__SANITIZE_ADDRESS__)
  (void)before;
  (void)after;
  GTEST_SKIP() << "resident size is not meaningful under ASan; LeakSanitizer checks leaks";
#else
  // A leak of even 8 bytes per pass would show as 80 kB; allow 64 kB of driver bookkeeping.
  EXPECT_LT(after, before + (64u << 10)) << "heap in use " << before << " -> " << after << " bytes";
#endif
}

INSTANTIATE_TEST_SUITE_P(Devices, Memory,
                         ::testing::Values(rt::DeviceKind::OSMesa, rt::DeviceKind::EGL),
                         fx9_test::device_name);

}  // namespace
