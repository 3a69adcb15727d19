// Metal (DX9 HLSL, ps_3_0): Cook-Torrance-style microfacet highlight tinted by the metal colour.
float3 metalColor = float3(0.95, 0.64, 0.54);
float roughness = 0.3;
float3 lightPosition;
float3 viewPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float3 N = normalize(normal);
  float3 L = normalize(lightPosition - position);
  float3 V = normalize(viewPosition - position);
  float3 H = normalize(L + V);
  float nl = saturate(dot(N, L));
  float nh = saturate(dot(N, H));
  float nv = max(dot(N, V), 0.001);
  float a2 = pow(roughness, 4);
  float d = nh * nh * (a2 - 1) + 1;
  float D = a2 / (3.14159265 * d * d);
  float3 F = metalColor + (1 - metalColor) * pow(1 - saturate(dot(H, V)), 5);
  float3 spec = F * D * nl / (4 * nv + 0.001);
  return float4(metalColor * 0.1 + spec, 1);
}
