// Simple (DX9 HLSL, ps_3_0): one flat colour, no lighting: the smallest possible shader pair.
float3 baseColor = float3(1.0, 0.5, 0.0);

float4 main() : COLOR
{
  return float4(baseColor, 1);
}
