// Noise bump (DX9 HLSL, ps_3_0): normal perturbed by a value-noise gradient (hash noise, no textures).
float3 baseColor = float3(0.7, 0.7, 0.75);
float bumpScale = 0.4;
float bumpFrequency = 8;
float3 lightPosition;
float3 viewPosition;

float hash(float3 p)
{
  return frac(sin(dot(p, float3(12.9898, 78.233, 37.719))) * 43758.5453);
}

float valueNoise(float3 p)
{
  float3 i = floor(p);
  float3 f = frac(p);
  f = f * f * (3 - 2 * f);
  float a = lerp(hash(i), hash(i + float3(1, 0, 0)), f.x);
  float b = lerp(hash(i + float3(0, 1, 0)), hash(i + float3(1, 1, 0)), f.x);
  float c = lerp(hash(i + float3(0, 0, 1)), hash(i + float3(1, 0, 1)), f.x);
  float d = lerp(hash(i + float3(0, 1, 1)), hash(i + float3(1, 1, 1)), f.x);
  return lerp(lerp(a, b, f.y), lerp(c, d, f.y), f.z);
}

float4 main(float3 position : TEXCOORD0, float3 normal : TEXCOORD1,
            float3 objectPos : TEXCOORD3) : COLOR
{
  float3 p = objectPos * bumpFrequency;
  static const float e = 0.05;
  float n0 = valueNoise(p);
  float3 grad = float3(valueNoise(p + float3(e, 0, 0)), valueNoise(p + float3(0, e, 0)),
                       valueNoise(p + float3(0, 0, e))) - n0;
  float3 N = normalize(normalize(normal) - bumpScale * grad / e * 0.1);
  float3 L = normalize(lightPosition - position);
  float3 H = normalize(L + normalize(viewPosition - position));
  float nl = saturate(dot(N, L));
  float spec = pow(saturate(dot(N, H)), 30) * step(0, nl);
  return float4(baseColor * (0.2 + 0.8 * nl) + 0.3 * spec, 1);
}
