#include "draw_call.h"

#include <algorithm>
#include <cstring>

#include "runtime/buffers.h"

namespace rt {

std::string compile_and_link(const Gl& g, const std::string& vs, const std::string& ps,
                             GLuint& program) {
  auto compile = [&](GLenum stage, const std::string& src, GLuint& out) -> std::string {
    out = g.CreateShader(stage);
    const char* text = src.c_str();
    g.ShaderSource(out, 1, &text, nullptr);
    g.CompileShader(out);
    GLint ok = 0;
    g.GetShaderiv(out, GL_COMPILE_STATUS, &ok);
    if (ok) return "";
    char log[4096] = {};
    g.GetShaderInfoLog(out, sizeof log, nullptr, log);
    return std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
  };
  GLuint v = 0, f = 0;
  std::string err = compile(GL_VERTEX_SHADER, vs, v);
  if (err.empty()) err = compile(GL_FRAGMENT_SHADER, ps, f);
  if (err.empty()) {
    program = g.CreateProgram();
    g.AttachShader(program, v);
    g.AttachShader(program, f);
    g.LinkProgram(program);
    GLint ok = 0;
    g.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[4096] = {};
      g.GetProgramInfoLog(program, sizeof log, nullptr, log);
      err = std::string("link: ") + log;
      g.DeleteProgram(program);
      program = 0;
    }
  }
  if (v) g.DeleteShader(v);
  if (f) g.DeleteShader(f);
  return err;
}

std::array<QuadVertex, 4> quad_vertices(const Viewport& vp, bool pretransformed, bool clip_space) {
  float W = float(std::max(1u, vp.width)), H = float(std::max(1u, vp.height));
  std::array<QuadVertex, 4> v;
  const float uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (int i = 0; i < 4; ++i) {
    float u = uv[i][0], t = uv[i][1];
    if (pretransformed)
      v[i] = {clip_space ? u * W : u * W - 0.5f, clip_space ? t * H : t * H - 0.5f, 0, 1, u, t};
    else if (clip_space)
      v[i] = {u * 2 - 1, 1 - t * 2, 0, 1, u, t};
    else
      v[i] = {u * 2 - 1 - 1 / W, 1 - t * 2 + 1 / H, 0, 1, u, t};
  }
  return v;
}

std::string draw_with(Renderer& renderer, GLuint program, const GLuint ubo[2],
                      const StageBinding& vs, const StageBinding& ps, bool generated_vertex,
                      const QuadVertex* vertices, size_t count, bool strip,
                      const std::vector<VertexElement>* layout, const float* data,
                      const IndexedSource* indexed) {
  const Gl& g = renderer.gl();
  if (indexed) layout = &indexed->vertices->layout();
  const Viewport& vp = renderer.viewport();
  float W = float(std::max(1u, vp.width)), H = float(std::max(1u, vp.height));
  renderer.apply_states();
  // Render targets 1..3 the pixel shader writes no colour to keep their contents, as in D3D9
  // (Wine's multiple_rendertargets_test); GL leaves unwritten fragment outputs undefined.
  bool masked = false;
  for (uint32_t i = 1; i < 4; ++i) {
    const std::vector<uint32_t>& written = ps.stage->reflection.color_outputs;
    if (!renderer.render_target(i) || std::find(written.begin(), written.end(), i) != written.end())
      continue;
    g.ColorMaski(i, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    masked = true;
  }
  g.UseProgram(program);
  // fx9's own uniforms: the render-target size and the alpha test.
  auto patch = [&](const fx::StageReflection& r, std::vector<uint8_t>& block, const char* name,
                   std::array<float, 4> v) {
    for (const fx::UniformField& f : r.globals.fields)
      if (f.internal && f.name == name && f.offset + 16 <= block.size())
        std::memcpy(&block[f.offset], v.data(), 16);
  };
  patch(vs.stage->reflection, *vs.block, "fx9_RenderTargetSize", {W, H, 1.0f / W, 1.0f / H});
  // The fixed-function vertex stage takes its material colours from the vertex only when the
  // vertex has them, as D3D9 does with ColorVertex.
  auto has = [&](const char* semantic) {
    if (!layout) return 0.0f;
    for (const VertexElement& e : *layout)
      if (canonical_semantic(e.semantic) == semantic) return 1.0f;
    return 0.0f;
  };
  patch(vs.stage->reflection, *vs.block, "fx9_VertexColors", {has("COLOR0"), has("COLOR1"), 0, 0});
  // How many components each TEXCOORDn of the vertex has: the fixed-function texture transform
  // extends them as D3D9 does. fx9's own quad gives TEXCOORD0 as (u, v).
  std::array<float, 8> sizes{};
  if (!layout) sizes[0] = 2;
  for (const VertexElement& e : layout ? *layout : std::vector<VertexElement>{}) {
    std::string sem = canonical_semantic(e.semantic);
    if (sem.rfind("TEXCOORD", 0) == 0 && sem.size() == 9 && sem[8] >= '0' && sem[8] <= '7')
      sizes[size_t(sem[8] - '0')] = float(e.components);
  }
  patch(vs.stage->reflection, *vs.block, "fx9_TexCoordSizes0", {sizes[0], sizes[1], sizes[2], sizes[3]});
  patch(vs.stage->reflection, *vs.block, "fx9_TexCoordSizes1", {sizes[4], sizes[5], sizes[6], sizes[7]});
  // The device's SetTransform matrices, for fixed-function passes that set no transform state.
  for (const fx::UniformField& f : vs.stage->reflection.globals.fields) {
    static const std::pair<const char*, uint32_t> kTransforms[] = {
        {"fx9_DeviceWorld", 256},    {"fx9_DeviceView", 2},       {"fx9_DeviceProjection", 3},
        {"fx9_DeviceTexture0", 16},  {"fx9_DeviceTexture1", 17},  {"fx9_DeviceTexture2", 18},
        {"fx9_DeviceTexture3", 19},  {"fx9_DeviceTexture4", 20},  {"fx9_DeviceTexture5", 21},
        {"fx9_DeviceTexture6", 22},  {"fx9_DeviceTexture7", 23},  {"fx9_DeviceWorld1", 257},
        {"fx9_DeviceWorld2", 258},   {"fx9_DeviceWorld3", 259}};
    for (auto [name, state] : kTransforms) {
      if (!f.internal || f.name != name || !f.is_matrix) continue;
      const std::array<float, 16>& m = renderer.transform(state);
      for (uint32_t r = 0; r < 4; ++r)
        for (uint32_t c = 0; c < 4; ++c) {
          uint32_t at = f.offset + matrix_element_offset(f, r, c);
          if (at + 4 <= vs.block->size()) std::memcpy(&(*vs.block)[at], &m[r * 4 + c], 4);
        }
    }
  }
  // D3D10 texture objects' GetDimensions and Load read the bound texture's size.
  for (int stage = 0; stage < 2; ++stage) {
    const fx::StageReflection& r = stage == 0 ? vs.stage->reflection : ps.stage->reflection;
    std::vector<uint8_t>& block = stage == 0 ? *vs.block : *ps.block;
    for (const fx::UniformField& f : r.globals.fields) {
      if (!f.internal || f.name.rfind(fx::kTextureSizePrefix, 0) != 0) continue;
      const ParameterStore& params = stage == 0 ? *vs.params : *ps.params;
      Handle h = params.by_name(kNoHandle, f.name.substr(std::strlen(fx::kTextureSizePrefix)));
      const Texture* t = h == kNoHandle ? nullptr : params.at(h).texture;
      std::array<float, 4> size = {0, 0, 0, 0};
      if (t) size = {float(t->width()), float(t->height()), float(t->depth()), float(t->levels())};
      patch(r, block, f.name.c_str(), size);
    }
  }
  const RenderStates& rs = renderer.states();
  patch(ps.stage->reflection, *ps.block, "fx9_AlphaTest",
        {rs.get(15) ? float(rs.get(25)) : 0.0f, float(rs.get(24) & 0xff) / 255.0f, 0, 0});
  vs.params->overlay_device_constants(vs.stage->reflection, *vs.block,
                                      renderer.constants(ShaderStage::Vertex), ShaderStage::Vertex,
                                      vs.since);
  ps.params->overlay_device_constants(ps.stage->reflection, *ps.block,
                                      renderer.constants(ShaderStage::Pixel), ShaderStage::Pixel,
                                      ps.since);
  for (int stage = 0; stage < 2; ++stage) {
    const auto& block = stage == 0 ? *vs.block : *ps.block;
    if (block.empty()) continue;
    g.BindBuffer(GL_UNIFORM_BUFFER, ubo[stage]);
    g.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size()), block.data(), GL_STREAM_DRAW);
    g.BindBufferBase(GL_UNIFORM_BUFFER, GLuint(stage), ubo[stage]);
  }
  vs.samplers->bind(*vs.effect, *vs.params, renderer, {&vs.stage->reflection}, vs.overrides);
  ps.samplers->bind(*ps.effect, *ps.params, renderer, {&ps.stage->reflection}, ps.overrides);
  g.BindVertexArray(renderer.quad_vao());
  uint32_t stride = 0;
  if (layout)
    for (const VertexElement& e : *layout) stride += e.components;
  if (indexed) {
    // The buffers stay where they are: the attributes point into the vertex buffer, the
    // element binding (VAO state) is taken off again after the draw.
    g.BindBuffer(GL_ARRAY_BUFFER, indexed->vertices->id());
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexed->indices->id());
  } else {
    g.BindBuffer(GL_ARRAY_BUFFER, renderer.quad_vbo());
    if (layout)
      g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * stride * sizeof(float)), data,
                   GL_STREAM_DRAW);
    else
      g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * sizeof(QuadVertex)), vertices,
                   GL_STREAM_DRAW);
  }
  for (const fx::StageInput& in : vs.stage->reflection.inputs) {
    GLuint loc = in.location;
    const VertexElement* element = nullptr;
    uint32_t offset = 0;
    if (layout)
      for (const VertexElement& e : *layout) {
        if (canonical_semantic(e.semantic) == in.semantic) {
          element = &e;
          break;
        }
        offset += e.components;
      }
    if (element) {
      g.EnableVertexAttribArray(loc);
      g.VertexAttribPointer(loc, GLint(element->components), GL_FLOAT, GL_FALSE,
                            GLsizei(stride * sizeof(float)),
                            reinterpret_cast<const void*>(size_t(offset) * sizeof(float)));
    } else if (!layout && (in.semantic == "POSITION0" || in.semantic == "TEXCOORD0")) {
      g.EnableVertexAttribArray(loc);
      bool pos = in.semantic == "POSITION0";
      g.VertexAttribPointer(loc, pos ? 4 : 2, GL_FLOAT, GL_FALSE, sizeof(QuadVertex),
                            reinterpret_cast<const void*>(pos ? 0 : 4 * sizeof(float)));
    } else if (in.semantic == "COLOR0" && generated_vertex) {
      // A pre-transformed quad without a diffuse colour is opaque white in D3D9 (the FVF
      // default), as SpriteBatch-style pixel shaders multiplying by COLOR0 expect.
      g.DisableVertexAttribArray(loc);
      g.VertexAttrib4f(loc, 1, 1, 1, 1);
    } else {
      // Streams the quad does not carry read D3D9's default (0, 0, 0, 1).
      g.DisableVertexAttribArray(loc);
      g.VertexAttrib4f(loc, 0, 0, 0, 1);
    }
  }
  if (indexed) {
    bool wide = indexed->indices->format() == IndexFormat::Index32;
    size_t offset = size_t(indexed->first_index) * (wide ? 4 : 2);
    g.DrawElements(GL_TRIANGLES, GLsizei(indexed->index_count),
                   wide ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT,
                   reinterpret_cast<const void*>(offset));
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  } else {
    g.DrawArrays(strip ? GL_TRIANGLE_STRIP : GL_TRIANGLES, 0, GLsizei(count));
  }
  for (const fx::StageInput& in : vs.stage->reflection.inputs)
    g.DisableVertexAttribArray(in.location);
  g.BindVertexArray(0);
  if (masked) renderer.invalidate_gl_state();  // the next draw sets the render states' masks again
  return take_gl_errors(g);
}

}  // namespace rt
