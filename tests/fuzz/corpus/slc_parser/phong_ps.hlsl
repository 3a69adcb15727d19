// Phong plastic (DX9 HLSL, ps_3_0): white Blinn-Phong highlight over a diffuse colour.
float3 diffuseColor = float3(0.8, 0.1, 0.1);
float3 specularColor = float3(1, 1, 1);
float shininess = 40;
float ambient = 0.1;
float3 lightPosition;
float3 viewPosition;

struct PS_INPUT {
  float3 Position : TEXCOORD0;
  float3 Normal : TEXCOORD1;
};

float4 main(PS_INPUT In) : COLOR
{
  float3 N = normalize(In.Normal);
  float3 L = normalize(lightPosition - In.Position);
  float3 H = normalize(L + normalize(viewPosition - In.Position));
  float4 terms = lit(dot(N, L), dot(N, H), shininess);
  return float4(diffuseColor * (ambient + terms.y) + specularColor * terms.z, 1);
}
