#include "effect_binary.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include "fx/states.h"
#include "preshader.h"

namespace fx::bytecode {

namespace {

// The fx_2_0 state operations in the order fxc numbers them, as effect files spell them.
// clang-format off
constexpr const char* kStates[] = {
    "ZEnable", "FillMode", "ShadeMode", "ZWriteEnable", "AlphaTestEnable", "LastPixel", "SrcBlend",
    "DestBlend", "CullMode", "ZFunc", "AlphaRef", "AlphaFunc", "DitherEnable", "AlphaBlendEnable",
    "FogEnable", "SpecularEnable", "FogColor", "FogTableMode", "FogStart", "FogEnd", "FogDensity",
    "RangeFogEnable", "StencilEnable", "StencilFail", "StencilZFail", "StencilPass", "StencilFunc",
    "StencilRef", "StencilMask", "StencilWriteMask", "TextureFactor", "Wrap0", "Wrap1", "Wrap2",
    "Wrap3", "Wrap4", "Wrap5", "Wrap6", "Wrap7", "Wrap8", "Wrap9", "Wrap10", "Wrap11", "Wrap12",
    "Wrap13", "Wrap14", "Wrap15", "Clipping", "Lighting", "Ambient", "FogVertexMode", "ColorVertex",
    "LocalViewer", "NormalizeNormals", "DiffuseMaterialSource", "SpecularMaterialSource",
    "AmbientMaterialSource", "EmissiveMaterialSource", "VertexBlend", "ClipPlaneEnable", "PointSize",
    "PointSize_Min", "PointSize_Max", "PointSpriteEnable", "PointScaleEnable", "PointScale_A",
    "PointScale_B", "PointScale_C", "MultiSampleAntialias", "MultiSampleMask", "PatchEdgeStyle",
    "DebugMonitorToken", "IndexedVertexBlendEnable", "ColorWriteEnable", "TweenFactor", "BlendOp",
    "PositionDegree", "NormalDegree", "ScissorTestEnable", "SlopeScaleDepthBias",
    "AntialiasedLineEnable", "MinTessellationLevel", "MaxTessellationLevel", "AdaptiveTess_X",
    "AdaptiveTess_Y", "AdaptiveTess_Z", "AdaptiveTess_W", "EnableAdaptiveTessellation",
    "TwoSidedStencilMode", "CCW_StencilFail", "CCW_StencilZFail", "CCW_StencilPass",
    "CCW_StencilFunc", "ColorWriteEnable1", "ColorWriteEnable2", "ColorWriteEnable3", "BlendFactor",
    "SRGBWriteEnable", "DepthBias", "SeparateAlphaBlendEnable", "SrcBlendAlpha", "DestBlendAlpha",
    "BlendOpAlpha",
    // texture stage states (0x67)
    "ColorOp", "ColorArg0", "ColorArg1", "ColorArg2", "AlphaOp", "AlphaArg0", "AlphaArg1",
    "AlphaArg2", "ResultArg", "BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11",
    "TexCoordIndex", "BumpEnvLScale", "BumpEnvLOffset", "TextureTransformFlags", "Constant",
    "NPatchMode", "FVF", "Projection", "View", "World", "TextureTransform",
    "MaterialDiffuse", "MaterialAmbient", "MaterialSpecular", "MaterialEmissive", "MaterialPower",
    "LightType", "LightDiffuse", "LightSpecular", "LightAmbient", "LightPosition", "LightDirection",
    "LightRange", "LightFalloff", "LightAttenuation0", "LightAttenuation1", "LightAttenuation2",
    "LightTheta", "LightPhi", "LightEnable", "VertexShader", "PixelShader",
    "VertexShaderConstantF", "VertexShaderConstantB", "VertexShaderConstantI", "VertexShaderConstant",
    "VertexShaderConstant1", "VertexShaderConstant2", "VertexShaderConstant3", "VertexShaderConstant4",
    "PixelShaderConstantF", "PixelShaderConstantB", "PixelShaderConstantI", "PixelShaderConstant",
    "PixelShaderConstant1", "PixelShaderConstant2", "PixelShaderConstant3", "PixelShaderConstant4",
    "Texture", "AddressU", "AddressV", "AddressW", "BorderColor", "MagFilter", "MinFilter",
    "MipFilter", "MipMapLodBias", "MaxMipLevel", "MaxAnisotropy", "SRGBTexture", "ElementIndex",
    "DMapOffset", "Sampler",
};
// clang-format on
constexpr uint32_t kStateCount = sizeof(kStates) / sizeof(kStates[0]);
constexpr uint32_t kOpTexture = 0xa4,
                   kOpSampler = 0xb2;

// D3DXPARAMETER_TYPE / CLASS values used here.
constexpr uint32_t kBool = 1, kInt = 2, kFloat = 3, kString = 4, kTexture = 5, kTextureCube = 9,
                   kSampler = 10, kSamplerCube = 14, kPixelShader = 15, kVertexShader = 16;
// (D3DXPC_OBJECT = 4 is what no other class is.)
constexpr uint32_t kScalar = 0, kVector = 1, kMatrixRows = 2, kMatrixColumns = 3, kStruct = 5;

bool is_sampler(uint32_t t) { return t >= kSampler && t <= kSamplerCube; }
bool is_texture(uint32_t t) { return t >= kTexture && t <= kTextureCube; }
bool numeric_type(const FxParameter& p) { return p.klass <= kMatrixColumns || p.klass == kStruct; }

class Loader {
 public:
  Loader(const uint8_t* base, size_t size, size_t file_offset, Error& error)
      : d_(base), size_(size), at_(file_offset), error_(error) {}

  bool fail(size_t offset, const std::string& message) {
    error_ = {at_ + offset, message};
    return false;
  }
  bool word(size_t& pos, uint32_t& out, const char* what) {
    if (pos > size_ || size_ - pos < 4)
      return fail(pos, std::string("the effect ends where ") + what + " was expected");
    std::memcpy(&out, d_ + pos, 4);
    pos += 4;
    return true;
  }
  // A length-prefixed name at `offset`.
  bool name(uint32_t offset, std::string& out, const char* what) {
    size_t pos = offset;
    uint32_t n;
    if (!word(pos, n, what)) return false;
    if (n > size_ - pos)
      return fail(offset, std::string(what) + " of " + std::to_string(n) + " bytes runs past the end of the effect");
    out.assign(reinterpret_cast<const char*>(d_ + pos), n);
    while (!out.empty() && out.back() == '\0') out.pop_back();
    return true;
  }
  // Counts from the file bound what they size: each item takes at least `min_bytes`.
  bool count_fits(size_t pos, uint32_t count, size_t min_bytes, const char* what) {
    if (count > (size_ - std::min(pos, size_)) / min_bytes)
      return fail(pos, std::to_string(count) + " " + what + " cannot fit in the " +
                           std::to_string(size_ - std::min(pos, size_)) + " bytes left");
    return true;
  }

  bool type(size_t& pos, FxParameter& p, int depth) {
    if (depth > 16) return fail(pos, "struct types nest deeper than 16 levels (a recursive struct?)");
    size_t start = pos;
    uint32_t name_off, sem_off;
    if (!word(pos, p.type, "a parameter type") || !word(pos, p.klass, "a parameter class") ||
        !word(pos, name_off, "a name offset") || !word(pos, sem_off, "a semantic offset") ||
        !word(pos, p.elements, "an element count"))
      return false;
    if (p.klass > kStruct)
      return fail(start + 4, "unknown parameter class " + std::to_string(p.klass) + " (expected 0..5)");
    if (p.type > kVertexShader && p.type != 17 && p.type != 18)
      return fail(start, "unknown parameter type " + std::to_string(p.type) + " (expected 0..18)");
    if (!name(name_off, p.name, "a parameter name") || !name(sem_off, p.semantic, "a semantic"))
      return false;
    if (p.elements > 65536) return fail(start + 16, "absurd element count " + std::to_string(p.elements));
    if (p.klass == kVector) {
      if (!word(pos, p.columns, "a column count") || !word(pos, p.rows, "a row count")) return false;
    } else if (p.klass <= kMatrixColumns) {
      if (!word(pos, p.rows, "a row count") || !word(pos, p.columns, "a column count")) return false;
    } else if (p.klass == kStruct) {
      uint32_t members;
      if (!word(pos, members, "a member count")) return false;
      if (!count_fits(pos, members, 20, "struct members")) return false;
      p.members.resize(members);
      for (FxParameter& m : p.members)
        if (!type(pos, m, depth + 1)) return false;
    }
    if (p.klass <= kMatrixColumns && (p.rows < 1 || p.rows > 4 || p.columns < 1 || p.columns > 4))
      return fail(start, "parameter '" + p.name + "' is " + std::to_string(p.rows) + "x" +
                             std::to_string(p.columns) + " (expected 1..4 rows and columns)");
    return true;
  }

  static size_t numeric_words(const FxParameter& p) {
    size_t one = 0;
    if (p.klass == kStruct) {
      for (const FxParameter& m : p.members) one += numeric_words(m);
    } else if (p.klass <= kMatrixColumns) {
      one = size_t(p.rows) * p.columns;
    }
    return one * std::max<uint32_t>(1, p.elements);
  }

  bool value(size_t pos, FxParameter& p) {
    if (numeric_type(p)) {
      size_t n = numeric_words(p);
      if (pos > size_ || (size_ - pos) / 4 < n)
        return fail(pos, "the value of '" + p.name + "' (" + std::to_string(n * 4) +
                             " bytes) runs past the end of the effect");
      p.value.resize(n);
      if (n) std::memcpy(p.value.data(), d_ + pos, n * 4);
      return true;
    }
    uint32_t count = std::max<uint32_t>(1, p.elements);
    if (is_sampler(p.type)) {
      for (uint32_t e = 0; e < count; ++e) {
        uint32_t n;
        if (!word(pos, n, "a sampler state count") || !count_fits(pos, n, 16, "sampler states")) return false;
        std::vector<FxState> states(n);
        for (FxState& s : states)
          if (!state(pos, s)) return false;
        if (e == 0) p.sampler_states = states;
        p.element_sampler_states.push_back(std::move(states));
      }
      return true;
    }
    if (!count_fits(pos, count, 4, "object ids")) return false;
    p.objects.resize(count);
    for (uint32_t& id : p.objects) {
      size_t at = pos;
      if (!word(pos, id, "an object id")) return false;
      if (id >= object_count_) return fail(at, "object id " + std::to_string(id) + " is beyond the effect's " +
                                                   std::to_string(object_count_) + " objects");
    }
    return true;
  }

  bool state(size_t& pos, FxState& s) {
    s.offset = at_ + pos;
    size_t start = pos;
    uint32_t type_off, value_off;
    if (!word(pos, s.operation, "a state operation") || !word(pos, s.index, "a state index") ||
        !word(pos, type_off, "a state type offset") || !word(pos, value_off, "a state value offset"))
      return false;
    if (s.operation >= kStateCount)
      return fail(start, "unknown state operation " + std::to_string(s.operation) + " (expected 0.." +
                             std::to_string(kStateCount - 1) + ")");
    size_t tp = type_off;
    if (!type(tp, s.value, 0)) return false;
    return value(value_off, s.value);
  }

  bool annotations(size_t& pos, uint32_t count, std::vector<FxParameter>& out) {
    if (!count_fits(pos, count, 8, "annotations")) return false;
    out.resize(count);
    for (FxParameter& a : out) {
      uint32_t type_off, value_off;
      if (!word(pos, type_off, "an annotation type offset") || !word(pos, value_off, "an annotation value offset"))
        return false;
      size_t tp = type_off;
      if (!type(tp, a, 0) || !value(value_off, a)) return false;
    }
    return true;
  }

  bool load(size_t start, EffectBinary& e) {
    size_t pos = start;
    uint32_t params, techniques, unknown;
    if (!word(pos, params, "the parameter count") || !word(pos, techniques, "the technique count") ||
        !word(pos, unknown, "a reserved word") || !word(pos, object_count_, "the object count"))
      return false;
    if (!count_fits(pos, params, 16, "parameters") || !count_fits(pos, techniques, 12, "techniques") ||
        !count_fits(0, object_count_, 4, "objects"))
      return false;
    e.parameters.resize(params);
    for (FxParameter& p : e.parameters) {
      uint32_t type_off, value_off, anns;
      if (!word(pos, type_off, "a parameter type offset") || !word(pos, value_off, "a parameter value offset") ||
          !word(pos, p.flags, "parameter flags") || !word(pos, anns, "an annotation count"))
        return false;
      size_t tp = type_off;
      if (!type(tp, p, 0) || !value(value_off, p) || !annotations(pos, anns, p.annotations)) return false;
    }
    e.techniques.resize(techniques);
    for (FxTechnique& t : e.techniques) {
      uint32_t name_off, anns, passes;
      if (!word(pos, name_off, "a technique name offset") || !name(name_off, t.name, "a technique name") ||
          !word(pos, anns, "an annotation count") || !word(pos, passes, "a pass count") ||
          !annotations(pos, anns, t.annotations) || !count_fits(pos, passes, 12, "passes"))
        return false;
      t.passes.resize(passes);
      for (FxPass& p : t.passes) {
        uint32_t pname, panns, states;
        if (!word(pos, pname, "a pass name offset") || !name(pname, p.name, "a pass name") ||
            !word(pos, panns, "an annotation count") || !word(pos, states, "a state count") ||
            !annotations(pos, panns, p.annotations) || !count_fits(pos, states, 16, "states"))
          return false;
        p.states.resize(states);
        for (FxState& s : p.states)
          if (!state(pos, s)) return false;
      }
    }
    uint32_t strings, resources;
    if (!word(pos, strings, "the string count") || !word(pos, resources, "the resource count")) return false;
    if (!count_fits(pos, strings, 8, "strings") || !count_fits(pos, resources, 24, "resources")) return false;
    objects_.assign(object_count_, {});
    for (uint32_t i = 0; i < strings; ++i) {
      size_t at = pos;
      uint32_t id;
      if (!word(pos, id, "an object id")) return false;
      if (id >= object_count_) return fail(at, "object id " + std::to_string(id) + " is beyond the effect's objects");
      if (!data(pos, objects_[id])) return false;
    }
    for (uint32_t i = 0; i < resources; ++i)
      if (!resource(pos, e)) return false;
    // Objects by id: strings as text, shaders decoded.
    e.strings.assign(object_count_, {});
    e.shaders.assign(object_count_, std::nullopt);
    std::vector<std::pair<uint32_t, uint32_t>> kinds;  // id -> type, from every parameter/state
    auto mark = [&](const FxParameter& p) {
      for (uint32_t id : p.objects) kinds.push_back({id, p.type});
    };
    for (const FxParameter& p : e.parameters) {
      mark(p);
      for (const FxParameter& a : p.annotations) mark(a);
    }
    for (const FxTechnique& t : e.techniques) {
      for (const FxParameter& a : t.annotations) mark(a);
      for (const FxPass& p : t.passes) {
        for (const FxParameter& a : p.annotations) mark(a);
        for (const FxState& s : p.states)
          if (s.kind == FxState::Kind::Constant) mark(s.value);
      }
    }
    for (auto [id, type] : kinds) {
      const Blob& b = objects_[id];
      if (type == kString) {
        std::string s(b.bytes.begin(), b.bytes.end());
        while (!s.empty() && s.back() == '\0') s.pop_back();
        e.strings[id] = s;
      }
      if ((type == kVertexShader || type == kPixelShader) && !b.bytes.empty() && !e.shaders[id]) {
        Error se;
        auto sh = decode(b.bytes.data(), b.bytes.size(), se, at_ + b.offset);
        if (!sh || !check_profile(*sh, se)) {
          error_ = se;
          return false;
        }
        e.shaders[id] = std::move(*sh);
      }
    }
    return true;
  }

 private:
  struct Blob {
    std::vector<uint8_t> bytes;
    size_t offset = 0;
  };

  bool data(size_t& pos, Blob& b) {
    uint32_t n;
    if (!word(pos, n, "an object size")) return false;
    if (n > size_ - pos)
      return fail(pos - 4, "an object of " + std::to_string(n) + " bytes runs past the end of the effect (" +
                               std::to_string(size_ - pos) + " bytes left)");
    b.bytes.assign(d_ + pos, d_ + pos + n);
    b.offset = pos;
    pos += (size_t(n) + 3) & ~size_t(3);
    if (pos > size_) pos = size_;
    return true;
  }

  bool resource(size_t& pos, EffectBinary& e) {
    size_t start = pos;
    uint32_t technique, index, element, state_index, usage;
    if (!word(pos, technique, "a resource's technique") || !word(pos, index, "a resource's index") ||
        !word(pos, element, "a resource's element") || !word(pos, state_index, "a resource's state") ||
        !word(pos, usage, "a resource's usage"))
      return false;
    FxState* s = nullptr;
    if (technique == 0xffffffffu) {
      if (index >= e.parameters.size()) return fail(start + 4, "a resource names parameter " + std::to_string(index) + ", beyond the effect's parameters");
      FxParameter& p = e.parameters[index];
      size_t el = element == 0xffffffffu ? 0 : element;
      if (el >= p.element_sampler_states.size()) return fail(start + 8, "a resource names sampler element " + std::to_string(element) + " of '" + p.name + "', which has none");
      auto& states = p.element_sampler_states[el];
      if (state_index >= states.size()) return fail(start + 12, "a resource names state " + std::to_string(state_index) + " of sampler '" + p.name + "', beyond its states");
      s = &states[state_index];
      if (el == 0) {
        Blob b;
        size_t save = pos;
        if (!data(save, b)) return false;  // mirrored below into sampler_states
      }
    } else {
      if (technique >= e.techniques.size()) return fail(start, "a resource names technique " + std::to_string(technique) + ", beyond the effect's techniques");
      FxTechnique& t = e.techniques[technique];
      if (index >= t.passes.size()) return fail(start + 4, "a resource names pass " + std::to_string(index) + " of technique '" + t.name + "', beyond its passes");
      FxPass& p = t.passes[index];
      if (state_index >= p.states.size()) return fail(start + 12, "a resource names state " + std::to_string(state_index) + " of pass '" + p.name + "', beyond its states");
      s = &p.states[state_index];
    }
    Blob b;
    size_t data_at = pos;
    if (!data(pos, b)) return false;
    switch (usage) {
      case 0:
        if (s->value.type == kVertexShader || s->value.type == kPixelShader) {
          if (s->value.objects.empty()) return fail(start, "a shader resource for a state with no object");
          objects_[s->value.objects[0]] = b;
        } else {
          s->kind = FxState::Kind::Expression;
          s->preshader = b.bytes;
          s->preshader_offset = at_ + b.offset;
        }
        break;
      case 1: {
        s->kind = FxState::Kind::Parameter;
        s->parameter.assign(b.bytes.begin(), b.bytes.end());
        while (!s->parameter.empty() && s->parameter.back() == '\0') s->parameter.pop_back();
        break;
      }
      case 2: {
        s->kind = FxState::Kind::ArraySelect;
        // A size (counting itself) and the array's name, a reserved word, then the preshader
        // that computes the index.
        if (b.bytes.size() < 4) return fail(data_at, "an array selector shorter than its name length");
        uint32_t n;
        std::memcpy(&n, b.bytes.data(), 4);
        if (n < 4 || n > b.bytes.size() - 4) return fail(data_at, "an array selector's name runs past its data");
        s->parameter.assign(b.bytes.begin() + 4, b.bytes.begin() + n);
        while (!s->parameter.empty() && s->parameter.back() == '\0') s->parameter.pop_back();
        s->preshader.assign(b.bytes.begin() + n + 4, b.bytes.end());
        s->preshader_offset = at_ + b.offset + n + 4;
        break;
      }
      default:
        return fail(start + 16, "unknown resource usage " + std::to_string(usage) + " (expected 0 data, 1 parameter, 2 array selector)");
    }
    if (technique == 0xffffffffu) {
      FxParameter& p = e.parameters[index];
      size_t el = element == 0xffffffffu ? 0 : element;
      if (el == 0 && state_index < p.sampler_states.size()) p.sampler_states[state_index] = *s;
    }
    return true;
  }

  const uint8_t* d_;
  size_t size_, at_;
  Error& error_;
  uint32_t object_count_ = 0;
  std::vector<Blob> objects_;
};

uint32_t load(std::string_view b, size_t at) {
  uint32_t v = 0;
  if (at + 4 <= b.size()) std::memcpy(&v, b.data() + at, 4);
  return v;
}

// XNB: "XNB" platform version flags size, type readers, shared resources, the Effect's length
// and its bytes (the XNA effect compiler's 0xBCF00BCF blob or plain fx_2_0).
bool unwrap_xnb(std::string_view b, size_t& offset, Error& error) {
  if (b.size() < 10) return error = {b.size(), "the XNB header is cut short"}, false;
  uint8_t flags = uint8_t(b[5]);
  if (flags & 0xc0)
    return error = {5, "the XNB file is compressed (flags byte " + std::to_string(flags) +
                           "); fx9 reads uncompressed XNB files (XNA's content build with compression off)"},
           false;
  size_t pos = 10;
  auto varint = [&](uint32_t& v) {
    v = 0;
    for (int shift = 0; shift < 35; shift += 7) {
      if (pos >= b.size()) return false;
      uint8_t c = uint8_t(b[pos++]);
      v |= uint32_t(c & 0x7f) << shift;
      if (!(c & 0x80)) return true;
    }
    return false;
  };
  uint32_t readers;
  if (!varint(readers) || readers > b.size()) return error = {pos, "a malformed XNB type-reader count"}, false;
  bool effect = false;
  for (uint32_t i = 0; i < readers; ++i) {
    uint32_t n;
    if (!varint(n) || n > b.size() - pos) return error = {pos, "an XNB type-reader name runs past the file"}, false;
    std::string name(b.substr(pos, n));
    if (name.find("Effect") != std::string::npos) effect = true;
    pos += n + 4;
    if (pos > b.size()) return error = {b.size(), "the XNB type readers run past the file"}, false;
  }
  if (!effect) return error = {10, "the XNB file holds no Effect (no EffectReader among its type readers)"}, false;
  uint32_t shared, id;
  if (!varint(shared) || !varint(id)) return error = {pos, "a malformed XNB object header"}, false;
  uint32_t length = load(b, pos);
  if (pos + 4 > b.size() || length > b.size() - pos - 4)
    return error = {pos, "the XNB effect's length runs past the file"}, false;
  offset = pos + 4;
  return true;
}

std::string num(uint32_t bits, uint32_t type) {
  if (type == kBool) return bits ? "true" : "false";
  if (type == kInt) return std::to_string(int32_t(bits));
  float f;
  std::memcpy(&f, &bits, 4);
  if (!std::isfinite(f)) return f > 0 ? "3.40282347e+38" : f < 0 ? "-3.40282347e+38" : "0";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string type_name(const FxParameter& p, std::vector<std::string>* structs) {
  static const char* kNames[] = {"void",      "bool",      "int",       "float",       "string",
                                 "texture",   "texture1D", "texture2D", "texture3D",   "textureCUBE",
                                 "sampler",   "sampler1D", "sampler2D", "sampler3D",   "samplerCUBE",
                                 "PixelShader", "VertexShader", "PixelFragment", "VertexFragment"};
  std::string base = p.type < 19 ? kNames[p.type] : "float";
  switch (p.klass) {
    case kScalar: return base;
    case kVector: return base + std::to_string(p.columns);
    case kMatrixRows: return "row_major " + base + std::to_string(p.rows) + "x" + std::to_string(p.columns);
    case kMatrixColumns: return base + std::to_string(p.rows) + "x" + std::to_string(p.columns);
    case kStruct: {
      std::string body = "{ ";
      for (const FxParameter& m : p.members) {
        body += type_name(m, structs) + " " + identifier(m.name);
        if (m.elements) body += "[" + std::to_string(m.elements) + "]";
        body += "; ";
      }
      body += "}";
      if (!structs) return "struct " + body;
      std::string name = "fx9_struct" + std::to_string(structs->size());
      structs->push_back("struct " + name + " " + body + ";\n");
      return name;
    }
    default: return base;
  }
}

// Numeric values in source order: the file holds each matrix row by row.
std::string initializer(const FxParameter& p) {
  bool any = false;
  for (uint32_t w : p.value) any = any || w != 0;
  if (!any) return "";
  // Scalar types of each word, struct members in order.
  std::vector<uint32_t> types;
  auto collect = [&](auto&& self, const FxParameter& q) -> void {
    for (uint32_t e = 0; e < std::max<uint32_t>(1, q.elements); ++e) {
      if (q.klass == kStruct) {
        for (const FxParameter& m : q.members) self(self, m);
      } else {
        for (uint32_t i = 0; i < q.rows * q.columns; ++i) types.push_back(q.type);
      }
    }
  };
  collect(collect, p);
  std::string out;
  for (size_t i = 0; i < p.value.size(); ++i)
    out += (i ? ", " : "") + num(p.value[i], i < types.size() ? types[i] : kFloat);
  bool braces = p.value.size() > 1 || p.elements || p.klass == kStruct;
  return braces ? "{" + out + "}" : out;
}

std::string enum_value(const StateInfo* info, uint32_t v) {
  if (info && info->kind == ValueKind::Enum)
    for (const EnumValue& e : info->values)
      if (e.value == v) return std::string(e.name);
  return std::to_string(v);
}

class SourceWriter {
 public:
  // `comments`: each shader's constant table as fxc's comment block (disasm); the compile path
  // leaves it out, it is only text to lex.
  SourceWriter(const EffectBinary& e, std::string& error, bool comments = true)
      : e_(e), error_(error), comments_(comments) {
    for (const FxParameter& p : e.parameters) arrays_[p.name] = p.elements;
  }

  bool write(const std::string& name, std::string& out) {
    std::string body;
    for (const FxParameter& p : e_.parameters)
      if (!parameter(p, body)) return false;
    for (const FxTechnique& t : e_.techniques) {
      body += "\ntechnique " + identifier(t.name) + annotations(t.annotations) + "\n{\n";
      for (const FxPass& p : t.passes) {
        body += "    pass " + identifier(p.name) + annotations(p.annotations) + "\n    {\n";
        for (const FxState& s : p.states)
          if (!state(s, body, "        ")) return false;
        body += "    }\n";
      }
      body += "}\n";
    }
    out = "// fx9: compiled effect" + (name.empty() ? std::string() : " " + name) + ", as effect source\n";
    for (const std::string& s : structs_) out += s;
    out += body;
    return true;
  }

 private:
  std::string annotations(const std::vector<FxParameter>& anns) {
    if (anns.empty()) return "";
    std::string out = " < ";
    for (const FxParameter& a : anns) {
      out += type_name(a, &structs_) + " " + identifier(a.name);
      if (a.elements) out += "[" + std::to_string(a.elements) + "]";
      if (a.type == kString && !a.objects.empty()) out += " = " + quote(e_.strings[a.objects[0]]);
      else if (numeric_type(a)) {
        std::string init = initializer(a);
        out += " = " + (init.empty() ? (a.value.size() > 1 || a.elements ? "{0}" : std::string("0")) : init);
      }
      out += "; ";
    }
    return out + ">";
  }

  bool parameter(const FxParameter& p, std::string& out) {
    std::string decl = (p.flags & 1 ? "shared " : "") + type_name(p, &structs_) + " " + identifier(p.name);
    if (p.elements) decl += "[" + std::to_string(p.elements) + "]";
    if (!p.semantic.empty()) decl += " : " + p.semantic;
    decl += annotations(p.annotations);
    if (numeric_type(p)) {
      std::string init = initializer(p);
      if (!init.empty()) decl += " = " + init;
    } else if (p.type == kString && !p.objects.empty()) {
      decl += " = " + quote(e_.strings[p.objects[0]]);
    } else if (is_sampler(p.type) && !p.element_sampler_states.empty()) {
      std::string blocks;
      for (size_t el = 0; el < p.element_sampler_states.size(); ++el) {
        std::string b = "sampler_state\n{\n";
        for (const FxState& s : p.element_sampler_states[el])
          if (!state(s, b, "    ")) return false;
        b += "}";
        blocks += (el ? ", " : "") + b;
      }
      decl += " = " + (p.elements ? "{" + blocks + "}" : blocks);
    } else if ((p.type == kVertexShader || p.type == kPixelShader) && !p.objects.empty()) {
      std::string shaders;
      for (size_t el = 0; el < p.objects.size(); ++el) {
        const auto& sh = e_.shaders[p.objects[el]];
        shaders += (el ? ", " : "") + (sh ? "asm {\n" + to_assembly(*sh, comments_) + "}" : std::string("NULL"));
      }
      decl += " = " + (p.elements ? "{" + shaders + "}" : shaders);
    }
    out += decl + ";\n";
    return true;
  }

  bool state(const FxState& s, std::string& out, const std::string& indent) {
    std::string name = kStates[s.operation];
    const StateInfo* info = find_pass_state(name);
    const uint32_t op = s.operation;
    const bool in_sampler_block = indent.size() == 4;
    bool indexed = (op >= 0x67 && op <= 0x78) || op == 0x7e || (op >= 0x84 && op <= 0x91) ||
                   (op >= 0x94 && op <= kOpTexture) || op == kOpSampler ||
                   (op > kOpTexture && op < kOpSampler && !in_sampler_block);
    if (op == kOpTexture && in_sampler_block) indexed = false;
    std::string lhs = name + (indexed ? "[" + std::to_string(s.index) + "]" : "");
    std::string extra;
    std::string rhs;
    switch (s.kind) {
      case FxState::Kind::Parameter:
        // Shaders and samplers by value, everything else by reference.
        rhs = s.value.type == kVertexShader || s.value.type == kPixelShader || is_sampler(s.value.type)
                  ? "(" + reference(s.parameter) + ")"
                  : "<" + reference(s.parameter) + ">";
        // A shader variable's constants are written by the pass that binds it.
        if (s.value.type == kVertexShader || s.value.type == kPixelShader)
          if (!referenced_shader_states(s.parameter, false, extra)) return error_ = "state '" + name + "': " + error_, false;
        break;
      case FxState::Kind::ArraySelect:
      case FxState::Kind::Expression: {
        // The preshader's outputs as expressions over the parameters.
        std::vector<uint32_t> words(s.preshader.size() / 4);
        if (!words.empty()) std::memcpy(words.data(), s.preshader.data(), words.size() * 4);
        std::map<uint32_t, std::string> outs;
        std::string why;
        if (!preshader_expressions(words, s.preshader_offset, outs, why, &arrays_))
          return error_ = "state '" + name + "': " + why, false;
        if (!outs.count(0))
          return error_ = "byte " + std::to_string(s.offset) + ": state '" + name + "': its preshader writes no result", false;
        if (s.kind == FxState::Kind::ArraySelect) {
          rhs = "(" + reference(s.parameter) + "[" + outs[0] + "])";
          // Whichever element is selected, its constants are written (each element's table).
          if (s.value.type == kVertexShader || s.value.type == kPixelShader)
            if (!referenced_shader_states(s.parameter, true, extra)) return error_ = "state '" + name + "': " + error_, false;
        } else if (s.value.value.size() > 1 || s.value.klass == kVector) {
          size_t n = std::max<size_t>(1, s.value.value.size());
          rhs = "float" + std::to_string(n) + "(";
          for (uint32_t k = 0; k < n; ++k) rhs += (k ? ", " : "") + (outs.count(k) ? outs[k] : std::string("0.0"));
          rhs += ")";
        } else {
          rhs = outs[0];
        }
        break;
      }
      case FxState::Kind::Constant:
        if (s.value.type == kVertexShader || s.value.type == kPixelShader) {
          const auto& sh = s.value.objects.empty() ? std::nullopt : e_.shaders[s.value.objects[0]];
          if (!sh) {
            rhs = "NULL";
          } else {
            rhs = "asm\n" + indent + "{\n" + to_assembly(*sh, comments_) + indent + "}";
            if (!constant_table_states(*sh, extra, error_, &arrays_)) return error_ = "state '" + name + "': " + error_, false;
          }
        } else if (is_texture(s.value.type) || is_sampler(s.value.type)) {
          rhs = "NULL";
        } else if (s.value.value.empty()) {
          rhs = "0";
        } else if (s.value.value.size() == 1 && info && info->kind == ValueKind::Enum) {
          rhs = enum_value(info, s.value.value[0]);
        } else if (s.value.value.size() == 1 && info && info->kind == ValueKind::Bool) {
          rhs = s.value.value[0] ? "TRUE" : "FALSE";
        } else if (s.value.value.size() == 1 && info &&
                   (info->kind == ValueKind::Dword || info->kind == ValueKind::Flags ||
                    info->kind == ValueKind::Color)) {
          uint32_t v = s.value.value[0];
          if (s.value.type == kFloat) {
            float f;
            std::memcpy(&f, &v, 4);
            v = uint32_t(std::lround(f));
          }
          rhs = std::to_string(v);
        } else {
          rhs = initializer(s.value);
          if (rhs.empty()) rhs = s.value.value.size() > 1 ? "{" + std::string("0") + "}" : "0";
          if (rhs[0] == '{' && s.value.klass == kVector) rhs = "float" + std::to_string(s.value.value.size()) + "(" + rhs.substr(1, rhs.size() - 2) + ")";
        }
        break;
    }
    out += indent + lhs + " = " + rhs + ";\n";
    for (size_t at = 0; at < extra.size();) {
      size_t nl = extra.find('\n', at);
      out += indent + extra.substr(at, nl - at) + "\n";
      at = nl + 1;
    }
    return true;
  }

  // The constant-table states of the shader(s) a state names: "vs" (all elements with `all`),
  // "vs[1]".
  bool referenced_shader_states(const std::string& ref, bool all, std::string& out) {
    std::string base = ref.substr(0, ref.find('['));
    size_t element = 0;
    if (size_t open = ref.find('['); open != std::string::npos) element = std::strtoul(ref.c_str() + open + 1, nullptr, 10);
    for (const FxParameter& p : e_.parameters) {
      if (p.name != base) continue;
      for (size_t el = 0; el < p.objects.size(); ++el) {
        if (!all && el != element) continue;
        const auto& sh = e_.shaders[p.objects[el]];
        if (sh && !constant_table_states(*sh, out, error_, &arrays_)) return false;
      }
    }
    return true;
  }

  const EffectBinary& e_;
  std::string& error_;
  std::vector<std::string> structs_;
  std::map<std::string, uint32_t> arrays_;  // parameter -> element count
  bool comments_ = true;
};

}  // namespace

std::string reference(const std::string& name) {
  // arr[1], ts[0].fv: identifiers joined by member and element syntax.
  std::string out, part;
  for (char c : name + '\0') {
    if (c == '.' || c == '[' || c == ']' || c == '\0') {
      bool digits = !part.empty() && std::all_of(part.begin(), part.end(), [](char d) { return std::isdigit(static_cast<unsigned char>(d)); });
      out += digits ? part : identifier(part);
      part.clear();
      if (c) out += c;
    } else {
      part += c;
    }
  }
  return out;
}

std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (!out.empty() && std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

std::optional<EffectBinary> load_effect_binary(std::string_view bytes, Error& error) {
  size_t offset = 0;
  uint32_t magic = load(bytes, 0);
  if (bytes.size() >= 4 && bytes.substr(0, 3) == "XNB") {
    if (!unwrap_xnb(bytes, offset, error)) return std::nullopt;
    magic = load(bytes, offset);
  }
  if (magic == kFnaMagic) {
    uint32_t skip = load(bytes, offset + 4);
    if (offset + 8 > bytes.size() || skip < 8 || skip > bytes.size() - offset) {
      error = {offset + 4, "the XNA effect header's length (" + std::to_string(skip) + ") runs past the file"};
      return std::nullopt;
    }
    offset += skip;
    magic = load(bytes, offset);
  }
  if (magic != kEffectMagic || offset + 8 > bytes.size()) {
    error = {offset, "expected an fx_2_0 effect (0xFEFF0901)"};
    return std::nullopt;
  }
  uint32_t start = load(bytes, offset + 4);
  const uint8_t* base = reinterpret_cast<const uint8_t*>(bytes.data()) + offset + 8;
  size_t size = bytes.size() - offset - 8;
  if (start > size) {
    error = {offset + 4, "the effect's structure offset " + std::to_string(start) + " lies beyond its " +
                             std::to_string(size) + " bytes"};
    return std::nullopt;
  }
  EffectBinary e;
  e.blob_offset = offset;
  Loader loader(base, size, offset + 8, error);
  if (!loader.load(start, e)) return std::nullopt;
  return e;
}

bool effect_source(const EffectBinary& e, const std::string& name, std::string& source, std::string& error) {
  return SourceWriter(e, error, false).write(name, source);
}

std::string disassemble_effect(const EffectBinary& e) {
  std::string text, error;
  if (SourceWriter(e, error).write("", text)) return text;
  // A state fx9 cannot write as source yet: list what is known, with the reason.
  text = "// " + error + "\n";
  for (const FxParameter& p : e.parameters) text += "// parameter " + type_name(p, nullptr) + " " + p.name + "\n";
  for (const FxTechnique& t : e.techniques) {
    text += "// technique " + t.name + "\n";
    for (const FxPass& p : t.passes) {
      text += "//   pass " + p.name + "\n";
      for (const FxState& s : p.states) {
        text += "//     " + std::string(kStates[s.operation]) + "[" + std::to_string(s.index) + "]\n";
        if ((s.value.type == kVertexShader || s.value.type == kPixelShader) && !s.value.objects.empty() &&
            e.shaders[s.value.objects[0]])
          text += to_assembly(*e.shaders[s.value.objects[0]]);
      }
    }
  }
  return text;
}

bool constant_table_states(const Shader& s, std::string& out, std::string& error,
                           const std::map<std::string, uint32_t>* arrays, const char* sampler_prefix) {
  const char* stage = s.pixel ? "PixelShaderConstant" : "VertexShaderConstant";
  if (s.constants)
    for (const Constant& c : s.constants->constants) {
      std::string name = identifier(c.name);
      if (c.register_set == 3) {
        out += "Sampler[" + std::to_string(c.register_index) + "] = (" + sampler_prefix + name + ");\n";
        continue;
      }
      if (c.type.klass == 5) continue;  // struct constants: no whole-struct register write
      std::string state = stage;
      if (c.register_set == 0) state += "B";
      else if (c.register_set == 1) state += "I";
      else if (c.register_count >= 1 && c.register_count <= 4) state += std::to_string(c.register_count);
      else state += "F";
      out += state + "[" + std::to_string(c.register_index) + "] = <" + name + ">;\n";
    }
  if (s.preshader.empty()) return true;
  // Registers the preshader computes from parameters, rewritten whenever the pass begins.
  std::map<uint32_t, std::string> outs;
  if (!preshader_expressions(s.preshader, s.preshader_offset, outs, error, arrays)) return false;
  std::map<uint32_t, std::array<std::string, 4>> regs;
  for (const auto& [at, e] : outs) regs[at / 4][at % 4] = e;
  for (const auto& [reg, comps] : regs) {
    std::string v = "float4(";
    for (int k = 0; k < 4; ++k) v += (k ? ", " : "") + (comps[k].empty() ? std::string("0.0") : comps[k]);
    out += std::string(stage) + "1[" + std::to_string(reg) + "] = " + v + ");\n";
  }
  return true;
}

std::string standalone_shader_source(const Shader& s, const std::string& name, bool comments) {
  std::string out = "// fx9: " + version_name(s) + " bytecode " + name + ", as an effect\n";
  if (s.constants)
    for (const Constant& c : s.constants->constants) {
      std::string type = hlsl_type(c.type);
      if (c.type.klass == 5) continue;
      if (c.register_set == 3) {
        // The name is the texture the host sets (ID3DXConstantTable's sampler index is the
        // stage SetTexture binds); the stage's sampler reads it.
        std::string sampler = c.type.type >= 10 && c.type.type <= 14 ? type : std::string("sampler2D");
        out += "texture " + identifier(c.name) + ";\n" + sampler + " fx9_sampler_" + identifier(c.name) +
               " = sampler_state { Texture = <" + identifier(c.name) + ">; };\n";
        continue;
      }
      out += type + " " + identifier(c.name);
      if (c.type.elements > 1) out += "[" + std::to_string(c.type.elements) + "]";
      // Defaults of float registers: register r holds a row (row_major) or a column.
      if (!c.default_value.empty() && c.register_set == 2 && c.type.klass <= 3) {
        uint32_t R = std::max(1u, c.type.rows), C = std::max(1u, c.type.columns);
        uint32_t per = c.type.klass == 3 ? C : R;
        std::string init;
        size_t n = 0;
        for (uint32_t e = 0; e < std::max(1u, c.type.elements); ++e)
          for (uint32_t r = 0; r < R; ++r)
            for (uint32_t col = 0; col < C; ++col) {
              uint32_t reg = e * per + (c.type.klass == 3 ? col : r);
              uint32_t comp = c.type.klass == 3 ? r : col;
              size_t w = size_t(reg) * 4 + comp;
              uint32_t bits = w < c.default_value.size() ? c.default_value[w] : 0;
              init += (n++ ? ", " : "") + num(bits, kFloat);
            }
        out += " = " + (n > 1 ? "{" + init + "}" : init);
      }
      out += ";\n";
    }
  out += std::string("technique bytecode\n{\n    pass p0\n    {\n        ") +
         (s.pixel ? "PixelShader" : "VertexShader") + " = asm\n        {\n" + to_assembly(s, comments) + "        };\n";
  std::string states, error;
  if (!constant_table_states(s, states, error, nullptr, "fx9_sampler_")) {
    out += "        // " + error + "\n";
    states.clear();
  }
  for (size_t at = 0; at < states.size();) {
    size_t nl = states.find('\n', at);
    out += "        " + states.substr(at, nl - at) + "\n";
    at = nl + 1;
  }
  return out + "    }\n}\n";
}

}  // namespace fx::bytecode
