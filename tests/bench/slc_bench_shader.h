// The 200-line Cg fragment program of the SLC benchmarks (the size of the WASM target),
// shared by the native (slc.cpp) and the WebAssembly (slc_wasm/) benchmarks.
#pragma once

#include <string>

namespace sx3d::bench {

// A 200-line Cg fragment program: 18 lighting helpers and a main that calls them all.
inline std::string two_hundred_lines_of_cg() {
  std::string s = "// generated: 200 lines of Cg\n";
  for (int k = 0; k < 18; ++k) {
    std::string n = std::to_string(k);
    s += "float3 light" + n + "(float3 P, float3 N, float3 L, float shininess)\n{\n";
    s += "  float3 V = normalize(-P);\n  float3 H = normalize(L + V);\n";
    s += "  float nl = saturate(dot(N, L));\n  float nh = saturate(dot(N, H));\n";
    s += "  half3 tint = lerp(float3(0.2, 0.3, 0.4), float3(0.9, 0.8, 0.7), frac(nl * " + n +
         ".5));\n";
    s += "  return tint * nl + pow(nh, shininess) * step(0, nl);\n}\n";
  }
  s += "float4 main(float3 P : TEXCOORD0, float3 N : TEXCOORD1, uniform float3 lightPosition,\n"
       "            uniform float shininess, uniform sampler2D tex) : COLOR\n{\n"
       "  float3 L = normalize(lightPosition - P);\n  float3 c = 0;\n";
  for (int k = 0; k < 18; ++k)
    s += "  c += light" + std::to_string(k) + "(P, normalize(N), L, shininess);\n";
  s += "  return float4(c / 18, 1) * tex2D(tex, P.xy);\n}\n";
  return s;
}

}  // namespace sx3d::bench
