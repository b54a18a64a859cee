#include "scene/resources.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <system_error>

#include "annotations.h"
#include "runtime/texture_file.h"

namespace scene {

namespace fs = std::filesystem;
using detail::find_annotation;
using detail::lower;
using detail::normalise;
using Status = ResourceBinding::Status;

namespace {

// ---- the tables -------------------------------------------------------------------------

// Annotations naming a texture's file, in the order a host looked at them.
constexpr const char* kFileAnnotations[] = {
    "ResourceName",        // DXSAS 0.86, RenderMonkey's and the SDK samples' exports
    "File",                // FX Composer 1
    "Filename",            //
    "FileName",            //
    "name",                // EffectEdit (DirectX SDK)
    "SasResourceAddress",  // SAS 1.0
};
// Annotations giving the texture's type, and their values.
constexpr const char* kTypeAnnotations[] = {"ResourceType", "TextureType", "type"};
struct TypeSpelling {
  const char* spelling;
  rt::TextureType type;
};
constexpr TypeSpelling kTypes[] = {
    {"2d", rt::TextureType::Tex2D},  {"1d", rt::TextureType::Tex2D},
    {"cube", rt::TextureType::Cube}, {"cubemap", rt::TextureType::Cube},
    {"3d", rt::TextureType::Tex3D},  {"volume", rt::TextureType::Tex3D},
};
// Procedural textures: the fill function, its target, the size.
constexpr const char* kFunctionAnnotations[] = {"function", "TextureShader"};
// Words in a texture's name or annotations that make its placeholder a flat normal map.
constexpr const char* kNormalMapWords[] = {"normal", "bump", "nmap", "nrm"};
// Sampling intrinsics that fix the type of the texture their sampler reads.
struct Intrinsic {
  const char* prefix;
  rt::TextureType type;
};
constexpr Intrinsic kIntrinsics[] = {{"texcube", rt::TextureType::Cube},
                                     {"tex3d", rt::TextureType::Tex3D},
                                     {"tex2d", rt::TextureType::Tex2D},
                                     {"tex1d", rt::TextureType::Tex2D}};

const char* type_name(rt::TextureType t) {
  return t == rt::TextureType::Cube ? "Cube" : t == rt::TextureType::Tex3D ? "3D" : "2D";
}

std::optional<rt::TextureType> dim_type(fx::TextureDim d) {
  switch (d) {
    case fx::TextureDim::Tex1D:
    case fx::TextureDim::Tex2D:
      return rt::TextureType::Tex2D;
    case fx::TextureDim::Tex3D:
      return rt::TextureType::Tex3D;
    case fx::TextureDim::Cube:
      return rt::TextureType::Cube;
    default:
      return std::nullopt;
  }
}

// What each texture's samplers say about its type: the sampler's declared type (samplerCUBE),
// else how the shaders read the sampler (texCUBE(s, ...), tex3D(s, ...)).
std::map<std::string, rt::TextureType> sampled_types(const fx::Effect& fx) {
  std::map<std::string, rt::TextureType> by_sampler;
  const auto& tok = fx.tokens;
  for (size_t i = 0; i + 2 < tok.size(); ++i) {
    if (!tok[i + 1].is("(")) continue;
    std::string name = lower(tok[i].text);
    for (const Intrinsic& in : kIntrinsics)
      if (name.rfind(in.prefix, 0) == 0) by_sampler.emplace(tok[i + 2].text, in.type);
  }
  std::map<std::string, rt::TextureType> by_texture;
  for (const fx::Variable& v : fx.variables) {
    if (v.type.base != fx::BaseType::Sampler) continue;
    for (uint32_t k = 0; k < fx::sampler_state_count(v); ++k) {
      const fx::Expr* t = fx::sampler_texture(v, k);
      if (!t) continue;
      const fx::Expr& n = t->kind == fx::Expr::Kind::Index ? *t->children[0] : *t;
      std::optional<rt::TextureType> type = dim_type(v.type.dim);
      if (!type)
        if (auto it = by_sampler.find(v.name); it != by_sampler.end()) type = it->second;
      if (type) by_texture.emplace(n.text, *type);
    }
  }
  return by_texture;
}

std::optional<std::string> string_annotation(const rt::Effect& e, rt::Handle h,
                                             const std::string& param, const char* name) {
  auto a = find_annotation(e, h, param, name);
  if (a && a->type == "string" && !a->string.empty()) return a->string;
  return std::nullopt;
}

float number_annotation(const rt::Effect& e, rt::Handle h, const std::string& param,
                        const char* name, size_t index = 0) {
  auto a = find_annotation(e, h, param, name);
  return a && a->numbers.size() > index ? a->numbers[index] : 0.0f;
}

// `name` in `dir`, compared case-insensitively when the exact spelling is not there.
std::optional<fs::path> find_in(const fs::path& dir, const fs::path& relative) {
  std::error_code ec;
  fs::path exact = dir / relative;
  if (fs::is_regular_file(exact, ec)) return exact.lexically_normal();
  fs::path cur = dir;
  for (const fs::path& part : relative) {
    if (part == ".") continue;
    if (part == "..") {
      cur /= part;
      continue;
    }
    std::optional<fs::path> hit;
    for (fs::directory_iterator it(cur, ec), end; !ec && it != end; it.increment(ec))
      if (lower(it->path().filename().string()) == lower(part.string())) hit = it->path();
    if (!hit) return std::nullopt;
    cur = *hit;
  }
  return fs::is_regular_file(cur, ec) ? std::optional<fs::path>(cur.lexically_normal())
                                      : std::nullopt;
}

// The file an annotation names: the path as written (Windows separators turned), relative to
// each folder, then its file name alone in each folder (paths from the author's machine).
std::optional<fs::path> resolve(const std::string& requested, const std::vector<fs::path>& dirs) {
  std::string spelled = requested;
  std::replace(spelled.begin(), spelled.end(), '\\', '/');
  fs::path p(spelled);
  bool drive = spelled.size() > 1 && spelled[1] == ':';  // C:/... from Windows
  std::error_code ec;
  if (p.is_absolute() && fs::is_regular_file(p, ec)) return p;
  if (!p.is_absolute() && !drive)
    for (const fs::path& d : dirs)
      if (auto f = find_in(d, p)) return f;
  for (const fs::path& d : dirs)
    if (auto f = find_in(d, p.filename())) return f;
  return std::nullopt;
}

bool looks_like_normal_map(const rt::Effect& e, rt::Handle h, const std::string& param,
                           const std::string& requested) {
  std::string text = lower(param + " " + requested);
  if (auto ui = string_annotation(e, h, param, "UIName")) text += " " + lower(*ui);
  for (const char* w : kNormalMapWords)
    if (text.find(w) != std::string::npos) return true;
  return false;
}

// The fill function a texture names: a function, or a variable holding `compile tx_1_0 fn()`.
std::optional<std::string> fill_function(const rt::Effect& e, rt::Handle h,
                                         const std::string& param) {
  const fx::Effect& fx = *e.compiled().effect;
  for (const char* a : kFunctionAnnotations)
    if (auto name = string_annotation(e, h, param, a)) {
      const fx::Variable* v = fx.find_variable(*name);
      if (v && v->initializer && v->initializer->kind == fx::Expr::Kind::Compile)
        return v->initializer->name;
      return name;
    }
  return std::nullopt;
}

}  // namespace

// ---- procedural fill --------------------------------------------------------------------

std::unique_ptr<rt::Texture> fill_texture(rt::Effect& effect, rt::Renderer& renderer,
                                          const std::string& function, rt::TextureType type,
                                          uint32_t width, uint32_t height, uint32_t depth,
                                          rt::Format format, uint32_t levels,
                                          const fx::CompileOptions& compile, std::string& error) {
  const fx::CompiledEffect& compiled = effect.compiled();
  const fx::Function* fn = nullptr;
  for (const fx::Function* f : compiled.effect->find_functions(function))
    if (f->is_definition) fn = f;
  if (!fn) {
    error = "fill function '" + function + "' is not defined in the effect";
    return nullptr;
  }
  // D3DXFillTextureTX's signature: the coordinates (POSITION) and the texel size (PSIZE), in
  // any order; a texel returned as COLOR.
  std::string args;
  for (const fx::Param& p : fn->params) {
    std::string sem = normalise(p.semantic);
    uint32_t n = std::max(p.type.rows * p.type.cols, 1u);
    const char* sw = n == 1 ? ".x" : n == 2 ? ".xy" : n == 3 ? ".xyz" : "";
    std::string arg;
    if (sem == "position" || sem == "position0")
      arg = n >= 4 ? "float4(tx_fill_p, 0)" : std::string("tx_fill_p") + sw;
    else if (sem == "psize" || sem == "psize0")
      arg = n >= 4 ? "float4(tx_fill_texel, 0)" : std::string("tx_fill_texel") + sw;
    else {
      error = "fill function '" + function + "': parameter '" + p.name + "' has semantic '" +
              p.semantic + "' (a texture shader takes POSITION and PSIZE)";
      return nullptr;
    }
    args += (args.empty() ? "" : ", ") + arg;
  }
  uint32_t out = fn->return_type.rows * fn->return_type.cols;
  if (fn->return_type.base == fx::BaseType::Void || fn->return_type.base == fx::BaseType::Struct) {
    error = "fill function '" + function + "' must return a float1..float4 texel";
    return nullptr;
  }
  std::string value = "(" + function + "(" + args + "))";
  std::string texel = out >= 4   ? value
                      : out == 3 ? "float4(" + value + ", 1)"
                      : out == 2 ? "float4(" + value + ", 0, 1)"
                                 : "float4(" + value + ".xxx, 1)";
  // The coordinates of the texel centre this pixel stands for; cube faces as D3D9 lays them
  // out (+X, -X, +Y, -Y, +Z, -Z; t grows down the face).
  // (Names start with tx_fill_: the effect's own globals must not clash, and fx9_ names are
  // the runtime's own uniforms, which parameters never reach.)
  std::string coords;
  if (type == rt::TextureType::Cube)
    coords =
        "  float2 tx_fill_st = tx_fill_uv * 2 - 1;\n"
        "  float tx_fill_f = tx_fill_slice;\n"
        "  float3 tx_fill_p =\n"
        "      tx_fill_f < 0.5 ? float3(1, -tx_fill_st.y, -tx_fill_st.x) :\n"
        "      tx_fill_f < 1.5 ? float3(-1, -tx_fill_st.y, tx_fill_st.x) :\n"
        "      tx_fill_f < 2.5 ? float3(tx_fill_st.x, 1, tx_fill_st.y) :\n"
        "      tx_fill_f < 3.5 ? float3(tx_fill_st.x, -1, -tx_fill_st.y) :\n"
        "      tx_fill_f < 4.5 ? float3(tx_fill_st.x, -tx_fill_st.y, 1) :\n"
        "                        float3(-tx_fill_st.x, -tx_fill_st.y, -1);\n";
  else
    coords = "  float3 tx_fill_p = float3(tx_fill_uv, tx_fill_slice);\n";
  std::string source = compiled.sources.file(0).text + "\n// fx9: the texture shader '" +
                       function + "' over one level\n" +
                       "float tx_fill_slice;\n"
                       "float3 tx_fill_texel;\n"
                       "float4 tx_fill_ps(float2 tx_fill_uv : TEXCOORD0) : COLOR0 {\n" +
                       coords + "  return " + texel + ";\n}\n" +
                       "technique tx_fill { pass p0 { PixelShader = compile ps_3_0 tx_fill_ps(); } }\n";

  // A renderer of its own, so the application's targets and states stay as they were.
  rt::Renderer fill(renderer.device());
  fx::CompileOptions options = compile;
  options.technique = "tx_fill";
  options.pass.reset();
  std::string errors;
  auto fx =
      rt::Effect::create_from_memory(fill, compiled.sources.file(0).path, source, options, errors);
  if (!fx || fx->technique_count() == 0) {
    error = "fill function '" + function + "' does not compile:\n" + errors;
    renderer.invalidate_gl_state();
    return nullptr;
  }
  if (rt::Status s = fx->set_technique(fx->technique_by_name("tx_fill")); !s.ok) {
    error = s.message;
    renderer.invalidate_gl_state();
    return nullptr;
  }
  if (type == rt::TextureType::Cube) height = width;
  if (type != rt::TextureType::Tex3D) depth = 1;
  auto tex =
      std::make_unique<rt::Texture>(renderer.device(), type, format, width, height, depth, levels);
  rt::Handle slice = fx->parameter_by_name(rt::kNoHandle, "tx_fill_slice");
  rt::Handle texel_size = fx->parameter_by_name(rt::kNoHandle, "tx_fill_texel");
  auto fail = [&](std::string m) {
    error = "filling '" + function + "': " + m;
    renderer.invalidate_gl_state();
    return nullptr;
  };
  for (uint32_t level = 0; level < tex->levels(); ++level) {
    uint32_t w = std::max(1u, width >> level), h = std::max(1u, height >> level),
             d = std::max(1u, depth >> level);
    rt::Texture target(renderer.device(), rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, w, h);
    if (std::string e = fill.set_render_target(0, &target); !e.empty()) return fail(e);
    uint32_t layers = type == rt::TextureType::Cube ? 6 : d;
    // A volume level goes up in one piece: its slices stacked, h rows each.
    rt::Image volume;
    if (type == rt::TextureType::Tex3D) volume = rt::Image(w, h * d, 4);
    for (uint32_t layer = 0; layer < layers; ++layer) {
      // A volume slice's texel centres sit at w = (k + 0.5) / depth.
      float s = type == rt::TextureType::Tex3D ? (float(layer) + 0.5f) / float(d) : float(layer);
      if (rt::Status st = fx->set_float(slice, s); !st.ok) return fail(st.message);
      if (rt::Status st =
              fx->set_vector(texel_size, {1.0f / float(w), 1.0f / float(h), 1.0f / float(d), 0});
          !st.ok)
        return fail(st.message);
      uint32_t passes = 0;
      rt::Status st = fx->begin(&passes);
      if (st.ok) st = fx->begin_pass(0);
      if (st.ok) st = fx->draw_quad();
      if (st.ok) st = fx->end_pass();
      rt::Status ended = fx->end();
      if (!st.ok || !ended.ok) return fail(st.ok ? ended.message : st.message);
      rt::Image texels = fill.read_target(0).with_channels(4);
      if (texels.data.size() != size_t(w) * h * 4) return fail("the fill target read back wrong");
      if (type == rt::TextureType::Tex3D) {
        std::copy(texels.data.begin(), texels.data.end(),
                  volume.data.begin() + std::ptrdiff_t(size_t(layer) * w * h * 4));
      } else if (std::string e = tex->upload(texels, level, layer); !e.empty()) {
        return fail(e);
      }
    }
    if (type == rt::TextureType::Tex3D)
      if (std::string e = tex->upload(volume, level); !e.empty()) return fail(e);
  }
  renderer.invalidate_gl_state();
  return tex;
}

// ---- loading ----------------------------------------------------------------------------

Resources load_resources(rt::Effect& effect, rt::Renderer& renderer,
                         const ResourceOptions& options) {
  Resources out;
  const fx::CompiledEffect& compiled = effect.compiled();
  if (!compiled.effect) return out;
  const fx::Effect& fx = *compiled.effect;
  std::string effect_path = compiled.sources.size() ? compiled.sources.file(0).path : "";
  std::vector<fs::path> dirs;
  if (!options.effect_dir.empty())
    dirs.emplace_back(options.effect_dir);
  else
    dirs.push_back(fs::path(effect_path).parent_path().empty()
                       ? fs::path(".")
                       : fs::path(effect_path).parent_path());
  for (const std::string& d : options.search_dirs) dirs.emplace_back(d);
  std::map<std::string, rt::TextureType> sampled = sampled_types(fx);

  for (uint32_t i = 0; i < effect.parameter_count(); ++i) {
    rt::Handle h = effect.parameter(rt::kNoHandle, i);
    auto desc = effect.describe(h);
    const fx::Variable* v = desc ? fx.find_variable(desc->name) : nullptr;
    if (!v || v->type.base != fx::BaseType::Texture || desc->elements) continue;
    ResourceBinding line;
    line.parameter = h;
    line.name = desc->name;

    auto where = [&] { return effect_path + ": texture '" + desc->name + "': "; };

    // The type: an annotation, the declaration, the sampler that reads it; else 2D. Where the
    // annotation and the shader disagree the shader wins: D3D9 binds whatever the host loaded,
    // and a texture of another type than the sampler reads is a failed draw, not a picture
    // (DirectX SDK samples annotate 2D textures "CUBE").
    std::optional<rt::TextureType> type;
    auto read_as = sampled.find(desc->name);
    for (const char* a : kTypeAnnotations)
      if (!type)
        if (auto t = string_annotation(effect, h, desc->name, a))
          for (const TypeSpelling& ts : kTypes)
            if (normalise(*t) == ts.spelling) {
              type = ts.type;
              line.note = std::string(a) + " = \"" + *t + "\"";
              if (read_as != sampled.end() && read_as->second != ts.type) {
                out.warnings.push_back(where() + a + " = \"" + *t +
                                       "\", but the shader reads it as a " +
                                       type_name(read_as->second) + " texture: loading that");
                type = read_as->second;
                line.note += ", read as " + std::string(type_name(*type));
              }
            }
    if (!type && (type = dim_type(v->type.dim))) line.note = "declared " + v->type.name;
    if (!type && read_as != sampled.end()) {
      type = read_as->second;
      line.note = "read as a " + std::string(type_name(*type)) + " texture by its sampler";
    }
    line.type = type.value_or(rt::TextureType::Tex2D);

    std::unique_ptr<rt::Texture> tex;
    std::string requested;
    for (const char* a : kFileAnnotations)
      if (requested.empty()) requested = string_annotation(effect, h, desc->name, a).value_or("");

    if (auto fn = fill_function(effect, h, desc->name)) {
      line.requested = *fn;
      auto dims = find_annotation(effect, h, desc->name, "Dimensions");
      auto size = [&](const char* name, size_t dim) {
        float n = number_annotation(effect, h, desc->name, name);
        if (n <= 0 && dims && dims->numbers.size() > dim) n = dims->numbers[dim];
        if (n <= 0 && dim > 0 && dims && dims->numbers.size() == 1) n = dims->numbers[0];
        return n > 0 ? std::min(uint32_t(n), rt::kMaxImageSide) : options.procedural_size;
      };
      rt::Format format = rt::Format::A8R8G8B8;
      if (auto f = string_annotation(effect, h, desc->name, "Format");
          f && !rt::parse_format(*f, format))
        out.warnings.push_back(where() + "unknown Format \"" + *f + "\"; filling A8R8G8B8");
      uint32_t levels =
          uint32_t(std::max(0.0f, number_annotation(effect, h, desc->name, "MipLevels")));
      std::string error;
      tex = fill_texture(effect, renderer, *fn, line.type, size("width", 0), size("height", 1),
                         size("depth", 2), format, levels, options.compile, error);
      if (tex) {
        line.status = Status::Procedural;
        line.note =
            std::to_string(tex->width()) + "x" + std::to_string(tex->height()) +
            (line.type == rt::TextureType::Tex3D ? "x" + std::to_string(tex->depth()) : "") + ", " +
            std::to_string(tex->levels()) + " levels";
      } else {
        out.warnings.push_back(where() + error + "; using the placeholder");
        line.note = error;
      }
    } else if (!requested.empty()) {
      line.requested = requested;
      if (auto path = resolve(requested, dirs)) {
        rt::TextureData data;
        std::string error = rt::read_texture_file(path->string(), data);
        if (error.empty() && type && data.type != *type)
          error = "the file holds a " + std::string(type_name(data.type)) +
                  " texture, the effect reads a " + type_name(*type) + " texture";
        if (error.empty()) tex = rt::create_texture(renderer.device(), data, error);
        if (tex) {
          line.status = Status::File;
          line.path = path->string();
          line.type = data.type;
        } else {
          out.warnings.push_back(where() + error + "; using the placeholder");
          line.note = error;
        }
      } else {
        std::string searched;
        for (const fs::path& d : dirs) searched += (searched.empty() ? "" : ", ") + d.string();
        line.note = "'" + requested + "' not found in " + searched;
        out.warnings.push_back(where() + "file " + line.note + "; using the placeholder");
      }
    } else {
      line.status = Status::Unnamed;
      out.report.push_back(std::move(line));
      continue;
    }

    if (!tex) {
      bool normal = looks_like_normal_map(effect, h, desc->name, line.requested);
      std::string error;
      tex = rt::create_texture(
          renderer.device(),
          rt::placeholder_texture(normal ? rt::Placeholder::FlatNormal : rt::Placeholder::Checker,
                                  line.type),
          error);
      line.status = Status::Placeholder;
      line.note = (normal ? "flat normal map: " : "checker: ") + line.note;
      if (!tex) {
        out.warnings.push_back(where() + "no placeholder either: " + error);
        out.report.push_back(std::move(line));
        continue;
      }
    }
    if (rt::Status s = effect.set_texture(h, tex.get()); !s.ok)
      out.warnings.push_back(where() + s.message);
    out.textures.push_back(std::move(tex));
    out.report.push_back(std::move(line));
  }
  return out;
}

std::string format_resources(const std::vector<ResourceBinding>& report) {
  size_t w = 0;
  for (const ResourceBinding& r : report) w = std::max(w, r.name.size());
  std::string out;
  for (const ResourceBinding& r : report) {
    std::string s = "  " + r.name + std::string(w - r.name.size(), ' ') + "  " + type_name(r.type) +
                    std::string(5 - std::string(type_name(r.type)).size(), ' ');
    switch (r.status) {
      case Status::File:
        s += "<- file " + r.path;
        break;
      case Status::Procedural:
        s += "<- fill function " + r.requested + " (" + r.note + ")";
        break;
      case Status::Placeholder:
        s += "<- placeholder (" + r.note + ")";
        break;
      case Status::Unnamed:
        s += "   no file named";
        break;
    }
    out += s + "\n";
  }
  return out;
}

}  // namespace scene
