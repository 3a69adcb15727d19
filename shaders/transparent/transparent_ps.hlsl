// Transparent glass (DX9 HLSL, ps_3_0): Fresnel-weighted opacity: edges opaque, facing parts see-through.
float3 baseColor = float3(0.6, 0.8, 1.0);
float opacity = 0.25;
float fresnelPower = 3;
float3 lightPosition;
float3 viewPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float3 N = normalize(normal);
  float3 V = normalize(viewPosition - position);
  float3 L = normalize(lightPosition - position);
  float fresnel = pow(1 - abs(dot(N, V)), fresnelPower);
  float spec = pow(saturate(dot(N, normalize(L + V))), 60);
  float alpha = saturate(opacity + fresnel + spec);
  return float4(baseColor * (0.4 + 0.6 * saturate(dot(N, L))) + spec, alpha);
}
