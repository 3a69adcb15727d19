// What a viewer shows, said in words: the page's live region (for screen readers) and its
// status line read this.
//
// The chains and ligands come from walking the atoms through viewer.atom(i), one call into the
// core each: 1AON's 58870 atoms take about 250 ms in headless Chromium on a busy 2-core
// machine, so past SCAN_ATOMS atoms only the counts are said.
export const SCAN_ATOMS = 100000;

// A residue is a water when it is a HETATM residue whose only heavy atom is an oxygen (no list
// of water names to keep in step with the readers').
const isWater = (r) => r.het && r.heavy === 1 && r.oxygen === 1;

// {chains: ['A', ...], ligands: [['HEM', 4], ...], waters} of the atoms of the first model
// shown, or null past SCAN_ATOMS atoms.
export function composition(viewer) {
  const { atoms } = viewer.stats();
  if (!(atoms > 0) || atoms > SCAN_ATOMS) return null;
  const chains = [];
  const residues = [];
  let key = null, residue = null;
  for (let i = 0; i < atoms; i++) {
    const a = viewer.atom(i);
    if (!a) continue;
    if (!chains.includes(a.chain)) chains.push(a.chain);
    const k = `${a.model}/${a.chain}/${a.seq}${a.icode}/${a.residue}`;
    if (k !== key) {
      key = k;
      residue = { name: a.residue, het: false, heavy: 0, oxygen: 0 };
      residues.push(residue);
    }
    if (a.het) residue.het = true;
    if (a.element !== 'H' && a.element !== 'D') {
      residue.heavy++;
      if (a.element === 'O') residue.oxygen++;
    }
  }
  const ligands = new Map();
  let waters = 0;
  for (const r of residues) {
    if (isWater(r)) waters++;
    else if (r.het) ligands.set(r.name, (ligands.get(r.name) || 0) + 1);
  }
  return { chains, ligands: [...ligands], waters };
}

const plural = (n, one, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;

// One sentence on the molecule or scene shown.
export function describeShown(viewer) {
  const s = viewer.stats();
  if (!s.file) return 'Nothing is shown.';
  if (s.kind === 'scene') return `${s.file}: an X3D scene of ${plural(s.shapes, 'shape')}.`;
  let text = `${s.file}: ${plural(s.atoms, 'atom')}, ${plural(s.bonds, 'bond')}`;
  const c = composition(viewer);
  if (!c) return `${text}, ${plural(s.chains, 'chain')}, ${plural(s.residues, 'residue')}.`;
  text += `; ${plural(c.chains.length, 'chain')}${c.chains.length ? ` (${c.chains.join(', ')})` : ''}`;
  text += c.ligands.length
    ? `; ligands: ${c.ligands.map(([name, n]) => (n > 1 ? `${name} ×${n}` : name)).join(', ')}`
    : '; no ligands';
  if (c.waters) text += `; ${plural(c.waters, 'water')}`;
  // A protein opens as a cartoon with its waters hidden: say what is not drawn.
  const hidden = viewer.native?.countAtomFlag?.('hidden') ?? 0;
  if (hidden > 0) text += ` (${plural(hidden, 'atom')} hidden)`;
  return `${text}.`;
}

// The picked atom (viewer.atom's object) or X3D shape, in words.
export function describePick(atom) {
  if (!atom) return 'No atom picked.';
  if (atom.kind === 'shape') {
    return `Picked shape ${atom.def || atom.index}${atom.prototype ? ` (${atom.prototype})` : ''}.`;
  }
  const where = `${atom.residue} ${atom.seq}${atom.icode}${atom.chain ? ` chain ${atom.chain}` : ''}`;
  return `Picked atom ${atom.name} (${atom.elementName}) of ${where}, serial ${atom.serial}, ` +
    `B-factor ${atom.bIso.toFixed(2)}, occupancy ${atom.occupancy.toFixed(2)}` +
    `${atom.altloc ? `, altloc ${atom.altloc}` : ''}.`;
}
