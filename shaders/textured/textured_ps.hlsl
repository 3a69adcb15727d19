// Textured (DX9 HLSL, ps_3_0): an image texture modulated by diffuse light.
sampler2D diffuseTexture;
float ambient = 0.2;
float3 lightPosition;

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1,
            float2 uv : TEXCOORD2) : COLOR
{
  float4 texel = tex2D(diffuseTexture, uv);
  float nl = saturate(dot(normalize(normal), normalize(lightPosition - position)));
  return float4(texel.rgb * (ambient + (1 - ambient) * nl), texel.a);
}
