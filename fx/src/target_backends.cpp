#include <spirv_cross/spirv_hlsl.hpp>
#include <spirv_cross/spirv_msl.hpp>

#include <algorithm>
#include <memory>

#include "fx/targets.h"
#include "hlsl_emitter.h"
#include "spirv_backends.h"
#include "spirv_interface.h"

namespace fx {

namespace {

struct TargetInfo {
  Target target;
  const char* name;
};
constexpr TargetInfo kTargets[] = {{Target::Glsl450, "glsl450"}, {Target::Glsl330, "glsl330"},
                                   {Target::Es300, "es300"},     {Target::Es100, "es100"},
                                   {Target::Spirv, "spirv"},     {Target::Msl, "msl"},
                                   {Target::Hlsl, "hlsl"}};

std::vector<std::pair<std::string, uint32_t>> sampler_units(const StageReflection& r) {
  std::vector<std::pair<std::string, uint32_t>> units;
  for (const SamplerBinding& s : r.samplers) units.push_back({s.name, s.unit});
  return units;
}

bool has_internal(const StageReflection& r, const char* name) {
  return std::any_of(r.globals.fields.begin(), r.globals.fields.end(),
                     [&](const UniformField& f) { return f.internal && f.name == name; });
}

// What every target's host provides, from the stage's own reflection.
std::vector<std::string> common_conventions(const StageProgram& p) {
  std::vector<std::string> out;
  const StageReflection& r = p.reflection;
  if (has_internal(r, "fx9_RenderTargetSize"))
    out.push_back(
        "set fx9_RenderTargetSize to the render target's (width, height, 1/width, 1/height): the "
        "vertex epilogue uses it to put pixel centres where D3D9 has them");
  if (has_internal(r, "fx9_AlphaTest"))
    out.push_back(
        "set fx9_AlphaTest to (D3DRS_ALPHAFUNC when alpha testing is on else 0, "
        "D3DRS_ALPHAREF / 255, 0, 0): the pixel stage discards as D3D9's alpha test");
  if (!r.samplers.empty())
    out.push_back(
        "sampler states (filters, address modes, border colour, LOD bias, anisotropy, sRGB) are "
        "the host's to set from the effect's sampler_state blocks (fx9 translate --json)");
  out.push_back(
      "render states (blend, depth, stencil, culling, colour writes) are the host's to set "
      "from the pass's states");
  return out;
}

std::string binding_list(const StageReflection& r) {
  std::string out;
  if (r.has_globals) out += r.globals.name + " at binding " + std::to_string(r.globals.binding);
  for (const SamplerBinding& s : r.samplers)
    out += (out.empty() ? "" : ", ") + s.name + " at unit " + std::to_string(s.unit);
  return out;
}

// With TranslateOptions::annotate, the #line lines as comments naming the source line.
std::string annotated(const std::string& text, const StageProgram& p) {
  return p.hlsl_origins.empty() ? text : annotate_lines(text, p.hlsl_origins);
}

std::string glsl_extension(Stage stage, const char* suffix) {
  return std::string(stage == Stage::Vertex ? ".vert" : ".frag") + suffix;
}

// A stage's output without its text yet: file ending and conventions, the target's own first.
TargetStage staged(const StageProgram& p, const char* suffix, const std::string& first_convention) {
  TargetStage out;
  out.extension = glsl_extension(p.stage, suffix);
  out.host_conventions = common_conventions(p);
  out.host_conventions.insert(out.host_conventions.begin(), first_convention);
  return out;
}

// `c`'s output for `p` (annotated when `p` carries line origins).
TargetStage compiled(spirv_cross::CompilerGLSL& c, const StageProgram& p, const char* suffix,
                     const std::string& first_convention) {
  spirv_cross::CompilerGLSL::Options o = c.get_common_options();
  o.emit_line_directives = !p.hlsl_origins.empty();
  c.set_common_options(o);
  TargetStage out = staged(p, suffix, first_convention);
  out.text = annotated(c.compile(), p);
  return out;
}

// GLSL 3.30 and the ES versions: no glClipControl there, so the vertex stage flips y and maps
// z itself (SPIRV-Cross's flip_vert_y and fixup_clipspace), and rows come out D3D9's way round
// in a framebuffer object.
TargetStage to_old_glsl(const StageProgram& p, Target target) {
  spirv_cross::CompilerGLSL c(p.spirv);
  StageReflection r = prepare_fx9_interface(c, p.stage, sampler_units(p.reflection));
  spirv_cross::CompilerGLSL::Options o = c.get_common_options();
  o.es = target != Target::Glsl330;
  o.version = target == Target::Glsl330 ? 330 : target == Target::Es300 ? 300 : 100;
  o.vulkan_semantics = false;
  o.enable_420pack_extension = false;
  o.separate_shader_objects = false;
  o.vertex.flip_vert_y = true;
  o.vertex.fixup_clipspace = true;
  o.fragment.default_float_precision = spirv_cross::CompilerGLSL::Options::Highp;
  o.fragment.default_int_precision = spirv_cross::CompilerGLSL::Options::Highp;
  if (target == Target::Es100) o.emit_uniform_buffer_as_plain_uniforms = true;
  c.set_common_options(o);
  const char* suffix = target == Target::Glsl330 ? ".glsl330"
                       : target == Target::Es300 ? ".es300"
                                                 : ".es100";
  TargetStage out = compiled(
      c, p, suffix,
      "no glClipControl needed: this vertex stage flips y and maps z from [0, w] to [-w, w] "
      "itself; render into a framebuffer object, whose row 0 is then D3D9's top row (a window "
      "shows it upside down: blit it with the rows swapped); the flip mirrors the winding, so "
      "D3D9's clockwise front faces are glFrontFace(GL_CCW), GL's default");
  // SPIRV-Cross emits some constructs the older dialects lack (integer min, dynamic indexing in
  // ES 1.00) without complaint: what glslang does not accept is an error here, not the host's.
  std::string invalid = check_glsl(out.text, p.stage);
  if (!invalid.empty())
    throw spirv_cross::CompilerError("the " + std::string(target_name(target)) +
                                     " it emits does not compile (" + invalid + ")");
  if (target == Target::Es100)
    out.host_conventions.push_back(
        "GLSL ES 1.00 has no uniform blocks or binding layouts: set each uniform by name "
        "(glUniform*), samplers with glUniform1i, vertex inputs with glBindAttribLocation "
        "(a_<SEMANTIC>)");
  else
    out.host_conventions.push_back(
        "no binding layouts in this GLSL version: glUniformBlockBinding and glUniform1i for " +
        binding_list(r));
  return out;
}

TargetStage to_msl(const StageProgram& p) {
  spirv_cross::CompilerMSL c(p.spirv);
  prepare_fx9_interface(c, p.stage, sampler_units(p.reflection), true);
  spirv_cross::CompilerMSL::Options mo = c.get_msl_options();
  mo.platform = spirv_cross::CompilerMSL::Options::macOS;
  mo.set_msl_version(2, 0);
  c.set_msl_options(mo);
  TargetStage out = compiled(c, p, ".metal",
                             "Metal's clip space, [0, 1] depth and top-left origin are D3D9's: "
                             "no flip, clockwise front faces (MTLWindingClockwise); varyings "
                             "sit at locations by semantic (TEXCOORDn = n)");
  spirv_cross::ShaderResources res = c.get_shader_resources();
  std::string bindings;
  for (const auto& ub : res.uniform_buffers)
    bindings += c.get_name(ub.base_type_id) + " [[buffer(" +
                std::to_string(c.get_automatic_msl_resource_binding(ub.id)) + ")]] ";
  for (const auto& s : res.sampled_images)
    bindings += c.get_name(s.id) + " [[texture(" +
                std::to_string(c.get_automatic_msl_resource_binding(s.id)) + ")]] [[sampler(" +
                std::to_string(c.get_automatic_msl_resource_binding_secondary(s.id)) + ")]] ";
  if (!bindings.empty()) out.host_conventions.push_back("argument indices: " + bindings);
  return out;
}

TargetStage to_hlsl(const StageProgram& p) {
  spirv_cross::CompilerHLSL c(p.spirv);
  StageReflection r = prepare_fx9_interface(c, p.stage, sampler_units(p.reflection), true);
  spirv_cross::CompilerHLSL::Options ho = c.get_hlsl_options();
  ho.shader_model = 50;
  ho.point_size_compat = true;  // PSIZE: D3D11 has no point size; the write is dropped
  c.set_hlsl_options(ho);
  return compiled(c, p, ".hlsl",
                  "HLSL for Shader Model 5.0 (D3D11): D3D's clip conventions and clockwise front "
                  "faces, no flip; constant buffers and textures at their binding numbers (" +
                      binding_list(r) + ")");
}

// Vulkan: glslang's module as it is, with each varying moved to its semantic's location so that
// the two stages, compiled apart, meet (OpDecorate ... Location rewritten in place).
TargetStage to_spirv(const StageProgram& p) {
  std::vector<uint32_t> module = p.spirv;
  spirv_cross::Compiler c(p.spirv);
  spirv_cross::ShaderResources res = c.get_shader_resources();
  std::vector<std::pair<uint32_t, uint32_t>> moves;  // variable id -> location
  auto add = [&](const spirv_cross::SmallVector<spirv_cross::Resource>& list) {
    for (const auto& v : list) {
      std::string sem =
          normalize_semantic(c.get_decoration_string(v.id, spv::DecorationHlslSemanticGOOGLE));
      moves.push_back({v.id, varying_location(sem)});
    }
  };
  if (p.stage == Stage::Vertex)
    add(res.stage_outputs);
  else
    add(res.stage_inputs);
  for (size_t i = 5; i < module.size();) {  // after the five-word header
    uint32_t words = module[i] >> 16, opcode = module[i] & 0xffff;
    if (words == 0) break;
    if (opcode == uint32_t(spv::OpDecorate) && words >= 4 &&
        module[i + 2] == uint32_t(spv::DecorationLocation))
      for (const auto& [id, location] : moves)
        if (module[i + 1] == id) module[i + 3] = location;
    i += words;
  }
  TargetStage out = staged(
      p, ".spv",
      "Vulkan 1.0 SPIR-V: Vulkan's clip space has y down, so give the viewport a negative "
      "height (Vulkan 1.1 / VK_KHR_maintenance1) for D3D9's y up, with which D3D9's front "
      "faces are VK_FRONT_FACE_CLOCKWISE; depth [0, 1] is D3D9's; "
      "descriptor set 0 with glslang's bindings; varyings at locations by semantic (TEXCOORDn = "
      "n)");
  out.binary = std::move(module);
  return out;
}

}  // namespace

bool parse_target(const std::string& name, Target& target) {
  for (const TargetInfo& t : kTargets)
    if (name == t.name) {
      target = t.target;
      return true;
    }
  return false;
}

const char* target_name(Target target) {
  for (const TargetInfo& t : kTargets)
    if (t.target == target) return t.name;
  return "?";
}

std::string target_names() {
  std::string out;
  for (const TargetInfo& t : kTargets) out += std::string(out.empty() ? "" : "|") + t.name;
  return out;
}

std::optional<TargetStage> cross_compile(const StageProgram& stage, Target target,
                                         std::string& error) {
  if (target == Target::Glsl450) {
    TargetStage out = staged(stage, "",
                             "glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE) for D3D9's origin "
                             "and depth range, and glFrontFace(GL_CW) for its clockwise front "
                             "faces (fx9's runtime sets both); " +
                                 binding_list(stage.reflection) + " by layout(binding)");
    out.text = stage.glsl;
    return out;
  }
  if (stage.spirv.empty()) {
    error = "no SPIR-V for this stage (it came from the translation cache)";
    return std::nullopt;
  }
  try {
    switch (target) {
      case Target::Glsl330:
      case Target::Es300:
      case Target::Es100:
        return to_old_glsl(stage, target);
      case Target::Msl:
        return to_msl(stage);
      case Target::Hlsl:
        return to_hlsl(stage);
      case Target::Spirv:
        return to_spirv(stage);
      case Target::Glsl450:
        break;
    }
  } catch (const spirv_cross::CompilerError& e) {
    error = std::string("SPIRV-Cross cannot express this stage in ") + target_name(target) + ": " +
            e.what();
    return std::nullopt;
  }
  error = "unknown target";
  return std::nullopt;
}

}  // namespace fx
