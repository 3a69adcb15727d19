// Fog (DX9 HLSL, ps_3_0): diffuse surface fading linearly into a fog colour with eye distance.
float3 baseColor = float3(0.3, 0.6, 0.3);
float3 fogColor = float3(0.7, 0.75, 0.8);
float fogStart = 2;
float fogEnd = 12;
float3 lightPosition;
float3 viewPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float nl = saturate(dot(normalize(normal), normalize(lightPosition - position)));
  float3 lit = baseColor * (0.2 + 0.8 * nl);
  float fog = saturate((fogEnd - distance(position, viewPosition)) / (fogEnd - fogStart));
  return float4(lerp(fogColor, lit, fog), 1);
}
