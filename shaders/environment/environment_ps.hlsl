// Environment map (DX9 HLSL, ps_3_0): cube-map reflection blended over a base colour.
float3 baseColor = float3(0.2, 0.2, 0.25);
float reflectivity = 0.7;
float3 viewPosition;
samplerCUBE environment;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float3 R = reflect(normalize(position - viewPosition), normalize(normal));
  float3 env = texCUBE(environment, R).rgb;
  return float4(lerp(baseColor, env, reflectivity), 1);
}
