// Shared vertex shader of the library (DX9 HLSL, vs_3_0).
float4x4 WorldViewProjection : register(c0);
float4x4 model;
float4x4 modelIT;

struct VS_INPUT {
  float4 Position : POSITION;
  float3 Normal : NORMAL;
  float2 TexCoord : TEXCOORD0;
};

struct VS_OUTPUT {
  float4 Position : POSITION;
  float3 LightingPos : TEXCOORD0;
  float3 Normal : TEXCOORD1;
  float2 TexCoord : TEXCOORD2;
  float3 ObjectPos : TEXCOORD3;
};

VS_OUTPUT main(VS_INPUT In)
{
  VS_OUTPUT Out = (VS_OUTPUT)0;
  Out.Position = mul(WorldViewProjection, In.Position);
  Out.LightingPos = mul(model, In.Position).xyz;
  Out.Normal = mul((float3x3)modelIT, In.Normal);
  Out.TexCoord = In.TexCoord;
  Out.ObjectPos = In.Position.xyz;
  return Out;
}
