// Atom shader (DX9 HLSL, SM3): vs_main and ps_main, Blinn-Phong with a white highlight.
// Matrices are column_major (HLSL's default packing), so mul(M, v) as in GLSL's M * v.
float4x4 modelViewProjection;
float4x4 model;
float4x4 modelIT;
float3 viewPosition;

float3 lightPosition = float3(5, 5, 10);
float3 baseColor = float3(0.5, 0.5, 0.5);
float Ka = 0.2;
float Kd = 0.7;
float Ks = 0.5;
float phongN = 32;
float transparency = 0;

struct VS_INPUT {
  float4 position : POSITION;
  float3 normal : NORMAL;
};

struct VS_OUTPUT {
  float4 position : POSITION;
  float3 worldPos : TEXCOORD0;
  float3 normal : TEXCOORD1;
};

VS_OUTPUT vs_main(VS_INPUT input)
{
  VS_OUTPUT output;
  output.position = mul(modelViewProjection, input.position);
  output.worldPos = mul(model, input.position).xyz;
  output.normal = mul((float3x3)modelIT, input.normal);
  return output;
}

float4 ps_main(float3 worldPos : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR
{
  float3 N = normalize(normal);
  float3 L = normalize(lightPosition - worldPos);
  float3 V = normalize(viewPosition - worldPos);
  float3 H = normalize(L + V);
  float diffuse = saturate(dot(N, L));
  float specular = diffuse > 0 ? pow(saturate(dot(N, H)), phongN) : 0;
  float3 color = baseColor * (Ka + Kd * diffuse) + Ks * specular;
  return float4(color, 1 - transparency);
}
