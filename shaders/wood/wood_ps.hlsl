// Wood (DX9 HLSL, ps_3_0): procedural rings around the object's y axis with grain noise from sines.
float3 lightWood = {0.85, 0.6, 0.35};
float3 darkWood = {0.45, 0.25, 0.1};
float ringFrequency = 6;
float grain = 0.2;
float3 lightPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1,
            float3 objectPos : TEXCOORD3) : COLOR
{
  float wobble = grain * sin(objectPos.y * 11 + sin(objectPos.x * 7));
  float rings = frac(length(objectPos.xz) * ringFrequency + wobble);
  float t = smoothstep(0.2, 0.8, rings) * (1 - smoothstep(0.8, 1, rings));
  float3 wood = lerp(darkWood, lightWood, t);
  float nl = saturate(dot(normalize(normal), normalize(lightPosition - position)));
  return float4(wood * (0.25 + 0.75 * nl), 1);
}
