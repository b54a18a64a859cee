#include <spirv_cross/spirv_glsl.hpp>

#include <algorithm>
#include <cstdlib>

#include "spirv_backends.h"
#include "spirv_interface.h"

namespace fx {

namespace {

ScalarKind scalar_of(const spirv_cross::SPIRType& t) {
  using B = spirv_cross::SPIRType::BaseType;
  switch (t.basetype) {
    case B::Int:
      return ScalarKind::Int;
    case B::UInt:
      return ScalarKind::Uint;
    case B::Boolean:
      return ScalarKind::Bool;
    case B::Struct:
      return ScalarKind::Struct;
    default:
      return ScalarKind::Float;
  }
}

void reflect_members(const spirv_cross::CompilerGLSL& c, const spirv_cross::SPIRType& st,
                     std::vector<UniformField>& out) {
  for (uint32_t i = 0; i < st.member_types.size(); ++i) {
    const spirv_cross::SPIRType& mt = c.get_type(st.member_types[i]);
    UniformField f;
    f.name = c.get_member_name(st.self, i);
    f.scalar = scalar_of(mt);
    f.offset = c.type_struct_member_offset(st, i);
    f.size = uint32_t(c.get_declared_struct_member_size(st, i));
    if (!mt.array.empty()) {
      f.array_size = mt.array[0];
      f.array_stride = c.type_struct_member_array_stride(st, i);
    }
    if (mt.columns > 1) {
      f.is_matrix = true;
      f.matrix_stride = c.type_struct_member_matrix_stride(st, i);
      f.row_major = c.has_member_decoration(st.self, i, spv::DecorationRowMajor);
      // GLSL terms (matCxR); the translator replaces them with the HLSL declaration's.
      f.rows = mt.vecsize;
      f.cols = mt.columns;
    } else {
      f.cols = mt.vecsize;
    }
    if (f.name.rfind("fx9_uniform_", 0) == 0) f.name = f.name.substr(12);
    f.internal = f.name.rfind("fx9_", 0) == 0;
    if (mt.basetype == spirv_cross::SPIRType::Struct) reflect_members(c, mt, f.members);
    out.push_back(std::move(f));
  }
}

std::string semantic_of(const spirv_cross::CompilerGLSL& c, spirv_cross::ID id) {
  std::string s = c.get_decoration_string(id, spv::DecorationHlslSemanticGOOGLE);
  return normalize_semantic(s);
}

}  // namespace

uint32_t varying_location(const std::string& semantic) {
  // Semantic name and index: TEXCOORD3 -> ("TEXCOORD", 3).
  size_t digits = semantic.find_last_not_of("0123456789") + 1;
  std::string name = semantic.substr(0, digits);
  uint32_t index = digits < semantic.size() ? uint32_t(std::stoul(semantic.substr(digits))) : 0;
  if (name == "TEXCOORD") return std::min(index, 15u);
  if (name == "COLOR") return 16 + std::min(index, 3u);
  static const char* kOthers[] = {"FOG", "PSIZE", "NORMAL", "TANGENT", "BINORMAL", "POSITION",
                                  "BLENDWEIGHT", "BLENDINDICES", "DEPTH"};
  for (uint32_t i = 0; i < std::size(kOthers); ++i)
    if (name == kOthers[i]) return 20 + 4 * i + std::min(index, 3u);
  return 60 + uint32_t(std::hash<std::string>{}(semantic) % 4);
}

StageReflection prepare_fx9_interface(
    spirv_cross::CompilerGLSL& c, Stage stage,
    const std::vector<std::pair<std::string, uint32_t>>& sampler_units, bool located_varyings) {
  StageReflection r;
  spirv_cross::ShaderResources res = c.get_shader_resources();
  const bool vs = stage == Stage::Vertex;
  for (const spirv_cross::Resource& ub : res.uniform_buffers) {
    const spirv_cross::SPIRType& t = c.get_type(ub.base_type_id);
    r.has_globals = true;
    r.globals.name = vs ? "fx9_VSGlobals" : "fx9_PSGlobals";
    r.globals.binding = vs ? 0 : 1;
    r.globals.size = uint32_t(c.get_declared_struct_size(t));
    reflect_members(c, t, r.globals.fields);
    c.set_name(ub.base_type_id, r.globals.name);
    c.unset_decoration(ub.id, spv::DecorationDescriptorSet);
    c.set_decoration(ub.id, spv::DecorationBinding, r.globals.binding);
  }
  for (const spirv_cross::Resource& s : res.sampled_images) {
    std::string name = c.get_name(s.id);
    auto it = std::find_if(sampler_units.begin(), sampler_units.end(),
                           [&](const auto& p) { return p.first == name; });
    SamplerBinding b;
    b.name = name;
    b.unit = it == sampler_units.end() ? 0 : it->second;
    const spirv_cross::SPIRType& t = c.get_type(s.type_id);
    if (!t.array.empty()) b.array_size = t.array[0];
    switch (t.image.dim) {
      case spv::Dim1D:
        b.glsl_type = "sampler1D";
        break;
      case spv::Dim3D:
        b.glsl_type = "sampler3D";
        break;
      case spv::DimCube:
        b.glsl_type = "samplerCube";
        break;
      default:
        b.glsl_type = "sampler2D";
        break;
    }
    c.unset_decoration(s.id, spv::DecorationDescriptorSet);
    c.set_decoration(s.id, spv::DecorationBinding, b.unit);
    r.samplers.push_back(b);
  }
  // A varying: v_<SEMANTIC>, linked by name, or at its semantic's location.
  auto place_varying = [&](spirv_cross::ID id, const std::string& sem) {
    Varying v{sem, "v_" + sem};
    c.set_name(id, v.glsl_name);
    if (located_varyings)
      c.set_decoration(id, spv::DecorationLocation, varying_location(sem));
    else
      c.unset_decoration(id, spv::DecorationLocation);
    return v;
  };
  for (const spirv_cross::Resource& in : res.stage_inputs) {
    std::string sem = semantic_of(c, in.id);
    if (vs) {
      StageInput a;
      a.semantic = sem;
      a.glsl_name = "a_" + sem;
      a.location = c.get_decoration(in.id, spv::DecorationLocation);
      a.components = c.get_type(in.type_id).vecsize;
      c.set_name(in.id, a.glsl_name);
      r.inputs.push_back(a);
    } else {
      r.varyings_in.push_back(place_varying(in.id, sem));
    }
  }
  for (const spirv_cross::Resource& o2 : res.stage_outputs) {
    std::string sem = semantic_of(c, o2.id);
    if (vs) {
      r.varyings_out.push_back(place_varying(o2.id, sem));
    } else if (sem.rfind("COLOR", 0) == 0) {
      uint32_t index = uint32_t(std::stoul(sem.substr(5)));
      c.set_name(o2.id, "fx9_Color" + std::to_string(index));
      c.set_decoration(o2.id, spv::DecorationLocation, index);
      r.color_outputs.push_back(index);
    }
  }
  for (const spirv_cross::BuiltInResource& b : res.builtin_outputs)
    if (b.builtin == spv::BuiltInFragDepth) r.writes_depth = true;
  std::sort(r.inputs.begin(), r.inputs.end(),
            [](const auto& a, const auto& b) { return a.location < b.location; });
  std::sort(r.color_outputs.begin(), r.color_outputs.end());
  return r;
}

std::string annotate_lines(const std::string& text, const std::vector<SourceLoc>& origins) {
  std::string out;
  SourceLoc last;
  size_t comment_at = std::string::npos;  // where the last line written, a comment, starts
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    size_t hash = line.find_first_not_of(" \t");
    if (line.find("GL_GOOGLE_cpp_style_line_directive") != std::string::npos) continue;
    if (hash == std::string::npos || line.compare(hash, 5, "#line") != 0) {
      out += line + "\n";
      comment_at = std::string::npos;
      continue;
    }
    unsigned long n = std::strtoul(line.c_str() + hash + 5, nullptr, 10);
    if (n == 0 || n > origins.size() || !origins[n - 1].valid() || origins[n - 1] == last) continue;
    last = origins[n - 1];
    // Directives with no code between them: only the last one names the code that follows.
    if (comment_at != std::string::npos) out.resize(comment_at);
    comment_at = out.size();
    out += line.substr(0, hash) + "// source: #" + std::to_string(last.file) + ":" +
           std::to_string(last.line) + "\n";
  }
  return out;
}

std::optional<GlslOutput> spirv_to_glsl(
    std::vector<uint32_t> spirv, Stage stage,
    const std::vector<std::pair<std::string, uint32_t>>& sampler_units, SourceLoc at,
    Diagnostics& diags, bool line_directives) {
  try {
    GlslOutput out;
    out.spirv = spirv;
    spirv_cross::CompilerGLSL c(std::move(spirv));
    spirv_cross::CompilerGLSL::Options o = c.get_common_options();
    o.version = 450;
    o.es = false;
    o.vulkan_semantics = false;
    o.enable_420pack_extension = true;
    o.separate_shader_objects = false;
    o.emit_line_directives = line_directives;
    c.set_common_options(o);
    out.reflection = prepare_fx9_interface(c, stage, sampler_units);
    out.glsl = c.compile();
    return out;
  } catch (const spirv_cross::CompilerError& e) {
    diags.error(at,
                std::string("SPIRV-Cross could not translate this shader to GLSL: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace fx
