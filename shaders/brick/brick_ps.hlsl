// Brick (DX9 HLSL, ps_3_0): the Orange Book brick pattern on the object's xy plane.
float3 brickColor = float3(0.6, 0.2, 0.1);
float3 mortarColor = float3(0.85, 0.86, 0.84);
float2 brickSize = float2(0.3, 0.15);
float2 brickPct = float2(0.9, 0.85);
float3 lightPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1,
            float3 objectPos : TEXCOORD3) : COLOR
{
  float2 p = objectPos.xy / brickSize;
  [flatten] if (frac(p.y * 0.5) > 0.5)
    p.x += 0.5;
  p = frac(p);
  float2 useBrick = step(p, brickPct);
  float3 color = lerp(mortarColor, brickColor, useBrick.x * useBrick.y);
  float nl = saturate(dot(normalize(normal), normalize(lightPosition - position)));
  return float4(color * (0.3 + 0.7 * nl), 1);
}
