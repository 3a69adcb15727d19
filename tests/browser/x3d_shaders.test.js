// ComposedShaders of X3D files in the page, in each language a file may carry them: GLSL ES
// 3.00 goes to the GPU as written; desktop GLSL 1.10 (gl_Vertex, gl_FragColor, as X3D files of
// the 2000s have it), Cg and HLSL go through the SLC at load time. Each colours a sphere with
// its X3D field `tint`; the centre pixel must be that colour.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startServer, launchBrowser } from './harness.js';
import { openViewer, pixels, nextFrame } from './lib/page.js';

let server, browser, page, errors;
before(async () => {
  server = await startServer();
  browser = await launchBrowser();
  ({ page, errors } = await openViewer(browser.context, `${server.url}/`));
});
after(async () => { await browser?.close(); await server?.stop(); });

const scene = (language, field, vertex, fragment) => `<?xml version="1.0" encoding="UTF-8"?>
<X3D profile='Immersive' version='3.3'><Scene>
<Viewpoint position='0 0 8'/>
<Shape><Appearance><Material diffuseColor='1 1 1'/>
<ComposedShader language='${language}'>
<field name='${field}' type='SFColor' accessType='inputOutput' value='0.1 0.8 0.3'/>
<ShaderPart type='VERTEX'><![CDATA[${vertex}]]></ShaderPart>
<ShaderPart type='FRAGMENT'><![CDATA[${fragment}]]></ShaderPart>
</ComposedShader></Appearance><Sphere radius='2'/></Shape></Scene></X3D>`;

const cases = {
  'GLSL ES 3.00': scene('GLSL', 'tint',
    `#version 300 es
in vec4 x3d_Vertex;
uniform mat4 x3d_ModelViewMatrix, x3d_ProjectionMatrix;
void main() { gl_Position = x3d_ProjectionMatrix * x3d_ModelViewMatrix * x3d_Vertex; }`,
    `#version 300 es
precision highp float;
uniform vec3 tint;
out vec4 colour;
void main() { colour = vec4(tint, 1.0); }`),
  // `sample` is a reserved word of GLSL ES 3.00: the SLC writes sample_, the field still binds.
  'desktop GLSL 1.10': scene('GLSL', 'sample',
    'void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }',
    'uniform vec3 sample;\nvoid main() { gl_FragColor = vec4(sample, 1.0); }'),
  Cg: scene('CG', 'tint',
    `void main(float4 position : POSITION, uniform float4x4 modelViewProjection,
          out float4 oPosition : POSITION) { oPosition = mul(modelViewProjection, position); }`,
    'float4 main(uniform float3 tint) : COLOR { return float4(tint, 1); }'),
  HLSL: scene('HLSL', 'tint',
    `float4x4 modelViewProjection;
float4 main(float4 position : POSITION) : POSITION { return mul(modelViewProjection, position); }`,
    'float3 tint;\nfloat4 main() : COLOR { return float4(tint, 1); }'),
};

for (const [language, text] of Object.entries(cases)) {
  test(`an X3D ComposedShader in ${language} draws with its field's value`, { timeout: 60000 }, async () => {
    const loaded = await page.evaluate(async (text) => {
      const r = await window.viewer.load(new TextEncoder().encode(text), { name: 'shader.x3d' });
      return { ok: r.ok, error: r.error, messages: r.messages };
    }, text);
    assert.ok(loaded.ok, `load failed: ${loaded.error}`);
    const refused = (loaded.messages || []).filter((m) => /ComposedShader/.test(m) && !/converted/.test(m));
    assert.deepEqual(refused, [], `the shader was refused: ${refused}`);
    if (language === 'desktop GLSL 1.10')
      assert.ok(loaded.messages.some((m) => /desktop GLSL converted/.test(m)), String(loaded.messages));
    await nextFrame(page);
    const box = await page.locator('#view').boundingBox();
    const [centre] = await pixels(page, [{ x: box.width / 2, y: box.height / 2 }]);
    const expected = [0.1, 0.8, 0.3].map((v) => Math.round(v * 255));
    for (let k = 0; k < 3; k++)
      assert.ok(Math.abs(centre[k] - expected[k]) <= 3, `${language}: centre ${centre.slice(0, 3)}, field ${expected}`);
    assert.deepEqual(errors, []);
  });
}
