// Writes the benchmark inputs into build/bench/data/ (never into the repository):
//   1CRN.pdb         a copy of tests/data/pdb/1CRN.pdb (327 atoms)
//   1AON_x2.cif      two translated copies of GroEL-GroES 1AON (117,740 atoms), mmCIF
//   1AON_x17.cif     seventeen translated copies (1,000,790 atoms), mmCIF: PDB cannot hold >99,999
//   atoms_10k.x3d    the first 10,000 atoms of 1AON_x2 as per-atom ProtoInstances (classic profile)
//   atoms_100k.x3d   the first 100,000 atoms of 1AON_x2, the same way
//   shapes_10k.x3d, shapes_100k.x3d  the same atoms as plain sphere Shapes under Transforms,
//                    sharing one Appearance and one Sphere per element through DEF/USE
//   manifest.json    what each file holds (atom counts counted here, bounding boxes)
// Copies are laid out on a grid with a 10 Å gap, and every copy gets its own chain IDs (asym id
// plus the copy number) so that no viewer can mistake two copies for one chain.
// Usage: node tests/browser/bench/make_data.js [--out DIR] [--force]
import { readFileSync, writeFileSync, mkdirSync, existsSync, statSync, openSync, writeSync,
         closeSync, copyFileSync } from 'node:fs';
import { gunzipSync } from 'node:zlib';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const repoRoot = path.resolve(here, '../../..');
const dataDir = path.join(repoRoot, 'tests/data');
const GENERATOR_VERSION = 5;  // bump when the output format changes, so old files are rewritten

// Reads the atom_site loop of an mmCIF file: the column names and, per atom, its value strings.
function readAtomSite(text) {
  const lines = text.split('\n');
  let i = lines.findIndex((l) => l.startsWith('_atom_site.'));
  if (i < 0) throw new Error('no _atom_site loop');
  const columns = [];
  for (; lines[i].startsWith('_atom_site.'); i++) columns.push(lines[i].trim().slice(11));
  const rows = [];
  for (; i < lines.length; i++) {
    const line = lines[i];
    if (line.startsWith('#') || line.startsWith('_') || line.startsWith('loop_')) break;
    if (!line.trim()) continue;
    const values = line.trim().split(/\s+/);
    if (values.length !== columns.length) throw new Error(`atom_site line ${i + 1}: ${values.length} values`);
    rows.push(values);
  }
  return { columns, rows };
}

// The text of whole categories (from their first line to the '#' that ends them), verbatim.
function copyCategories(text, names) {
  const out = [];
  for (const name of names) {
    const start = text.search(new RegExp(`^(loop_\\n)?_${name}\\.`, 'm'));
    if (start < 0) throw new Error(`no _${name} category`);
    out.push(text.slice(start, text.indexOf('\n#', start)) + '\n#\n');
  }
  return out.join('');
}

function boundingBox(atoms, cx, cy, cz) {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (const a of atoms) {
    const p = [+a[cx], +a[cy], +a[cz]];
    for (let k = 0; k < 3; k++) { min[k] = Math.min(min[k], p[k]); max[k] = Math.max(max[k], p[k]); }
  }
  return { min, max };
}

// Grid positions for n copies, filling x, then y, then z, as close to a cube as the count allows.
function gridOffsets(n, size, gap) {
  const nx = Math.ceil(Math.cbrt(n)), ny = Math.ceil(Math.sqrt(n / nx)), nz = Math.ceil(n / (nx * ny));
  const offsets = [];
  for (let z = 0; z < nz; z++)
    for (let y = 0; y < ny; y++)
      for (let x = 0; x < nx; x++)
        if (offsets.length < n)
          offsets.push([x * (size[0] + gap), y * (size[1] + gap), z * (size[2] + gap)]);
  return offsets;
}

// Streams a tiled mmCIF: the given categories, then atom_site with the columns of the source.
function writeTiledCif(file, entryId, site, copies, categories) {
  const col = (name) => site.columns.indexOf(name);
  const [cx, cy, cz] = ['Cartn_x', 'Cartn_y', 'Cartn_z'].map(col);
  const idCol = col('id');
  const asymCols = ['label_asym_id', 'auth_asym_id'].map(col).filter((c) => c >= 0);
  for (const c of asymCols)
    for (const r of site.rows)
      if (!/^[A-Za-z]+$/.test(r[c])) throw new Error(`asym id ${r[c]} is not letters only`);
  const box = boundingBox(site.rows, cx, cy, cz);
  const size = box.max.map((v, k) => v - box.min[k]);
  const offsets = gridOffsets(copies, size, 10);
  const fd = openSync(file, 'w');
  const header = [`data_${entryId}`, '#', `_entry.id ${entryId}`, '#'].join('\n') + '\n' + categories +
    ['loop_', ...site.columns.map((c) => `_atom_site.${c}`)].join('\n') + '\n';
  writeSync(fd, header);
  let serial = 0;
  const all = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
  for (let k = 0; k < copies; k++) {
    const out = [];
    for (const r of site.rows) {
      const v = r.slice();
      v[idCol] = String(++serial);
      for (const c of asymCols) v[c] = `${r[c]}${k + 1}`;
      const p = [cx, cy, cz].map((c, j) => +r[c] + offsets[k][j]);
      [cx, cy, cz].forEach((c, j) => { v[c] = p[j].toFixed(3); });
      for (let j = 0; j < 3; j++) { all.min[j] = Math.min(all.min[j], p[j]); all.max[j] = Math.max(all.max[j], p[j]); }
      out.push(v.join(' '));
    }
    writeSync(fd, out.join('\n') + '\n');
  }
  writeSync(fd, '#\n');
  closeSync(fd);
  return { atoms: serial, box: all };
}

const ELEMENT_PROTOS = {  // classic profile: Material only, CPK colours, van der Waals-ish radii
  C: ['Carbon', '0.5 0.5 0.5', 0.77], N: ['Nitrogen', '0.19 0.31 0.97', 0.70],
  O: ['Oxygen', '1 0.05 0.05', 0.66], S: ['Sulfur', '1 1 0.19', 1.04], P: ['Phosphorus', '1 0.5 0', 1.10],
};
const OTHER_PROTO = ['OtherAtom', '1 0.08 0.58', 1.0];

// Per-atom ProtoInstances of element ProtoDeclares, like the CML-to-X3D converters of the
// dissertation, under one Transform (DEF ROOT, centred on the atoms) that the benchmark rotates.
function writeAtomsX3d(file, title, atoms, form) {
  const box = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
  for (const a of atoms)
    for (let j = 0; j < 3; j++) { box.min[j] = Math.min(box.min[j], a.p[j]); box.max[j] = Math.max(box.max[j], a.p[j]); }
  const center = box.min.map((v, j) => (v + box.max[j]) / 2);
  const radius = Math.hypot(...box.max.map((v, j) => v - box.min[j])) / 2;
  const distance = radius / Math.tan(0.7854 / 2);  // the default fieldOfView, whole sphere in view
  const f = (x) => x.toFixed(3);
  const parts = [];
  parts.push(`<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "https://www.web3d.org/specifications/x3d-3.3.dtd">
<X3D profile='Immersive' version='3.3'>
  <head><meta name='title' content='${title}'/><meta name='generator' content='Shader-X3D benchmark make_data.js'/></head>
  <Scene>
    <WorldInfo title='${title}'/>
    <NavigationInfo type='"EXAMINE" "ANY"'/>
    <Background skyColor='0 0 0'/>
    <Viewpoint description='whole structure' position='${f(center[0])} ${f(center[1])} ${f(center[2] + distance)}' centerOfRotation='${center.map(f).join(' ')}'/>
`);
  for (const [name, color, r] of [...Object.values(ELEMENT_PROTOS), OTHER_PROTO]) {
    if (form !== 'protos') continue;
    parts.push(`    <ProtoDeclare name='${name}'>
      <ProtoInterface><field accessType='inputOutput' name='position' type='SFVec3f' value='0 0 0'/></ProtoInterface>
      <ProtoBody>
        <Transform><IS><connect nodeField='translation' protoField='position'/></IS>
          <Shape><Appearance><Material diffuseColor='${color}' shininess='0.8' specularColor='0.3 0.3 0.3'/></Appearance><Sphere radius='${r}'/></Shape>
        </Transform>
      </ProtoBody>
    </ProtoDeclare>
`);
  }
  parts.push(`    <Transform DEF='ROOT' center='${center.map(f).join(' ')}'>\n`);
  const defined = new Set();
  for (const a of atoms) {
    const [name, color, r] = ELEMENT_PROTOS[a.element] || OTHER_PROTO;
    const p = a.p.map(f).join(' ');
    if (form === 'protos') {
      parts.push(`      <ProtoInstance name='${name}'><fieldValue name='position' value='${p}'/></ProtoInstance>\n`);
    } else if (defined.has(name)) {
      parts.push(`      <Transform translation='${p}'><Shape><Appearance USE='${name}_A'/><Sphere USE='${name}_S'/></Shape></Transform>\n`);
    } else {
      defined.add(name);
      parts.push(`      <Transform translation='${p}'><Shape><Appearance DEF='${name}_A'><Material diffuseColor='${color}' shininess='0.8' specularColor='0.3 0.3 0.3'/></Appearance><Sphere DEF='${name}_S' radius='${r}'/></Shape></Transform>\n`);
    }
  }
  parts.push('    </Transform>\n  </Scene>\n</X3D>\n');
  writeFileSync(file, parts.join(''));
  return { atoms: atoms.length, box };
}

// only: ['1crn'] writes just 1CRN (for the quick page test), without touching the manifest.
export function makeData({ out = path.join(repoRoot, 'build/bench/data'), force = false, only = null } = {}) {
  mkdirSync(out, { recursive: true });
  const manifestFile = path.join(out, 'manifest.json');
  if (!force && !only && existsSync(manifestFile)) {
    const old = JSON.parse(readFileSync(manifestFile, 'utf8'));
    if (old.generatorVersion === GENERATOR_VERSION &&
        Object.values(old.files).every((f) => existsSync(path.join(out, f.file)) &&
                                              statSync(path.join(out, f.file)).size === f.bytes))
      return old;
  }
  const files = {};
  const note = (key, file, info, source) => {
    files[key] = { file, bytes: statSync(path.join(out, file)).size, ...info, source };
    console.error(`bench data: ${file} ${info.atoms} atoms, ${files[key].bytes} bytes`);
  };

  copyFileSync(path.join(dataDir, 'pdb/1CRN.pdb'), path.join(out, '1CRN.pdb'));
  const crnAtoms = readFileSync(path.join(out, '1CRN.pdb'), 'utf8').split('\n')
    .filter((l) => l.startsWith('ATOM  ') || l.startsWith('HETATM')).length;
  note('1crn', '1CRN.pdb', { atoms: crnAtoms, format: 'pdb' }, 'tests/data/pdb/1CRN.pdb');
  if (only && only.length === 1 && only[0] === '1crn') return { generatorVersion: GENERATOR_VERSION, files };

  const source = gunzipSync(readFileSync(path.join(dataDir, 'mmcif/1AON.cif.gz'))).toString('latin1');
  const site = readAtomSite(source);
  // _entity and _chem_comp name no chain, so they hold for every copy (NGL needs _chem_comp);
  // categories that list chains (_struct_asym, _entity_poly, ...) would contradict the new IDs.
  const categories = copyCategories(source, ['entity', 'chem_comp']);
  for (const [key, copies] of [['100k', 2], ['1m', 17]]) {
    const file = `1AON_x${copies}.cif`;
    const info = writeTiledCif(path.join(out, file), `1AON_X${copies}`, site, copies, categories);
    note(key, file, { ...info, format: 'mmcif', copies }, `tests/data/mmcif/1AON.cif.gz x${copies}`);
  }

  // The X3D files take their atoms from 1AON_x2.cif, as written above.
  const tiled = readAtomSite(readFileSync(path.join(out, '1AON_x2.cif'), 'latin1'));
  const c = (n) => tiled.columns.indexOf(n);
  const atoms = tiled.rows.map((r) => ({ element: r[c('type_symbol')],
                                         p: [+r[c('Cartn_x')], +r[c('Cartn_y')], +r[c('Cartn_z')]] }));
  for (const [key, n] of [['x3d10k', 10000], ['x3d100k', 100000]]) {
    for (const [form, prefix, what] of [['protos', 'atoms', 'per-atom ProtoInstances'], ['shapes', 'shapes', 'sphere Shapes']]) {
      const file = `${prefix}_${n / 1000}k.x3d`;
      const info = writeAtomsX3d(path.join(out, file), `${n} ${what} of 1AON`, atoms.slice(0, n), form);
      note(`${key}-${form}`, file, { ...info, format: 'x3d', form }, `first ${n} atoms of 1AON_x2.cif`);
    }
  }
  const manifest = { generatorVersion: GENERATOR_VERSION, files };
  writeFileSync(manifestFile, JSON.stringify(manifest, null, 1));
  return manifest;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const outIndex = args.indexOf('--out');
  const manifest = makeData({ out: outIndex >= 0 ? path.resolve(args[outIndex + 1]) : undefined,
                              force: args.includes('--force') });
  console.log(JSON.stringify(manifest, null, 1));
}
