#include "sampler_binding.h"

#include <algorithm>

#include "d3d9_decode.h"
#include "fx/states.h"
#include "fx/validate.h"
#include "parameter_store.h"

namespace rt {

namespace {

constexpr GLenum kTextureMaxAnisotropy = 0x84FE;  // GL_TEXTURE_MAX_ANISOTROPY(_EXT)
constexpr GLenum kTextureSrgbDecode = 0x8A48;     // GL_TEXTURE_SRGB_DECODE_EXT
constexpr GLenum kDecode = 0x8A49, kSkipDecode = 0x8A4A;

}  // namespace

SamplerBinder::~SamplerBinder() {
  for (auto& [name, s] : samplers_) g_.DeleteSamplers(1, &s);
}

namespace {

// A sampler object per sampler, and per element of a sampler array ("s[1]").
std::string element_key(const std::string& name, uint32_t element, uint32_t count) {
  return count > 1 ? name + "[" + std::to_string(element) + "]" : name;
}

// Its elements, up to D3D9's 16 sampler stages.
uint32_t element_count(const fx::Variable& v) {
  uint32_t n = 1;
  for (uint32_t d : v.array_dims) n *= std::max(1u, d);
  return std::min(std::max(n, fx::sampler_state_count(v)), 16u);
}

}  // namespace

void SamplerBinder::create(const fx::Effect& fx) {
  for (const fx::Variable& v : fx.variables) {
    if (v.type.base != fx::BaseType::Sampler || v.is_static()) continue;
    uint32_t n = element_count(v);
    for (uint32_t k = 0; k < n; ++k) {
      GLuint s = 0;
      g_.GenSamplers(1, &s);
      samplers_[element_key(v.name, k, n)] = s;
    }
  }
}

void SamplerBinder::bind(const fx::Effect& fx, const ParameterStore& params, Renderer& renderer,
                         std::initializer_list<const fx::StageReflection*> stages,
                         const SamplerOverrides* overrides) {
  fx::ValueLookup lookup = [&](const std::string& n) { return params.current_value(n); };
  for (const fx::StageReflection* r : stages) {
    for (const fx::SamplerBinding& b : r->samplers) {
      const fx::Variable* var = fx.find_variable(b.name);
      if (!var) continue;
      // Element k of a sampler array is unit b.unit + k, with its own sampler_state.
      uint32_t count = element_count(*var);
      uint32_t elements = std::min(std::max(1u, b.array_size), count);
      for (uint32_t k = 0; k < elements; ++k) {
        auto so = samplers_.find(element_key(b.name, k, count));
        if (so == samplers_.end()) continue;
        const uint32_t unit = b.unit + k;
        const fx::Expr* state = fx::sampler_state_of(*var, k);
        SamplerValues sv;
        Texture* tex = nullptr;
        auto apply = [&](uint32_t id, uint32_t value) {
          if (id < SAMP_COUNT) sv.v[id] = value;
          if (id == fx::kD3D10FilterState) {
            D3D9Filters f = DecodeD3D10Filter(value);
            sv.v[SAMP_MINFILTER] = f.min;
            sv.v[SAMP_MAGFILTER] = f.mag;
            sv.v[SAMP_MIPFILTER] = f.mip;
          }
        };
        if (state) {
          for (const fx::StateAssignment& s : state->states) {
            const fx::StateInfo* info = fx::find_sampler_state(s.name);
            if (!info) continue;
            if (info->cls == fx::StateClass::Texture) continue;  // sampler_texture below
            if (info->kind == fx::ValueKind::Color && (s.value->kind == fx::Expr::Kind::Call ||
                                                       s.value->kind == fx::Expr::Kind::InitList)) {
              for (size_t i = 0; i < 4 && i < s.value->children.size(); ++i)
                sv.border[i] =
                    float(fx::eval_number(fx, *s.value->children[i], nullptr, &lookup).value_or(0));
              sv.v[SAMP_BORDERCOLOR] = 0xfffffffeu;  // marks "border from floats"
              continue;
            }
            auto v = fx::eval_number(fx, *s.value, info, &lookup);
            if (!v) continue;
            apply(info->d3d_id, info->kind == fx::ValueKind::Float ? float_bits(float(*v))
                                                                   : uint32_t(int64_t(*v)));
          }
        }
        // <tex> or an element of a texture array, <textures[1]> ("textures[1]" by name).
        if (const fx::Expr* t = fx::sampler_texture(*var, k)) {
          Handle th = params.by_name(kNoHandle, fx::expr_to_hlsl(*t));
          if (th != kNoHandle) tex = params.at(th).texture;
        }
        // A sampler bound by register (sampler s : register(s0)) is D3D9's sampler stage: the
        // pass's Texture[n] / MinFilter[n] states and SetTexture(n) reach it.
        auto reg = parse_register(var->register_binding, ShaderStage::Pixel);
        uint32_t stage = reg && reg->first == 's' ? reg->second + k : unit;
        if (!tex) tex = renderer.texture(stage);
        if (overrides && stage < overrides->size())
          for (const auto& [id, value] : (*overrides)[stage]) apply(id, value);
        GLuint s = so->second;
        auto applied = applied_.find(s);
        bool same = applied != applied_.end() && applied->second == sv;
        applied_[s] = sv;
        if (!same) {
          g_.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GLint(DecodeAddress(sv.v[SAMP_ADDRESSU])));
          g_.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GLint(DecodeAddress(sv.v[SAMP_ADDRESSV])));
          g_.SamplerParameteri(s, GL_TEXTURE_WRAP_R, GLint(DecodeAddress(sv.v[SAMP_ADDRESSW])));
          std::array<float, 4> border = sv.v[SAMP_BORDERCOLOR] == 0xfffffffeu
                                            ? sv.border
                                            : DecodeColor(sv.v[SAMP_BORDERCOLOR]);
          g_.SamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, border.data());
          g_.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER,
                               GLint(DecodeMagFilter(sv.v[SAMP_MAGFILTER])));
          g_.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER,
                               GLint(DecodeMinFilter(sv.v[SAMP_MINFILTER], sv.v[SAMP_MIPFILTER])));
          g_.SamplerParameterf(s, GL_TEXTURE_LOD_BIAS, bits_float(sv.v[SAMP_MIPMAPLODBIAS]));
          // MaxMipLevel is the largest (most detailed) level used: a minimum LOD.
          g_.SamplerParameterf(s, GL_TEXTURE_MIN_LOD, float(sv.v[SAMP_MAXMIPLEVEL]));
          bool aniso = sv.v[SAMP_MINFILTER] == 3;
          g_.SamplerParameterf(s, kTextureMaxAnisotropy,
                               aniso ? float(std::max(1u, sv.v[SAMP_MAXANISOTROPY])) : 1.0f);
          g_.SamplerParameteri(s, kTextureSrgbDecode,
                               GLint(sv.v[SAMP_SRGBTEXTURE] ? kDecode : kSkipDecode));
        }
        g_.ActiveTexture(GL_TEXTURE0 + unit);
        GLenum target = b.glsl_type == "samplerCube" ? GL_TEXTURE_CUBE_MAP
                        : b.glsl_type == "sampler3D" ? GL_TEXTURE_3D
                                                     : GL_TEXTURE_2D;
        g_.BindTexture(target, tex ? tex->id() : 0);
        g_.BindSampler(unit, s);
      }
    }
  }
  g_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace rt
