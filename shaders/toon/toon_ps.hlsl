// Toon (DX9 HLSL, ps_3_0): diffuse light quantised into bands, a hard highlight and a dark silhouette.
float3 baseColor = float3(0.2, 0.5, 0.9);
float bands = 3;
float outline = 0.25;
float3 lightPosition;
float3 viewPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float3 N = normalize(normal);
  float3 L = normalize(lightPosition - position);
  float3 V = normalize(viewPosition - position);
  float level = floor(saturate(dot(N, L)) * bands + 0.5) / bands;
  float highlight = step(0.95, saturate(dot(N, normalize(L + V))));
  float3 color = baseColor * (0.3 + 0.7 * level) + highlight;
  [branch] if (dot(N, V) < outline)
    color = 0;
  return float4(color, 1);
}
